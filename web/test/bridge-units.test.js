// The bridge's building blocks on their own: line splitting with a length bound, finding a Teensy
// in sysfs, the recording CSV writer, and the command-line options.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, mkdirSync, writeFileSync, symlinkSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { LineSplitter } from '../lib/line-splitter.js';
import { findInSysfs, findTeensy } from '../lib/port-finder.js';
import { Recorder, MAG_WAIT_LINES } from '../lib/recorder.js';
import { parseOptions, UsageError } from '../lib/options.js';
import { ThrottledLog } from '../lib/throttled-log.js';
import { parseLine } from '../shared/protocol.js';

const REPLAY_BIN = process.env.VRDUINO_REPLAY_BIN ?? fileURLToPath(new URL('../../build/vrduino-replay', import.meta.url));

function split(chunks, maxLineBytes) {
  const s = new LineSplitter({ maxLineBytes });
  const lines = [];
  for (const c of chunks) lines.push(...s.split(Buffer.from(c, 'latin1')));
  return { lines, overlong: s.overlong };
}

test('line splitter: lines across chunks, CR removed, over-long lines dropped whole', () => {
  assert.deepEqual(split(['QC 1', '.0 0 0 0\r\nQ', 'G 1\n\n'], 20).lines, ['QC 1.0 0 0 0', 'QG 1', '']);
  const r = split(['short\n', 'x'.repeat(15), 'y'.repeat(15), 'z\nafter\n', 'a'.repeat(21), '\nok\n'], 20);
  assert.deepEqual(r.lines, ['short', 'after', 'ok']);
  assert.equal(r.overlong, 2);
  assert.deepEqual(split(['a'.repeat(20) + '\r\n'], 20).lines, ['a'.repeat(20)], 'exactly the limit passes');
  assert.deepEqual(split(['\xff\xfe\n'], 20).lines, ['\xff\xfe'], 'bytes kept one-to-one for the parser to refuse');
  // Serial reads split lines anywhere: after one byte, at a line's start, between CR and LF.
  assert.deepEqual(split(['Q', 'C 1 0 0 0\n'], 20).lines, ['QC 1 0 0 0'], 'a one-byte start of a line is kept');
  assert.deepEqual(split(['\nab', 'c\n'], 20).lines, ['', 'abc'], 'the rest after a line end at the chunk start');
  assert.deepEqual(split(['\r\nx\r', '\n'], 20).lines, ['', 'x'], 'an empty CR LF line is empty, and a CR of its own is removed');
  assert.deepEqual(split(['a'.repeat(20), '\r\n'], 20).lines, ['a'.repeat(20)], 'exactly the limit, CR LF in the next read');
  assert.deepEqual(split(['a'.repeat(20) + '\r', '\n'], 20).lines, ['a'.repeat(20)], 'exactly the limit, LF in the next read');
  // Noise without line ends is not buffered past the limit (+1 for a CR), however many reads it takes.
  const noise = new LineSplitter({ maxLineBytes: 20 });
  for (let i = 0; i < 50; i++) {
    noise.split(Buffer.alloc(7, 0x55));
    assert.ok(noise.rest.length <= 21, `held ${noise.rest.length} bytes after ${7 * (i + 1)} bytes of noise`);
  }
  assert.deepEqual(noise.split(Buffer.from('tail\nQG 1\n', 'latin1')), ['QG 1'], 'the noisy line is dropped whole, the next one passes');
  assert.equal(noise.overlong, 1);
});

test('port finder: a Teensy (16c0:0483) is found in sysfs, other USB serial devices are not', async () => {
  const root = mkdtempSync(path.join(os.tmpdir(), 'vrduino-sysfs-'));
  try {
    const sys = path.join(root, 'sys');
    const mk = (name, vendor, product) => {
      const usbDev = path.join(sys, 'devices', 'pci0', `usb-${name}`);
      const iface = path.join(usbDev, `${name}:1.0`);
      mkdirSync(path.join(iface, 'tty', name), { recursive: true });
      writeFileSync(path.join(usbDev, 'idVendor'), `${vendor}\n`);
      writeFileSync(path.join(usbDev, 'idProduct'), `${product}\n`);
      mkdirSync(path.join(sys, 'class', 'tty', name), { recursive: true });
      symlinkSync(iface, path.join(sys, 'class', 'tty', name, 'device'));
    };
    mk('ttyACM0', '2341', '0043'); // an Arduino Uno
    mk('ttyACM1', '16C0', '0483'); // a Teensy (upper case as some kernels print it)
    mk('ttyUSB0', '0403', '6001');
    mkdirSync(path.join(sys, 'class', 'tty', 'ttyS0'), { recursive: true });
    assert.deepEqual(findInSysfs({ sysRoot: sys, devRoot: '/dev' }), ['/dev/ttyACM1']);
    assert.deepEqual(findInSysfs({ sysRoot: path.join(root, 'none') }), []);
    // findTeensy (what --auto and a missing --port use) takes the first Teensy of sysfs; with none
    // there it asks the serialport package (whose Linux lister needs udevadm: without it, or when
    // it fails, the answer is null, never a throw). This machine has no Teensy plugged in.
    assert.equal(await findTeensy({ sysRoot: sys, devRoot: '/dev' }), '/dev/ttyACM1');
    const { SerialPort } = await import('serialport');
    const listed = await SerialPort.list().then((ports) => ports.some((p) => (p.vendorId ?? '').toLowerCase() === '16c0'), () => false);
    if (!listed) assert.equal(await findTeensy({ sysRoot: path.join(root, 'none') }), null);
  } finally {
    rmSync(root, { recursive: true, force: true });
  }
});

test('recorder: RAW lines become recording CSV rows; time unwraps and survives a reconnect', async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-rec-'));
  try {
    const file = path.join(dir, 'r.csv');
    const rec = new Recorder(file);
    const raw = (t, gx = 1) => parseLine(`RAW ${t} ${gx.toFixed(3)} 2.000 -3.000 0.1000 9.8100 -0.2000`);
    rec.write(raw(4294966000));
    rec.write(raw(4294967000));
    rec.write(raw(704));            // wrapped: 1000 µs after the previous one
    rec.write(parseLine('QC 1.000 0.000 0.000 0.000')); // not a RAW line: ignored
    rec.write(parseLine('RAW 1704 nan 0.000 0.000 0.0000 0.0000 0.0000')); // non-finite: skipped
    rec.newSegment('board reconnected');
    rec.write(raw(50, 4));          // the counter restarted
    rec.write(raw(1050, 5));
    await rec.close();
    const lines = readFileSync(file, 'utf8').trim().split('\n');
    assert.match(lines[0], /^# VRduino recording/);
    assert.equal(lines[1], 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2');
    const rows = lines.filter((l) => !l.startsWith('#')).slice(1);
    assert.deepEqual(rows, [
      '0.000000,1,2,-3,0.1,9.81,-0.2', '0.001000,1,2,-3,0.1,9.81,-0.2', '0.002000,1,2,-3,0.1,9.81,-0.2',
      '0.003000,4,2,-3,0.1,9.81,-0.2', '0.004000,5,2,-3,0.1,9.81,-0.2',
    ]);
    assert.ok(lines.some((l) => /^# board reconnected; time continues at t_s = 0.003000$/.test(l)));
    assert.equal(rec.rows, 5);
    assert.equal(rec.skipped, 1);
    // What the user is told at exit names the file, the skipped samples and the segments.
    assert.equal(rec.summary(), `recording: 5 samples written to ${file}; skipped 1 samples (1 non-finite, 0 repeated time); `
      + '2 segments (board reconnected or its clock restarted; see the # lines)');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('recorder: RAW lines with the magnetometer give the mag_*_uT columns; a magnetometer that stops is told', async (t) => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-rec-'));
  try {
    const file = path.join(dir, 'm.csv');
    const rec = new Recorder(file);
    rec.write(parseLine('RAW 500 1.000 2.000 -3.000 0.1000 9.8100 -0.2000')); // before the first field: left out
    rec.write(parseLine('RAW 1000 1.000 2.000 -3.000 0.1000 9.8100 -0.2000 19.25 -70.36 -11.55'));
    rec.write(parseLine('RAW 2000 1.000 2.000 -3.000 0.1000 9.8100 -0.2000 19.40 -70.21 -11.40 1.00 2.00 3.00'));
    rec.write(parseLine('RAW 3000 1.000 2.000 -3.000 0.1000 9.8100 -0.2000'));
    await rec.close();
    assert.equal(rec.summary(), `recording: 3 samples written to ${file}`, 'one segment, nothing skipped: nothing more said');
    const lines = readFileSync(file, 'utf8').trim().split('\n');
    // The first comment's opening words are how vrduino-eval/-replay tell a bridge recording
    // (host/filters/RecommendedFilter.cpp, kVrduinoRecording): one made before the magcal columns
    // has only the raw field, which recommended-9d must not take for a calibrated one.
    assert.ok(lines[0].startsWith('# VRduino recording from '), lines[0]);
    assert.equal(lines[1], 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,mag_x_uT,mag_y_uT,mag_z_uT,magcal_x_uT,magcal_y_uT,magcal_z_uT');
    const rows = lines.filter((l) => !l.startsWith('#')).slice(1);
    assert.deepEqual(rows, [
      '0.000000,1,2,-3,0.1,9.81,-0.2,19.25,-70.36,-11.55,nan,nan,nan', // no calibration in use
      '0.001000,1,2,-3,0.1,9.81,-0.2,19.4,-70.21,-11.4,1,2,3', // the raw field, then the calibrated one
      '0.002000,1,2,-3,0.1,9.81,-0.2,19.4,-70.21,-11.4,nan,nan,nan',
    ]);
    assert.ok(lines.some((l) => /^# the magnetometer stopped at t_s = 0.002000; the mag_\*_uT columns repeat its last value, magcal_\*_uT are nan$/.test(l)));
    assert.ok(lines.some((l) => /^# the 1 samples before the magnetometer's first one are not in this file/.test(l)));
    // The project's reader takes the file, nan in the calibrated columns too (the 9D tracker gets
    // the one calibrated field): vrduino-replay, when it is built.
    if (existsSync(REPLAY_BIN)) {
      const out = execFileSync(REPLAY_BIN, ['--filter', 'recommended-9d', file], { encoding: 'utf8' });
      assert.equal(out.trim().split('\n').length, 1 + rows.length, out);
    } else {
      t.diagnostic(`${REPLAY_BIN} is not built: the file was not read back by the project's reader`);
    }

    // The stop is told once, however many rows follow it.
    const stops = path.join(dir, 'stops.csv');
    const rec3 = new Recorder(stops);
    rec3.write(parseLine('RAW 1000 1.000 2.000 -3.000 0.1000 9.8100 -0.2000 19.25 -70.36 -11.55'));
    for (let i = 1; i <= 3; i++) rec3.write(parseLine(`RAW ${1000 + i * 1000} 1.000 2.000 -3.000 0.1000 9.8100 -0.2000`));
    await rec3.close();
    const l3 = readFileSync(stops, 'utf8').trim().split('\n');
    assert.equal(l3.filter((l) => l.startsWith('# the magnetometer stopped')).length, 1, l3.join('\n'));
    assert.equal(l3.filter((l) => /^[0-9]/.test(l)).length, 4);

    const late = path.join(dir, 'late.csv');
    const rec2 = new Recorder(late);
    for (let i = 0; i <= MAG_WAIT_LINES; i++) rec2.write(parseLine(`RAW ${1000 + i} 1.000 2.000 -3.000 0.1000 9.8100 -0.2000`));
    rec2.write(parseLine('RAW 2000 1.000 2.000 -3.000 0.1000 9.8100 -0.2000 19.25 -70.36 -11.55'));
    assert.equal(rec2.rows + rec2.pendingRows, MAG_WAIT_LINES + 2);
    await rec2.close();
    const l2 = readFileSync(late, 'utf8').trim().split('\n');
    assert.equal(l2[1], 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2');
    assert.ok(l2.some((l) => /^# the magnetometer started at t_s = 0.001000/.test(l)));
    assert.equal(l2.filter((l) => /^[0-9]/.test(l)).at(-1), '0.001000,1,2,-3,0.1,9.81,-0.2');
    assert.equal(l2.filter((l) => /^[0-9]/.test(l)).length, MAG_WAIT_LINES + 2);

    const empty = path.join(dir, 'empty.csv');
    await new Recorder(empty).close();
    assert.equal(readFileSync(empty, 'utf8').trim().split('\n')[1], 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('options: defaults, values, and clear errors', () => {
  const d = parseOptions([]);
  assert.equal(d.host, '127.0.0.1');
  assert.equal(d.port, null);
  assert.equal(d.sim, false);
  const o = parseOptions(['--sim', '--http-port=9000', '--replay', 'x.csv', '--record', 'y.csv']);
  assert.equal(o.httpPort, 9000);
  assert.deepEqual(o.simArgs, ['--replay', path.resolve('x.csv')]);
  assert.equal(o.mode, '6');
  assert.deepEqual(parseOptions(['--auto', '--replay', 'r.csv']).simArgs, ['--replay', path.resolve('r.csv')]);
  for (const bad of [['--http-port', 'x'], ['--http-port', '70000'], ['--port'], ['--sim', '--port', 'p'],
    ['--replay', 'f'], ['--mode', '8'], ['--auto', '--sim'], ['--auto', '--port', 'p'], ['--wat'], ['--record', 'f', '--mode', '2'], ['--max-line', '1000'], ['--max-clients', '0'],
    ['--command-rate', 'x'], ['--slow-client-s', '0']]) {
    assert.throws(() => parseOptions(bad), UsageError, bad.join(' '));
  }
});

test('recorder: a board clock restart without a reconnect starts a new segment; repeats and nan are counted and told', async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-rec-'));
  try {
    const file = path.join(dir, 'r.csv');
    const told = [];
    const rec = new Recorder(file, { onSkip: (kind, text) => told.push([kind, text]) });
    const raw = (t) => parseLine(`RAW ${t} 1.000 2.000 3.000 0.1000 0.2000 9.8000`);
    rec.write(raw(5000000));
    rec.write(raw(5001000));
    rec.write(raw(5001000));         // repeated time: skipped
    rec.write(raw(20));              // the board's clock restarted (a reset), no reconnect
    rec.write(raw(1020));
    rec.write(parseLine('RAW 2020 nan 0.000 0.000 0.0000 0.0000 0.0000'));
    await rec.close();
    const rows = readFileSync(file, 'utf8').trim().split('\n').filter((l) => /^\d/.test(l)).map((l) => l.split(',')[0]);
    assert.deepEqual(rows, ['0.000000', '0.001000', '0.002000', '0.003000'], 'no sample after the restart is lost');
    assert.equal(rec.rows, 4);
    assert.deepEqual(rec.skippedBy, { nonFinite: 1, repeated: 1 });
    assert.deepEqual(told.map((t) => t[0]), ['repeated', 'restart', 'nonFinite']);
    assert.match(readFileSync(file, 'utf8'), /# board clock restarted \(from 5001000 to 20 µs\) without a reconnect; time continues at t_s = 0\.002000/);
    assert.match(rec.summary(), /4 samples written .*skipped 2 samples \(1 non-finite, 1 repeated time\); 2 segments/);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('access policy: own names with the port only; a wildcard --host adds this machine\'s addresses', async () => {
  const { AccessPolicy } = await import('../lib/access.js');
  const req = (host, origin) => ({ headers: { host, ...(origin === undefined ? {} : { origin }) } });
  const a = new AccessPolicy({ host: '127.0.0.1' });
  assert.match(a.checkHost(req('127.0.0.1:8081')), /not an address/, 'nothing before the port is known');
  a.setPort(8081);
  for (const h of ['127.0.0.1:8081', 'localhost:8081', 'LOCALHOST:8081', '[::1]:8081']) assert.equal(a.checkHost(req(h)), null, h);
  for (const h of ['127.0.0.1:8082', 'localhost', 'evil.example:8081', '127.0.0.1.nip.io:8081', '']) assert.ok(a.checkHost(req(h)), h);
  assert.equal(a.checkHost({ headers: {} }), 'no Host header');
  assert.equal(a.checkUpgrade(req('localhost:8081', 'http://127.0.0.1:8081')), null);
  assert.match(a.checkUpgrade(req('localhost:8081', 'https://127.0.0.1:8081')), /not a page/);
  assert.match(a.checkUpgrade(req('localhost:8081')), /no Origin header/);
  assert.equal(new AccessPolicy({ allowNoOrigin: true }).checkUpgrade(req('x', undefined)) !== null, true, 'Host still checked');
  const w = new AccessPolicy({ host: '0.0.0.0', addresses: () => ['192.168.1.5', '[fe80::1]'] });
  w.setPort(9000);
  assert.equal(w.checkUpgrade(req('192.168.1.5:9000', 'http://192.168.1.5:9000')), null);
  assert.equal(w.checkHost(req('[fe80::1]:9000')), null);
  assert.ok(w.checkHost(req('192.168.1.6:9000')));
  // Without an injected list, a wildcard --host takes this machine's real addresses (os.networkInterfaces):
  // a page opened on any of them is the bridge's own; a link-local IPv6 address loses its %zone.
  const real = new AccessPolicy({ host: '0.0.0.0' });
  real.setPort(9000);
  const own = Object.values(os.networkInterfaces()).flat().map((i) => i.address.replace(/%.*$/, ''));
  assert.ok(own.length > 0, 'this machine has network interfaces');
  for (const addr of own) {
    const h = addr.includes(':') ? `[${addr.toLowerCase()}]:9000` : `${addr}:9000`;
    assert.equal(real.checkUpgrade(req(h, `http://${h}`)), null, h);
  }
  assert.ok(real.checkHost(req('evil.example:9000')), 'still not a foreign name');
  const n = new AccessPolicy({ host: 'vrduino.local' });
  n.setPort(80);
  assert.equal(n.checkUpgrade(req('vrduino.local', 'http://vrduino.local')), null, 'port 80 may be left out');
});

test('throttled log: one line per kind and interval, the held-back count told later', () => {
  let t = 0;
  const out = [];
  const log = new ThrottledLog((s) => out.push(s), { intervalMs: 1000, now: () => t });
  for (let i = 0; i < 100; i++) log.report('a', `a${i}`);
  log.report('b', 'b0');
  assert.deepEqual(out, ['a0', 'b0']);
  t = 1500;
  log.report('a', 'a100');
  assert.deepEqual(out.at(-1), 'a100 (and 99 more like it not shown)');
  log.report('a', 'a101');
  log.flush({ force: true });
  assert.deepEqual(out.at(-1), '1 more a not shown');
});

test('options: --help names every option the parser takes; integer options take their whole range and no empty value', async () => {
  const { USAGE } = await import('../lib/options.js');
  const source = readFileSync(fileURLToPath(new URL('../lib/options.js', import.meta.url)), 'utf8');
  const taken = [...source.matchAll(/case '(--[a-z-]+)':/g)].map((m) => m[1]).filter((o) => o !== '--max-line');
  assert.ok(taken.length >= 15, taken.join(' '));
  for (const o of taken) assert.match(USAGE, new RegExp(`^  ${o}\\b`, 'm'), `--help names ${o}`);
  // The ends of each range are allowed (e.g. --poll-ms 10 and 60000, --sim-restarts 0), one beyond is not.
  for (const [o, lo, hi] of [['--poll-ms', 10, 60000], ['--max-clients', 1, 10000], ['--sim-restarts', 0, 100], ['--mode', 0, 7]]) {
    for (const v of [lo, hi]) assert.doesNotThrow(() => parseOptions([o, String(v)]), `${o} ${v}`);
    for (const v of [lo - 1, hi + 1]) if (v >= 0) assert.throws(() => parseOptions([o, String(v)]), UsageError, `${o} ${v}`);
  }
  assert.throws(() => parseOptions(['--http-port', '']), /--http-port needs an integer, not ''/);
  assert.equal(parseOptions(['--http-port', '0']).httpPort, 0, '0 = any free port');
});
