// The Arduino IDE 2 Serial Plotter, fed the board's FLAT output, shows exactly the three series of
// the handout's flatland check: gyr, acc, comp. Checked with the plotter's real parser — the built
// worker script of the npm package arduino-serial-plotter-webapp (a devDependency), run in a vm
// sandbox with the `self` API it expects — fed whole sessions of the real virtual board
// (build/vrduino-sim-flat: the sketch with streamMode FLAT and the self-tests on, over a pty, read
// as a plain terminal so that nothing is lost: serialport's open flushes what came before it):
// start-up banner, self-tests, calibration, mode switches, r, b, ?, m (the magnetometer
// calibration), garbage bytes, a missing IMU.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { closeSync, constants, existsSync, mkdtempSync, openSync, readdirSync, readFileSync, rmSync, writeFileSync, writeSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import tty from 'node:tty';
import vm from 'node:vm';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { SimLauncher } from '../lib/sim-launcher.js';
import { parseLine } from '../shared/protocol.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));
const SIM_BIN = process.env.VRDUINO_SIM_FLAT_BIN ?? path.join(REPO, 'build', 'vrduino-sim-flat');
const EXPECTED = ['gyr', 'acc', 'comp'];

// The plotter package's worker script: build/static/js/msgAggregatorWorker.<hash>.worker.js.
function workerScript() {
  const pkg = createRequire(import.meta.url).resolve('arduino-serial-plotter-webapp/package.json');
  const dir = path.join(path.dirname(pkg), 'build', 'static', 'js');
  const names = readdirSync(dir).filter((n) => /^msgAggregatorWorker\.[0-9a-f]+\.worker\.js$/.test(n));
  assert.equal(names.length, 1, `one worker script in ${dir}: ${names}`);
  return readFileSync(path.join(dir, names[0]), 'utf8');
}
const WORKER = workerScript();

// One plotter window: the worker in a fresh sandbox (so "drop the first line" applies again). Its
// message handler takes {data: {message: [chunk, ...]}} and posts {datasetNames, parsedLines}; the
// legend is every dataset name in the order it first appeared (the plotter's addDataPoints; it
// shows at most 8, this keeps them all).
class Plotter {
  constructor() {
    const handlers = [];
    this.legend = [];
    this.points = [];
    const self = {
      addEventListener: (type, fn) => { if (type === 'message') handlers.push(fn); },
      postMessage: (result) => {
        for (const name of result.datasetNames) if (!this.legend.includes(name)) this.legend.push(name);
        this.points.push(...result.parsedLines);
      },
    };
    vm.runInNewContext(WORKER, { self });
    assert.equal(handlers.length, 1, 'the worker script registered its message handler');
    this.handler = handlers[0];
  }

  feed(chunks) { this.handler({ data: { message: chunks } }); }
}

// A session with the virtual board: start it, open its pty as the plotter's serial port would, pass
// every received chunk to the plotter as it arrives, and let `script` send bytes and wait for lines.
async function session(args, script) {
  assert.ok(existsSync(SIM_BIN), `${SIM_BIN} is missing: build it with `
    + 'cmake --build build --target vrduino-sim-flat (scripts/test-all.sh builds everything)');
  const sim = new SimLauncher({ bin: SIM_BIN, args: ['--quiet', ...args] });
  const plotter = new Plotter();
  const decoder = new TextDecoder();
  let text = '';
  let stream;
  try {
    const fd = openSync(await sim.start(), constants.O_RDWR | constants.O_NOCTTY);
    try {
      stream = new tty.ReadStream(fd);
    } catch (e) {
      closeSync(fd);
      throw e;
    }
    stream.on('data', (buf) => {
      const chunk = decoder.decode(buf, { stream: true });
      text += chunk;
      plotter.feed([chunk]);
    });
    const send = async (bytes) => { writeSync(fd, Buffer.from(bytes, 'latin1')); };
    const lines = () => text.split('\n');
    // Waits until `done()` gives a value other than null; `what` names it in the error.
    const waitUntil = async (done, what, ms = 30000) => {
      const deadline = Date.now() + ms;
      for (;;) {
        const value = done();
        if (value !== null) return value;
        if (Date.now() > deadline) throw new Error(`no ${what} within ${ms} ms; board said:\n${text.slice(-1500)}`);
        await new Promise((r) => setTimeout(r, 20));
      }
    };
    // Waits until a complete line passes `match`, counting from line number `from`; returns the
    // number of the line after it.
    const waitFor = (match, what, { from = 0 } = {}) => waitUntil(() => {
      const done = lines().slice(from, -1).findIndex(match);
      return done >= 0 ? from + done + 1 : null;
    }, what);
    // Waits until `n` complete FLAT lines have arrived.
    const waitForFlatLines = (n) => waitUntil(
      () => (lines().slice(0, -1).filter((l) => l.startsWith('FLAT ')).length >= n ? true : null), `${n} FLAT lines`);
    const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
    await script({ send, waitFor, waitForFlatLines, sleep, count: () => lines().length - 1 });
  } finally {
    stream?.destroy();
    sim.stop();
  }
  return { plotter, lines: text.split('\n').slice(0, -1) };
}

// The checks every session must pass: the legend, values in every FLAT point, and the project's own
// parser taking every message for a message.
function checkSession({ plotter, lines }, what, legend = EXPECTED) {
  assert.deepEqual(plotter.legend, legend, `${what}: the plotter's legend`);
  const flat = plotter.points.filter((p) => Object.keys(p).length > 0);
  for (const p of flat) assert.deepEqual(Object.keys(p), EXPECTED, `${what}: a point with ${Object.keys(p)}`);
  for (const line of lines.filter((l) => l.startsWith('#'))) {
    assert.equal(parseLine(line)?.kind, 'MESSAGE', `${what}: the project parser skips '${line}'`);
  }
  return flat;
}

const has = (lines, prefix) => lines.some((l) => l.startsWith(prefix));

test('the real plotter parser: old message forms added series, the harness sees them', () => {
  const p = new Plotter();
  p.feed(['dropped first line\n# mode 1 FLAT\nFLAT gyr:1.000 acc:2.000 comp:3.000\n#   r reset\n']);
  assert.deepEqual(p.legend, ['value 1', 'value 2', 'value 3', 'value 4', 'gyr', 'acc', 'comp']);
  const q = new Plotter();
  q.feed(['x\n# mode: 1 FLAT\nFLAT gyr:1.000 acc:2.000 comp:3.000\n#   r: reset\n# time: 12:30\n']);
  assert.deepEqual(q.legend, ['12', 'gyr', 'acc', 'comp'], 'a name:value token in a message would add a series');
});

test('Serial Plotter legend: a FLAT session with calibration, mode switches, r, b, ?, garbage', { timeout: 240000 }, async (t) => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-plotter-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const eeprom = path.join(dir, 'eeprom.bin');

  // First power-up: blank EEPROM, the board at rest; calibration done and stored.
  const first = await session(['--motion', 'rest', '--eeprom', eeprom], async ({ send, waitFor, sleep, count }) => {
    let at = await waitFor((l) => l.startsWith('# calibration done'), 'start-up calibration');
    await send('?');
    at = await waitFor((l) => l.startsWith('#   ?: '), 'the end of the help', { from: at });
    await send('r');
    at = await waitFor((l) => l === '# orientation: reset', 'reset acknowledgement', { from: at });
    await send('\r\nxyz\x01\xff\x80 Z,:;\t\r\n');  // garbage: ignored
    await sleep(300);
    await send('1');
    at = await waitFor((l) => l === '# mode: 1 FLAT', 'FLAT acknowledgement', { from: at });
    await send('0');  // INFO for a moment (its lines are "NAME: x y z": no series either), back to FLAT
    at = await waitFor((l) => l.startsWith('nReads/sec: '), 'an INFO block', { from: at });
    await send('1');
    at = await waitFor((l) => l === '# mode: 1 FLAT', 'FLAT again', { from: at });
    await send('b');
    await waitFor((l) => l.startsWith('# calibration done'), 'the calibration after b', { from: at });
    const end = count();
    await waitFor((l) => l.startsWith('FLAT '), 'FLAT lines after the calibration', { from: end });
  });
  const flat = checkSession(first, 'first power-up');
  assert.ok(flat.length > 100, `${flat.length} FLAT points`);
  assert.ok(flat.every((p) => EXPECTED.every((k) => Number.isFinite(p[k]))), 'every FLAT value is a number');
  for (const m of ['# VRduino toolkit', '# settings: stream mode 1 FLAT', '# self-test: PASS ', 'total passes: ',
    '# no stored calibration: EEPROM blank', '# calibrating: ', '# IMU: ready', '# commands: ', '#   r: ']) {
    assert.ok(has(first.lines, m), `the session had a '${m}' line`);
  }

  // Next power-up: the stored calibration is loaded; then the synthetic head motion starts (after
  // 3 s at rest) and a calibration asked for meanwhile is rejected.
  const second = await session(['--motion', 'short', '--eeprom', eeprom], async ({ send, waitFor, waitForFlatLines }) => {
    const at = await waitFor((l) => l.startsWith('# calibration done'), 'start-up calibration');
    // 100 FLAT lines per second of board time: after the 330th the motion (from 3 s on) has begun.
    await waitForFlatLines(330);
    await send('b');
    await waitFor((l) => l.startsWith('# WARNING: board moved during calibration'), 'a rejected calibration', { from: at });
  });
  checkSession(second, 'second power-up');
  assert.ok(has(second.lines, '# calibration loaded from EEPROM: '), 'the stored calibration was loaded');
});

// A recording of the board lying still for 3 s, then tumbling through every direction (turns about
// z, x and y at different rates) in a 50 µT field with 60° dip: the magnetometer calibration's
// input. Only the accelerometer and the field turn; the gyro reads 0 (the calibration looks at the
// field alone).
function writeTumbleRecording(file) {
  const field = [0, -43.30127, -25.0]; // world y-up
  const turn = (axis, a, [x, y, z]) => {
    const c = Math.cos(a); const s = Math.sin(a);
    if (axis === 'x') return [x, c * y - s * z, s * y + c * z];
    if (axis === 'z') return [c * x - s * y, s * x + c * y, z];
    return [c * x + s * z, y, -s * x + c * z];
  };
  const toSensor = (t, v) => {
    const u = Math.max(0, t - 3);
    return turn('y', -0.29 * u, turn('z', -1.9 * u, turn('x', -0.53 * u, v)));
  };
  let text = '# source: tumbling board for the magnetometer calibration; sample rate 200 Hz\n'
    + 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,mag_x_uT,mag_y_uT,mag_z_uT\n';
  for (let i = 0; i < 200 * 40; i++) {
    const t = i / 200;
    const a = toSensor(t, [0, 9.81, 0]).map((v) => v.toFixed(4));
    const m = toSensor(t, field).map((v) => v.toFixed(3));
    text += `${t.toFixed(6)},0,0,0,${a.join(',')},${m.join(',')}\n`;
  }
  writeFileSync(file, text);
}

test('Serial Plotter legend: a FLAT session with a magnetometer calibration (m)', { timeout: 120000 }, async (t) => {
  // The 20 s session's start, progress lines and accepted verdict (its field, error, offset and
  // axes figures) pass through the real plotter without adding a series.
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-plotter-mag-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const recording = path.join(dir, 'tumble.csv');
  writeTumbleRecording(recording);
  const s = await session(['--replay', recording], async ({ send, waitFor }) => {
    let at = await waitFor((l) => l.startsWith('# calibration done'), 'start-up calibration');
    await send('m');
    at = await waitFor((l) => l.startsWith('# magcal: turn the board'), 'the calibration session', { from: at });
    await waitFor((l) => /^# (WARNING: )?magcal: (accepted|refused)/.test(l), 'the verdict', { from: at });
  });
  const flat = checkSession(s, 'magnetometer calibration');
  assert.ok(flat.length > 1000, `${flat.length} FLAT points during the session`);
  assert.ok(s.lines.filter((l) => / s left, coverage /.test(l)).length >= 30, 'progress lines');
  assert.ok(has(s.lines, '# magcal: accepted, field '), `accepted: ${s.lines.filter((l) => l.includes('magcal:')).slice(-1)}`);
});

test('Serial Plotter legend: a FLAT session with the IMU missing, silent or wrong', { timeout: 240000 }, async () => {
  const absent = await session(['--imu', 'absent'], async ({ send, waitFor }) => {
    let at = await waitFor((l) => l.startsWith('# ERROR: '), 'an error line');
    for (const c of ['?', 'r', 'b', '\x00garbage\xfe\r\n', '1']) await send(c);
    at = await waitFor((l) => l === '# mode: 1 FLAT', 'FLAT acknowledgement', { from: at });
    await waitFor((l) => l.startsWith('# ERROR: '), 'the error repeated', { from: at });
  });
  // No data while the IMU is missing, so no series at all (and none from the messages).
  checkSession(absent, 'IMU absent', []);
  assert.ok(has(absent.lines, '# ERROR: MPU-9250 not found at 0x68'));
  assert.ok(!absent.lines.some((l) => l.startsWith('FLAT ')), 'no made-up data');

  for (const imu of ['silent', 'wrong-id']) {
    const s = await session(['--imu', imu], async ({ send, waitFor }) => {
      const at = await waitFor((l) => l.startsWith('# ERROR: '), `an error line (${imu})`);
      await send('?1');
      await waitFor((l) => l === '# mode: 1 FLAT', 'FLAT acknowledgement', { from: at });
    });
    checkSession(s, `IMU ${imu}`, []);
  }
});
