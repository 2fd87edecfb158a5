// Who may use the bridge (docs/reliability.md): only its own pages. A page of another origin in
// real headless Chromium cannot open the WebSocket (and so cannot drive the board), a name that
// merely resolves to 127.0.0.1 (DNS rebinding, simulated with Chromium's host resolver rules) gets
// neither pages nor WebSocket, raw clients with a foreign Origin or Host or without Origin are
// refused, and the limits on clients and commands hold — each refusal counted and logged without
// flooding the terminal.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import { mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import WebSocket from 'ws';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { connectClient, parseBridgeStatus } from './helpers/ws-client.js';
import { launchBrowser } from './helpers/browser.js';

let dir;
before(() => { dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-security-test-')); });
after(() => rmSync(dir, { recursive: true, force: true }));

const status = (pred) => (m) => { const s = parseBridgeStatus(m); return s !== null && pred(s); };

/** Tries a WebSocket with the given headers; resolves 'open' or the HTTP status of the refusal. */
function tryWebSocket(url, { origin, headers = {} } = {}) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url, origin === undefined ? { headers } : { origin, headers });
    ws.on('open', () => { ws.close(); resolve('open'); });
    ws.on('unexpected-response', (_req, res) => { resolve(res.statusCode); res.resume(); ws.terminate(); });
    ws.on('error', () => resolve('error'));
  });
}

function httpGet(port, urlPath, headers) {
  return new Promise((resolve, reject) => {
    const req = http.get({ host: '127.0.0.1', port, path: urlPath, headers }, (res) => { res.resume(); resolve(res.statusCode); });
    req.on('error', reject);
  });
}

// The script a page runs to open the bridge's WebSocket and, if it opens, drive the board.
const ATTACK = (wsUrl) => `
  window.result = { opened: false, closed: null };
  const ws = new WebSocket(${JSON.stringify(wsUrl)});
  ws.onopen = () => { window.result.opened = true; ws.send('6'); ws.send('b'); ws.send('r'); };
  ws.onclose = (e) => { window.result.closed = e.code; };`;

test('a page of another origin in Chromium cannot open the WebSocket or drive the board; the bridge\'s own page can', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b1', hostName: 'h1' });
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 50, mode: 5 });
  await board.open();
  const server = await startServer(['--port', pty.hostPath]);
  // The other origin: a second tiny HTTP server on another port, serving the attacking page.
  const other = http.createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html' }).end(`<!doctype html><title>other</title><script>${ATTACK(server.wsUrl)}</script>`);
  });
  await new Promise((r) => other.listen(0, '127.0.0.1', r));
  const otherBase = `http://127.0.0.1:${other.address().port}`;
  const browser = await launchBrowser({ args: ['--host-resolver-rules=MAP rebind.test 127.0.0.1'] });
  try {
    await server.waitFor(/board connected/);
    const page = await browser.newPage();
    await page.goto(`${otherBase}/`);
    await page.waitForFunction(() => window.result.closed !== null, null, { timeout: 10000 });
    const foreign = await page.evaluate(() => window.result);
    assert.equal(foreign.opened, false, 'the foreign page never had an open WebSocket');
    assert.equal(foreign.closed, 1006);
    await server.waitFor(new RegExp(`refused a WebSocket .*Origin "${otherBase}" is not a page of this bridge`));

    // DNS rebinding: a name that resolves to 127.0.0.1, with the bridge's port, is another site.
    const rebound = await page.goto(`http://rebind.test:${server.port}/`);
    assert.equal(rebound.status(), 403, 'no page for a foreign Host');
    await page.evaluate(ATTACK(`ws://rebind.test:${server.port}/ws`));
    await page.waitForFunction(() => window.result.closed !== null, null, { timeout: 10000 });
    assert.equal((await page.evaluate(() => window.result)).opened, false, 'no WebSocket for a foreign Host');
    await server.waitFor(/refused a WebSocket .*Host "rebind\.test:\d+" is not an address of this bridge/);
    await new Promise((r) => setTimeout(r, 300));
    assert.deepEqual(board.received, [], 'no command reached the board');

    // The control: the same script on the bridge's own page opens the WebSocket and reaches the board.
    await page.goto(`${server.base}/`);
    await page.evaluate(ATTACK(server.wsUrl));
    await page.waitForFunction(() => window.result.opened, null, { timeout: 10000 });
    for (let i = 0; i < 50 && board.received.length < 3; i++) await new Promise((r) => setTimeout(r, 100));
    assert.deepEqual(board.received, ['6', 'b', 'r']);
    await page.close();
  } finally {
    await browser.close();
    other.close();
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('raw clients: foreign Origin, foreign Host and no Origin are refused (403); --allow-no-origin admits programs', async () => {
  const server = await startServer(['--port', path.join(dir, 'no-board')]);
  try {
    const p = server.port;
    assert.equal(await tryWebSocket(server.wsUrl, { origin: 'http://evil.example' }), 403);
    assert.equal(await tryWebSocket(server.wsUrl, { origin: `http://127.0.0.1:${p + 1}` }), 403, 'another port is another origin');
    assert.equal(await tryWebSocket(server.wsUrl, { origin: 'null' }), 403, 'a file:// page');
    assert.equal(await tryWebSocket(server.wsUrl, { origin: `http://localhost:${p}`, headers: { Host: `evil.example:${p}` } }), 403);
    assert.equal(await tryWebSocket(server.wsUrl, {}), 403, 'no Origin');
    assert.equal(await tryWebSocket(server.wsUrl, { origin: `http://127.0.0.1:${p}` }), 'open');
    assert.equal(await tryWebSocket(`ws://localhost:${p}/ws`, { origin: `http://localhost:${p}` }), 'open');
    assert.equal(await httpGet(p, '/', { Host: `evil.example:${p}` }), 403, 'HTTP with a foreign Host');
    assert.equal(await httpGet(p, '/', { Host: `127.0.0.1.evil.example:${p}` }), 403);
    assert.equal(await httpGet(p, '/', { Host: `localhost:${p}` }), 200);
    await server.waitFor(/refused a WebSocket .*no Origin header .*--allow-no-origin/);
    await server.waitFor(/refused an HTTP request .*Host "evil\.example:\d+"/);
    const c = await connectClient(server.wsUrl);
    const s = parseBridgeStatus(await c.next(status(() => true), 3000, 'status'));
    assert.equal(s.refused_clients, 5);
    await c.close();
  } finally {
    await server.stop();
  }
  const open = await startServer(['--port', path.join(dir, 'no-board'), '--allow-no-origin']);
  try {
    assert.equal(await tryWebSocket(open.wsUrl, {}), 'open', 'a program without Origin, when allowed');
    assert.equal(await tryWebSocket(open.wsUrl, { origin: 'http://evil.example' }), 403, 'a foreign page still not');
  } finally {
    await open.stop();
  }
});

test('refusals are counted exactly but logged without flooding; client and command limits hold', async () => {
  const server = await startServer(['--port', path.join(dir, 'no-board'), '--max-clients', '2', '--command-rate', '5']);
  try {
    const attempts = 300;
    const results = await Promise.all(Array.from({ length: attempts }, () => tryWebSocket(server.wsUrl, { origin: 'http://evil.example' })));
    assert.ok(results.every((r) => r === 403));
    const a = await connectClient(server.wsUrl);
    const b = await connectClient(server.wsUrl);
    assert.equal(await tryWebSocket(server.wsUrl, {}), 403, 'refused for its Origin first');
    assert.equal(await tryWebSocket(server.wsUrl, { origin: new URL(server.base).origin }), 503, 'a third client');
    const s = parseBridgeStatus(await a.next(status((x) => x.clients === 2), 3000, 'status'));
    assert.equal(s.refused_clients, attempts + 2);
    // Commands: 5 per second per client; 60 at once → about 5 handled, the rest refused and counted.
    for (let i = 0; i < 60; i++) a.send('x');
    const t = parseBridgeStatus(await a.next(status((x) => x.rate_limited > 0), 3000, 'rate-limited count'));
    assert.ok(t.rate_limited >= 50 && t.rate_limited <= 55, `rate_limited=${t.rate_limited}`);
    assert.ok(t.refused >= 5 && t.refused <= 10, `refused=${t.refused} (handled and refused as not commands)`);
    await b.close();
    await new Promise((r) => setTimeout(r, 100));
    const c = await connectClient(server.wsUrl); // room again
    await c.close();
    await a.close();
    await new Promise((r) => setTimeout(r, 1200)); // the held-back counts are told after a second
    const wsLines = server.stderr.split('\n').filter((l) => l.includes('refused a WebSocket'));
    assert.ok(wsLines.length >= 1 && wsLines.length <= 6, `${wsLines.length} log lines for ${attempts + 2} refusals:\n${wsLines.join('\n')}`);
    assert.match(server.stderr, /more like it not shown|more refused WebSockets \(origin\) not shown/);
    // The user is told that a page went over the rate (once, then throttled), not only counted.
    assert.match(server.stderr, /refused commands from page \S+: more than 5 per second \(--command-rate\)/);
    const cmdLines = server.stderr.split('\n').filter((l) => /refused (a page command|commands from page)/.test(l));
    assert.ok(cmdLines.length <= 6, `${cmdLines.length} log lines for 60 refused commands`);
    assert.ok(server.alive());
  } finally {
    await server.stop();
  }
});

test('a page message longer than 64 bytes closes that client (1009) before the bridge buffers it; the bridge and others go on', async () => {
  // Pages send one command byte per message; a hostile or broken client that sends megabytes must
  // not make the bridge read them into memory: the ws server's maxPayload (ws-hub maxMessageBytes)
  // closes it with 1009 "message too big". A message of exactly 64 bytes is still taken (and
  // refused as not a command, like any other text).
  const server = await startServer(['--port', path.join(dir, 'no-board')]);
  try {
    const other = await connectClient(server.wsUrl);
    const big = await connectClient(server.wsUrl);
    const closed = new Promise((resolve) => big.socket.on('close', (code) => resolve(code)));
    big.socket.send('x'.repeat(4 * 1024 * 1024));
    const within = (p, ms) => Promise.race([p, new Promise((r) => setTimeout(() => r('still open'), ms))]);
    assert.equal(await within(closed, 5000), 1009, 'closed as too big');
    big.socket.terminate();
    const fits = await connectClient(server.wsUrl);
    const fitsClosed = new Promise((resolve) => fits.socket.on('close', (code) => resolve(code)));
    fits.socket.send('y'.repeat(64));
    const s = parseBridgeStatus(await other.next(status((x) => x.refused >= 1), 3000, 'the 64-byte message refused as not a command'));
    assert.equal(s.refused, 1);
    assert.equal(await within(fitsClosed, 300), 'still open', 'a 64-byte message does not close its client');
    assert.ok(server.alive());
    await fits.close();
    await other.close();
  } finally {
    await server.stop();
  }
});
