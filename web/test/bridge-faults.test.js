// Faults the user must hear about (docs/reliability.md), each against the real thing: recording to
// a missing folder, a read-only file, a full disk (a 16 kB tmpfs when this machine lets us mount
// one, and /dev/full); the HTTP port held by another process and a --host that cannot be bound; a
// serial device the user may not open (chmod 000 pty) or that is not one; the virtual board killed
// under the bridge (restarted) or dying for good (reported, exit 1); its temporary folder removed.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import net from 'node:net';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync, readFileSync, writeFileSync, chmodSync, existsSync, realpathSync, openSync, closeSync, constants as fsConstants } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { SerialPort } from 'serialport';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer, runToExit, unprivileged, unprivilegedProblem } from './helpers/server-process.js';
import { connectClient, parseBridgeStatus } from './helpers/ws-client.js';
import { MAX_LINE_BYTES } from '../shared/protocol.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));
const SIM_BIN = process.env.VRDUINO_SIM_BIN ?? path.join(REPO, 'build', 'vrduino-sim');

let dir;
before(() => {
  dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-faults-test-'));
  chmodSync(dir, 0o755); // the unprivileged bridge must reach the ptys and files in it
});
after(() => {
  spawnSync('umount', [path.join(dir, 'small')], { stdio: 'ignore' });
  rmSync(dir, { recursive: true, force: true });
});

const asUserProblem = unprivilegedProblem(); // file permissions do not bind root: run the bridge as nobody
const status = (pred) => (m) => { const s = parseBridgeStatus(m); return s !== null && pred(s); };
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** A fake board streaming RAW at rateHz on a new pty pair; the bridge runs with `args`. */
async function withBoard(name, { rateHz = 1000, mode = 6 } = {}) {
  const pty = await startPtyPair(dir, { boardName: `${name}-b`, hostName: `${name}-h` });
  const board = new FakeBoard({ path: pty.boardPath, rateHz, mode });
  await board.open();
  return { pty, board, async stop() { await board.stop(); await pty.stop(); } };
}

/** Every data row of a recording has 7 fields and the file ends with a whole row. */
function assertWholeRows(file) {
  const text = readFileSync(file, 'latin1');
  if (text.length > 0) assert.equal(text.at(-1), '\n', 'the file ends at a row end');
  const rows = text.split('\n').slice(0, -1).filter((l) => !l.startsWith('#') && !l.startsWith('t_s'));
  for (const r of rows) assert.equal(r.split(',').length, 7, `whole row: ${r}`);
  return rows.length;
}

test('--record into a missing folder: told at once, exit 1', async () => {
  const file = path.join(dir, 'no-such-folder', 'rec.csv');
  const r = await runToExit(['--port', path.join(dir, 'none'), '--record', file]);
  assert.equal(r.code, 1);
  assert.match(r.stderr, /cannot record to .*no-such-folder\/rec\.csv: its folder does not exist/);
  assert.doesNotMatch(r.stderr, /serving on/);
});

test('--record to a read-only file: told at once, exit 1', { skip: asUserProblem ?? false }, async () => {
  const file = path.join(dir, 'read-only.csv');
  writeFileSync(file, 'keep me\n');
  chmodSync(file, 0o444);
  const r = await runToExit(['--port', path.join(dir, 'none'), '--record', file], { spawnOptions: unprivileged() });
  assert.equal(r.code, 1, r.stderr);
  assert.match(r.stderr, /cannot record to .*read-only\.csv: permission denied/);
  assert.equal(readFileSync(file, 'utf8'), 'keep me\n', 'the file is untouched');
});

test('--record to /dev/full (every write fails with ENOSPC): told at once, exit 1', async () => {
  const r = await runToExit(['--port', path.join(dir, 'none'), '--record', '/dev/full']);
  assert.equal(r.code, 1);
  assert.match(r.stderr, /RECORDING STOPPED: cannot write \/dev\/full: the disk is full/);
});

test('--record on a disk that fills up while recording: told at once and at exit (exit 1), only whole rows', async (t) => {
  const small = path.join(dir, 'small');
  mkdirSync(small);
  const mounted = spawnSync('mount', ['-t', 'tmpfs', '-o', 'size=16k,mode=0777', 'tmpfs', small], { encoding: 'utf8' });
  if (mounted.status !== 0) {
    t.skip(`cannot mount a tmpfs here (${(mounted.stderr || mounted.error?.message || '').trim()}); /dev/full is tested above`);
    return;
  }
  const b = await withBoard('full');
  const file = path.join(small, 'rec.csv');
  const server = await startServer(['--port', b.pty.hostPath, '--record', file]);
  try {
    await server.waitFor(/board connected/);
    b.board.start();
    await server.waitFor(/RECORDING STOPPED: cannot write .*: the disk is full .*holds the first \d+ samples, whole rows/, 20000);
    assert.ok(server.alive(), 'the pages keep streaming');
    const c = await connectClient(server.wsUrl);
    const s = parseBridgeStatus(await c.next(status((x) => x.recording === 'failed' && x.record_lost > 0), 5000, 'status: recording failed'));
    assert.ok(s.recorded > 100);
    await c.close();
    const end = await server.stop();
    assert.equal(end.code, 1, 'a failed recording ends the bridge with exit 1');
    const m = /recording FAILED: .*: the disk is full; it holds the first (\d+) samples \(whole rows\), (\d+) samples after them were not written/.exec(server.stderr);
    assert.ok(m, server.stderr);
    assert.equal(assertWholeRows(file), Number(m[1]), 'the file holds exactly the samples the bridge says');
    assert.ok(Number(m[2]) > 0);
  } finally {
    await server.stop();
    await b.stop();
    spawnSync('umount', [small]);
  }
});

test('a recording that works ends with exit 0 and says how many samples it holds', async () => {
  const b = await withBoard('ok');
  const file = path.join(dir, 'ok.csv');
  const server = await startServer(['--port', b.pty.hostPath, '--record', file]);
  try {
    await server.waitFor(/board connected/);
    b.board.start();
    const c = await connectClient(server.wsUrl);
    await c.next(status((x) => x.recorded > 200), 15000, '200 samples');
    await c.close();
  } finally {
    const end = await server.stop();
    assert.equal(end.code, 0, server.stderr);
    await b.stop();
  }
  const m = /recording: (\d+) samples written to /.exec(server.stderr);
  assert.ok(m, server.stderr);
  assert.equal(assertWholeRows(file), Number(m[1]));
});

test('the HTTP port held by another process: a clear message and exit 1', async () => {
  const holder = net.createServer();
  await new Promise((r) => holder.listen(0, '127.0.0.1', r));
  try {
    const r = await runToExit(['--port', path.join(dir, 'none'), '--http-port', String(holder.address().port)]);
    assert.equal(r.code, 1);
    assert.match(r.stderr, new RegExp(`cannot listen on 127\\.0\\.0\\.1:${holder.address().port}: port ${holder.address().port} is in use`));
    assert.doesNotMatch(r.stderr, /at .*\.js:\d+|unexpected error/, 'no stack trace');
  } finally {
    holder.close();
  }
});

test('a --host that is not an address of this machine, or no known name: a clear message and exit 1', async () => {
  const r = await runToExit(['--port', path.join(dir, 'none'), '--http-port', '0', '--host', '192.0.2.1']);
  assert.equal(r.code, 1);
  assert.match(r.stderr, /cannot listen on 192\.0\.2\.1:0: 192\.0\.2\.1 is not an address of this machine/);
  const n = await runToExit(['--port', path.join(dir, 'none'), '--http-port', '0', '--host', 'no-such-host.invalid']);
  assert.equal(n.code, 1);
  assert.match(n.stderr, /cannot listen on no-such-host\.invalid:0: .*(not a known host name|ENOTFOUND|EAI_AGAIN)/);
});

test('a serial device the user may not open (chmod 000 pty): the bridge says why, names dialout, and keeps trying', { skip: asUserProblem ?? false }, async () => {
  const b = await withBoard('denied', { rateHz: 100, mode: 5 });
  chmodSync(realpathSync(b.pty.hostPath), 0o000);
  const server = await startServer(['--port', b.pty.hostPath], { spawnOptions: unprivileged() });
  try {
    await server.waitFor(/cannot open .*denied-h: permission denied: .*dialout .*still trying/);
    assert.equal((server.stderr.match(/permission denied/g) ?? []).length, 1, 'told once, not at every retry');
    assert.ok(server.alive());
  } finally {
    await server.stop();
    await b.stop();
  }
});

test('a --port that is not a serial device: the bridge says so', async () => {
  const file = path.join(dir, 'not-a-tty');
  writeFileSync(file, 'x');
  const server = await startServer(['--port', file]);
  try {
    await server.waitFor(/cannot open .*not-a-tty: .*not-a-tty is not a serial device/);
  } finally {
    await server.stop();
  }
});

test('a serial device held by another program (a serial monitor\'s lock): the bridge says so, once, and opens it once it is free', async () => {
  const b = await withBoard('busy', { rateHz: 100, mode: 5 });
  // Another descriptor of the host end, never read: closing the monitor is then not the pty's last
  // close, which would end socat (an unplug).
  const keep = openSync(b.pty.hostPath, fsConstants.O_RDWR | fsConstants.O_NOCTTY | fsConstants.O_NONBLOCK);
  const monitor = new SerialPort({ path: b.pty.hostPath, baudRate: 115200, autoOpen: false }); // locks it, as serialport does
  await new Promise((resolve, reject) => monitor.open((e) => (e ? reject(e) : resolve())));
  const server = await startServer(['--port', b.pty.hostPath]);
  try {
    await server.waitFor(/cannot open .*busy-h: .*busy-h is in use by another program \(a serial monitor\?\): .*still trying/);
    await sleep(500); // several retries
    assert.equal((server.stderr.match(/in use by another program/g) ?? []).length, 1, 'told once, not at every retry');
    await new Promise((resolve) => monitor.close(() => resolve()));
    await server.waitFor(/board connected: .*busy-h/);
    // (Lines are not checked here: with the test's extra descriptor open the pty passes none to the
    // bridge; the reconnection's lines are checked by bridge.test.js's unplug test.)
    assert.ok(server.alive());
  } finally {
    if (monitor.isOpen) await new Promise((resolve) => monitor.close(() => resolve()));
    await server.stop();
    closeSync(keep);
    await b.stop();
  }
});

test(`the widest protocol line (HEAD, 515 characters) passes the bridge; longer than ${MAX_LINE_BYTES} does not`, async () => {
  const b = await withBoard('wide', { rateHz: 10, mode: 5 });
  const server = await startServer(['--port', b.pty.hostPath]);
  try {
    const c = await connectClient(server.wsUrl);
    await c.next(status((s) => s.board === 'connected'), 5000, 'board connected');
    const widest = `HEAD 4294967295${' -340282346638528859811704183484516925440.0000'.repeat(8)}${' -340282346638528859811704183484516925440.00'.repeat(3)}`;
    b.board.writeRaw(`${widest}\r\n# ${'y'.repeat(MAX_LINE_BYTES - 1)}\nQC 1.000 0.000 0.000 0.000\n`);
    assert.equal(await c.next((m) => m.startsWith('HEAD '), 3000, 'the wide HEAD line'), widest);
    const s = parseBridgeStatus(await c.next(status((x) => x.lines >= 2), 3000, 'status after both lines'));
    assert.equal(s.garbage, 0, 'the widest line is no garbage');
    assert.equal(s.overlong, 1, 'one character over the limit is over-long');
    assert.ok(c.messages.includes('QC 1.000 0.000 0.000 0.000'));
    assert.ok(!c.messages.some((m) => m.startsWith('# yyy')));
    await c.close();
  } finally {
    await server.stop();
    await b.stop();
  }
});

test('a line that arrives in one-byte reads (its line end alone, or byte by byte) reaches the pages whole', async () => {
  // A USB or pty read may hold a single byte: the '\n' of a line sent a moment after it, or a slow
  // link's every byte. Each read, however short, is part of the stream (mode 99: the fake board
  // sends nothing of its own, so only these bytes are on the line).
  const b = await withBoard('bytes', { rateHz: 10, mode: 99 });
  const server = await startServer(['--port', b.pty.hostPath]);
  const pause = () => new Promise((r) => setTimeout(r, 60));
  try {
    const c = await connectClient(server.wsUrl);
    await c.next(status((s) => s.board === 'connected'), 5000, 'board connected');
    const first = 'QC 0.5000 0.5000 0.5000 0.5000';
    b.board.writeRaw(first);
    await pause();
    b.board.writeRaw('\n');
    await pause();
    const second = 'QC 1.0000 0.0000 0.0000 0.0000';
    for (const ch of `${second}\n`) { b.board.writeRaw(ch); await pause(); }
    for (let i = 0; i < 50 && !c.messages.includes(second); i++) await pause();
    assert.ok(c.messages.includes(second), `the byte-by-byte line: ${JSON.stringify(c.messages.filter((m) => m.startsWith('QC')))}`);
    assert.ok(c.messages.includes(first), `the line whose end came alone: ${JSON.stringify(c.messages.filter((m) => m.startsWith('QC')))}`);
    assert.ok(!c.messages.some((m) => m.startsWith('QC') && m !== first && m !== second), 'no merged or cut lines');
    await c.close();
  } finally {
    await server.stop();
    await b.stop();
  }
});

test('the virtual board killed under the bridge is restarted; at exit its temporary folder is gone', { skip: !existsSync(SIM_BIN) && `no ${SIM_BIN}` }, async () => {
  const server = await startServer(['--sim', '--sim-bin', SIM_BIN, '--mode', '5']);
  try {
    const m = /virtual board started \(pid (\d+)\): .* --pty (\S+)/.exec(server.stderr);
    assert.ok(m, server.stderr);
    const [pid, ptyPath] = [Number(m[1]), m[2]];
    const c = await connectClient(server.wsUrl);
    await c.next((x) => x.startsWith('QC '), 10000, 'QC lines');
    process.kill(pid, 'SIGKILL');
    await server.waitFor(/the virtual board ended \(killed by SIGKILL.*\); restarting it \(1 of at most 3\)/, 5000);
    await server.waitFor(/virtual board restarted/, 10000);
    await server.waitFor(/board connected: .*\n(.|\n)*board connected: /, 10000);
    const n0 = c.messages.length;
    await c.next((x) => x.startsWith('QC ') && c.messages.length > n0, 10000, 'QC lines from the restarted board');
    await c.close();
    const end = await server.stop();
    assert.equal(end.code, 0);
    assert.equal(existsSync(path.dirname(ptyPath)), false, `${path.dirname(ptyPath)} removed`);
  } finally {
    await server.stop();
  }
});

test('the virtual board\'s start-up lines reach the bridge (serialport flushes the terminal when it opens it)', { skip: !existsSync(SIM_BIN) && `no ${SIM_BIN}` }, async () => {
  // The bridge prints the board's lines; the first ones are the banner and the calibration's
  // instruction, which a board only sends once. They used to be lost: the virtual board wrote them
  // as soon as the pty was opened, and node-serialport's open ends with tcflush(TCIOFLUSH).
  const server = await startServer(['--sim', '--sim-bin', SIM_BIN], { quiet: false });
  try {
    const deadline = Date.now() + 10000;
    while (!/# calibration done/.test(server.stdout) && Date.now() < deadline) await sleep(50);
    const lines = server.stdout.split('\n');
    const first = lines.findIndex((l) => l.includes('# VRduino toolkit: send ? for the list of commands'));
    assert.ok(first >= 0, `no banner in:\n${server.stdout.slice(0, 2000)}`);
    const calibrating = lines.findIndex((l) => l.includes('# calibrating: hold the board still'));
    const done = lines.findIndex((l) => l.includes('# calibration done'));
    assert.ok(first < calibrating && calibrating < done, server.stdout.slice(0, 2000));
  } finally {
    await server.stop();
  }
});

test('a virtual board that keeps dying: restarted a bounded number of times, then the reason and exit 1', async () => {
  // A stand-in that makes its pty link and dies after 0.3 s with two lines (one write): the reason
  // told is the last one.
  const bin = path.join(dir, 'dying-sim.sh');
  writeFileSync(bin, '#!/bin/sh\nln -s /dev/null "$2"\nsleep 0.3\nprintf "vrduino-sim: reading the IMU\\nvrduino-sim: IMU not found\\n" >&2\nexit 3\n');
  chmodSync(bin, 0o755);
  const r = await runToExit(['--sim', '--sim-bin', bin, '--sim-restarts', '2', '--http-port', '0'], { timeoutMs: 20000 });
  assert.equal(r.code, 1, r.stderr);
  assert.match(r.stderr, /the virtual board ended \(exit code 3; its last message: vrduino-sim: IMU not found\); restarting it \(1 of at most 2\)/);
  assert.match(r.stderr, /restarting it \(2 of at most 2\)/);
  assert.match(r.stderr, /the virtual board ended \(exit code 3.*\); it was restarted 2 times already \(--sim-restarts 2\): stopping/);
  const ptyDir = /--pty (\S+)\/tty/.exec(r.stderr)[1];
  assert.equal(existsSync(ptyDir), false, 'its temporary folder is removed');
});

test('standard output piped to a program that never reads: the bridge\'s memory stays bounded, the pages get every line', async () => {
  const b = await withBoard('pipe', { rateHz: 100, mode: 0 });
  // The bridge's stdout is a pipe nobody reads (startServer keeps it; here printing is on).
  const server = await startServer(['--port', b.pty.hostPath], { quiet: false });
  server.child.stdout.pause();
  try {
    const c = await connectClient(server.wsUrl);
    await c.next(status((s) => s.board === 'connected'), 5000, 'board connected');
    let seq = 0;
    for (let burst = 0; burst < 20; burst++) {
      let text = '';
      for (let i = 0; i < 2000; i++, seq++) text += `RAW ${seq} ${'1'.repeat(40)}.000 2.000 3.000 4.0000 5.0000 6.0000\n`;
      b.board.writeRaw(text);
      await sleep(50);
    }
    const last = `RAW ${seq - 1} `;
    for (let i = 0; i < 300 && !c.messages.some((m) => m.startsWith(last)); i++) await sleep(100);
    assert.equal(c.messages.filter((m) => m.startsWith('RAW ')).length, seq, 'the page got every line');
    await server.waitFor(/standard output does not keep up: \d+ lines not printed so far/);
    await c.close();
  } finally {
    server.child.stdout.resume();
    await server.stop();
    await b.stop();
  }
  assert.match(server.stderr, /\d+ lines were not printed: standard output did not keep up/);
});

test('a --port that does not exist: the bridge says it waits for it and why', async () => {
  const server = await startServer(['--port', path.join(dir, 'missing-dev')]);
  try {
    await server.waitFor(/waiting for .*missing-dev \(not there yet: is the board plugged in, is the path right\?\)/);
    assert.ok(server.alive());
  } finally {
    await server.stop();
  }
});

test('recording while the board is unplugged and plugged back (socat pty pair): whole rows, the break noted, exit 0', async () => {
  let pty = await startPtyPair(dir, { boardName: 'rp-b', hostName: 'rp-h' });
  let board = new FakeBoard({ path: pty.boardPath, rateHz: 1000, mode: 6 });
  await board.open();
  const file = path.join(dir, 'replug.csv');
  const server = await startServer(['--port', pty.hostPath, '--record', file]);
  let end;
  try {
    await server.waitFor(/board connected/);
    board.start();
    const c = await connectClient(server.wsUrl);
    await c.next(status((s) => s.recorded > 200), 15000, '200 samples');
    await board.stop();
    await pty.stop(); // unplugged
    await server.waitFor(/board disconnected/);
    pty = await startPtyPair(dir, { boardName: 'rp-b', hostName: 'rp-h' });
    board = new FakeBoard({ path: pty.boardPath, rateHz: 1000, mode: 6 });
    await board.open();
    await server.waitFor(/board connected(.|\n)*board connected/, 10000);
    board.start();
    const before = parseBridgeStatus(await c.next(status(() => true), 3000, 'status')).recorded;
    await c.next(status((s) => s.recorded > before + 200), 15000, '200 more samples');
    await c.close();
  } finally {
    end = await server.stop();
    await board.stop();
    await pty.stop();
  }
  assert.equal(end.code, 0, server.stderr);
  const m = /recording: (\d+) samples written to .*; 2 segments/.exec(server.stderr);
  assert.ok(m, server.stderr);
  assert.equal(assertWholeRows(file), Number(m[1]));
  const text = readFileSync(file, 'utf8');
  assert.match(text, /\n# board reconnected; time continues at t_s = \d+\.\d{6}\n/);
  const times = text.split('\n').filter((l) => /^\d/.test(l)).map((l) => Number(l.split(',')[0]));
  for (let i = 1; i < times.length; i++) assert.ok(times[i] > times[i - 1], `t_s increases at row ${i}`);
});
