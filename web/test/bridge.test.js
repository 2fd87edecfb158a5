// The bridge (web/server.js as a child process) between a pty "board" and WebSocket clients:
// two clients at once, a client leaving mid-stream, garbage and over-long lines, refused page
// commands, the board unplugged (pty closed) and plugged back, and the recorder.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, readFileSync, renameSync } from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { connectClient, parseBridgeStatus } from './helpers/ws-client.js';
import { parseLine } from '../shared/protocol.js';

let dir;
before(() => { dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-bridge-test-')); });
after(() => rmSync(dir, { recursive: true, force: true }));

const isQC = (m) => m.startsWith('QC ');
const status = (pred) => (m) => { const s = parseBridgeStatus(m); return s !== null && pred(s); };

test('two clients get the same lines; one leaving mid-stream does not disturb the other', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b1', hostName: 'h1' });
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 200, mode: 2 });
  await board.open();
  board.start();
  const server = await startServer(['--port', pty.hostPath]);
  try {
    const a = await connectClient(server.wsUrl);
    const b = await connectClient(server.wsUrl);
    await a.next(isQC);
    await b.next(isQC);
    await new Promise((r) => setTimeout(r, 200));
    await b.close(); // leaves mid-stream
    const before = a.messages.filter(isQC).length;
    await new Promise((r) => setTimeout(r, 500));
    const after = a.messages.filter(isQC).length;
    assert.ok(after - before > 40, `the remaining client keeps receiving (${after - before} QC lines in 0.5 s)`);
    // Both saw one stream: b's QC lines are a contiguous run of a's.
    const aQC = a.messages.filter(isQC);
    const bQC = b.messages.filter(isQC);
    assert.ok(bQC.length > 5);
    const start = aQC.indexOf(bQC[0]);
    assert.ok(start >= 0, 'b saw lines a saw');
    for (const m of [...a.messages, ...b.messages]) assert.ok(parseLine(m), `every message is a protocol line: ${m}`);
    const s = parseBridgeStatus(await a.next(status((x) => x.clients === 1), 3000, 'status with 1 client'));
    assert.equal(s.board, 'connected');
    assert.ok(s.rate > 500, `status reports the line rate (${s.rate}/s for 4 lines × 200 Hz)`);
    await a.close();
    assert.ok(server.alive());
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('garbage and over-long board lines are dropped and counted; the bridge keeps running', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b2', hostName: 'h2' });
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 50, mode: 5 });
  await board.open();
  const server = await startServer(['--port', pty.hostPath]);
  try {
    const c = await connectClient(server.wsUrl);
    await c.next(status((s) => s.board === 'connected'), 5000, 'board connected');
    board.writeRaw('hello world\nQC 1 2 3\n\xff\xfe\x00\x01binary\nQC nanx 0 0 0\n');
    board.writeRaw(`QC ${'7'.repeat(600)} 0 0 0\n`);              // over-long, with a line end
    board.writeRaw(`${'x'.repeat(5000)}`);                          // no line end for 5000 bytes...
    board.writeRaw('\nQC 0.500 0.500 0.500 0.500\n');               // ...then a good line
    const good = await c.next(isQC, 3000, 'the good line after the noise');
    assert.equal(good, 'QC 0.500 0.500 0.500 0.500');
    const s = parseBridgeStatus(await c.next(status((x) => x.garbage >= 4 && x.overlong >= 2), 3000, 'counters'));
    assert.equal(s.garbage, 4);
    assert.equal(s.overlong, 2);
    assert.equal(s.lines, 1);
    assert.ok(!c.messages.some((m) => m.includes('hello') || m.includes('xxxx')), 'no garbage reached the page');
    await server.waitFor(/dropped 4 garbage and 2 over-long lines/);
    board.start(); // and it goes on streaming
    const n0 = c.messages.filter(isQC).length;
    await new Promise((r) => setTimeout(r, 400));
    assert.ok(c.messages.filter(isQC).length - n0 > 10);
    assert.ok(server.alive());
    await c.close();
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('a page byte that is not a protocol command is refused; a command byte reaches the board', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b3', hostName: 'h3' });
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 50, mode: 5 });
  await board.open();
  const server = await startServer(['--port', pty.hostPath]);
  try {
    const c = await connectClient(server.wsUrl);
    await c.next(status((s) => s.board === 'connected'), 5000, 'board connected');
    for (const bad of ['x', '8', 'd', '12', 'rr', '\n']) {
      c.send(bad);
      await c.next((m) => /^# bridge: refused=\d+/.test(m), 2000, `refusal of ${JSON.stringify(bad)}`);
    }
    c.send('7');
    await c.next((m) => m === '# mode: 7 HEAD', 2000, 'the board acknowledges mode 7');
    c.send('r');
    await new Promise((r) => setTimeout(r, 200));
    assert.deepEqual(board.received, ['7', 'r'], 'only the command bytes reached the board');
    const s = parseBridgeStatus(await c.next(status(() => true), 2000, 'status'));
    assert.equal(s.refused, 6);
    assert.ok(server.alive());
    await c.close();
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('board unplugged (pty closed) and plugged back: the bridge tells the user and reconnects', async () => {
  let pty = await startPtyPair(dir, { boardName: 'b4', hostName: 'h4' });
  let board = new FakeBoard({ path: pty.boardPath, rateHz: 100, mode: 5 });
  await board.open();
  board.start();
  const server = await startServer(['--port', pty.hostPath, '--mode', '5']);
  try {
    const c = await connectClient(server.wsUrl);
    await c.next(isQC);
    await board.stop();
    await pty.stop(); // unplugged
    await c.next(status((s) => s.board === 'disconnected'), 5000, 'status: disconnected')
      .catch((e) => { throw new Error(`${e.message}\n${server.stderr}`); });
    await server.waitFor(/board disconnected: .*waiting for it to come back/);
    await new Promise((r) => setTimeout(r, 300));
    assert.ok(server.alive());
    // Plugged back: the board is up before its host end appears under the old name (like a
    // Teensy, whose sketch runs before the USB device enumerates).
    pty = await startPtyPair(dir, { boardName: 'b4', hostName: 'h4-new' });
    board = new FakeBoard({ path: pty.boardPath, rateHz: 100, mode: 0 });
    await board.open();
    board.start();
    renameSync(pty.hostPath, path.join(dir, 'h4'));
    await c.next(status((s) => s.board === 'connected'), 5000, 'status: connected again');
    await c.next(isQC, 3000, 'lines again (the bridge re-sent --mode 5)');
    assert.equal((server.stderr.match(/board connected/g) ?? []).length, 2);
    assert.ok(board.received.includes('5'));
    await c.close();
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('--record switches the board to RAW and writes the recording CSV', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b5', hostName: 'h5' });
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 1000, mode: 2 });
  await board.open();
  const file = path.join(dir, 'rec.csv');
  const server = await startServer(['--port', pty.hostPath, '--record', file]);
  try {
    await server.waitFor(/board connected/);
    // Streaming starts once the bridge has the port open: 1 kHz into a pty nobody reads yet
    // sometimes stalled socat's relay for good (seen on the loaded test machine).
    board.start();
    // Wait for the rows rather than a fixed time: a loaded machine may take longer to switch modes.
    const countRows = () => {
      try { return readFileSync(file, 'utf8').split('\n').filter((l) => /^[0-9]/.test(l)).length; } catch { return 0; }
    };
    for (let waited = 0; countRows() <= 300 && waited < 20000; waited += 100) {
      await new Promise((r) => setTimeout(r, 100));
    }
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
  assert.ok(board.received.includes('6'), 'RAW mode requested');
  const lines = readFileSync(file, 'utf8').trim().split('\n');
  assert.ok(lines[0].startsWith('# '));
  assert.equal(lines[1], 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2');
  const rows = lines.slice(2).filter((l) => !l.startsWith('#')).map((l) => l.split(',').map(Number));
  assert.ok(rows.length > 300, `${rows.length} rows (more than 300 expected within 20 s at 1 kHz); the bridge said:\n${server.stderr}`);
  assert.equal(rows[0][0], 0);
  for (let i = 1; i < rows.length; i++) assert.ok(rows[i][0] > rows[i - 1][0], 'time increases');
  const span = rows.at(-1)[0] - rows[0][0];
  assert.ok(Math.abs(span - (rows.length - 1) / 1000) < 0.05, `t_s follows the board clock (${span} s)`);
  assert.deepEqual(rows[5].slice(1), [0.1, 30, -0.1, 0.01, 9.81, 0.02]);
});

test('pages, shared modules and three.js are served; other paths are not', async () => {
  const server = await startServer(['--port', path.join(dir, 'no-such-board')]);
  try {
    for (const [p, type] of [['/', 'text/html'], ['/visualizer.html', 'text/html'], ['/render.html', 'text/html'],
      ['/shared/protocol.js', 'text/javascript'], ['/three/three.module.js', 'text/javascript'],
      ['/three/three.core.js', 'text/javascript'], ['/three/addons/geometries/TeapotGeometry.js', 'text/javascript']]) {
      const res = await fetch(server.base + p);
      assert.equal(res.status, 200, p);
      assert.ok(res.headers.get('content-type').startsWith(type), `${p}: ${res.headers.get('content-type')}`);
    }
    for (const p of ['/../package.json', '/%2e%2e/package.json', '/shared/../../package.json', '/nope.html', '/%E0%A4%A']) {
      const res = await fetch(server.base + p);
      assert.equal(res.status, 404, p);
    }
    // fetch() and the URL parser fold '..' and '%2e%2e' away before the request leaves, so those
    // paths above never reach the bridge as written. A raw request can send them, and '%2f' (an
    // encoded '/') survives URL parsing: decoded, it climbs out of the served folders to the
    // repository's own files. The bridge must answer those with 404 as well, and not with the file.
    const raw = (urlPath, method = 'GET') => new Promise((resolve, reject) => {
      const u = new URL(server.base);
      const req = http.request({ host: u.hostname, port: u.port, path: urlPath, method }, (res) => {
        let body = '';
        res.setEncoding('utf8');
        res.on('data', (d) => { body += d; });
        res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body }));
      });
      req.on('error', reject);
      req.end();
    });
    for (const p of ['/shared/..%2fpackage.json', '/..%2fpackage.json', '/shared/..%2f..%2fweb%2fpackage.json',
      '/three/..%2f..%2f..%2fpackage.json', '/three/addons/..%2f..%2f..%2f..%2fpackage.json', '/%2e%2e%2fpackage.json']) {
      const res = await raw(p);
      assert.equal(res.status, 404, `${p}: ${res.body.slice(0, 60)}`);
      assert.ok(!res.body.includes('"dependencies"'), `${p} must not serve package.json`);
    }
    // The pages carry non-ASCII text (µ, °, ·): they are served as UTF-8, or a browser guesses another charset.
    const index = await raw('/');
    assert.equal(index.headers['content-type'], 'text/html; charset=utf-8');
    assert.equal((await raw('/shared/protocol.js')).headers['content-type'], 'text/javascript; charset=utf-8');
    // HEAD answers the headers of GET without a body; other methods are refused with 405.
    const head = await raw('/', 'HEAD');
    assert.equal(head.status, 200);
    assert.equal(head.body, '');
    assert.equal(Number(head.headers['content-length']), Buffer.byteLength(index.body));
    const post = await raw('/', 'POST');
    assert.equal(post.status, 405);
    assert.equal(post.headers.allow, 'GET, HEAD');
    await server.waitFor(/waiting for .*no-such-board/);
    assert.ok(server.alive(), 'a missing board is waited for, not fatal');
  } finally {
    await server.stop();
  }
});
