// The bridge sends the lines of one serial read as one WebSocket message (joinLines), and the pages
// split it again (splitMessage). Through the real bridge (server.js on a socat pty) to a plain
// WebSocket client and to the probe page in headless Chromium: every line arrives once, complete and
// in order, whether the board's writes hold several lines or cut a line in pieces; several lines do
// share a message; garbage inside a burst is dropped without taking its neighbours along.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { connectClient } from './helpers/ws-client.js';
import { launchBrowser } from './helpers/browser.js';
import { joinLines, splitMessage, parseLine } from '../shared/protocol.js';

let dir;
before(() => { dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-coalesce-test-')); });
after(() => rmSync(dir, { recursive: true, force: true }));

const headLine = (i) => `HEAD ${1000 + 10000 * i} 1.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.00 0.00 ${(i % 100).toFixed(2)}`;

// The board's byte stream for lines 0..n-1, cut into writes of varying size: bursts of many lines,
// single lines, and pieces that end inside a line (even inside its CR LF).
function boardWrites(n, garbageAt = new Set()) {
  let text = '';
  for (let i = 0; i < n; i++) {
    if (garbageAt.has(i)) text += 'HEAD not a number\r\n';
    text += `${headLine(i)}\r\n`;
  }
  const writes = [];
  const sizes = [7, 1, 300, 95, 2000, 40, 3, 97, 600, 1];
  for (let at = 0, k = 0; at < text.length; k++) {
    const size = sizes[k % sizes.length];
    writes.push(text.slice(at, at + size));
    at += size;
  }
  return writes;
}

async function feed(board, writes) {
  for (let i = 0; i < writes.length; i++) {
    board.writeRaw(writes[i]);
    if (i % 3 === 0) await new Promise((r) => setTimeout(r, 2)); // let some reads end mid-line
  }
}

async function waitUntil(pred, ms, what) {
  const deadline = Date.now() + ms;
  while (!pred()) {
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

test('message format: one line is itself, several are joined by \\n and split back in order', () => {
  assert.equal(joinLines(['QC 1 0 0 0']), 'QC 1 0 0 0');
  const lines = [headLine(1), '# mode: 7 HEAD', headLine(2)];
  assert.equal(joinLines(lines), lines.join('\n'));
  assert.deepEqual(splitMessage(joinLines(lines)), lines);
  assert.deepEqual(splitMessage('QC 1 0 0 0'), ['QC 1 0 0 0']);
  assert.deepEqual(splitMessage(42), []);
  for (const l of splitMessage(joinLines(lines))) assert.ok(parseLine(l), l);
});

test('bridge → WebSocket client: every line once, complete, in order; bursts share messages', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b1', hostName: 'h1' });
  const board = new FakeBoard({ path: pty.boardPath });
  await board.open();
  const server = await startServer(['--port', pty.hostPath]);
  try {
    await server.waitFor(/board connected/);
    const c = await connectClient(server.wsUrl);
    const n = 3000;
    const framesBefore = c.frames;
    await feed(board, boardWrites(n, new Set([5, 1234, 2999])));
    const heads = () => c.messages.filter((m) => m.startsWith('HEAD '));
    await waitUntil(() => heads().length >= n, 20000, `${n} HEAD lines`);
    await new Promise((r) => setTimeout(r, 200));
    const got = heads();
    assert.equal(got.length, n, 'no line lost or doubled');
    for (let i = 0; i < n; i++) assert.equal(got[i], headLine(i), `line ${i} complete and in order`);
    assert.ok(c.messages.every((m) => !m.includes('not a number')), 'garbage dropped');
    const frames = c.frames - framesBefore;
    assert.ok(frames < n / 2, `lines of a read share a message: ${frames} messages for ${n} lines`);
    await c.close();
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('bridge → page (Chromium): multi-line messages are split, every line reaches the page in order', async () => {
  const pty = await startPtyPair(dir, { boardName: 'b2', hostName: 'h2' });
  const board = new FakeBoard({ path: pty.boardPath });
  await board.open();
  const server = await startServer(['--port', pty.hostPath]);
  const browser = await launchBrowser();
  try {
    await server.waitFor(/board connected/);
    const page = await browser.newPage();
    const n = 2000;
    await page.goto(`${server.base}/probe.html?probe=${n + 100}&mode=none`);
    await page.waitForFunction(() => window.vrduinoProbe && window.vrduinoProbe.connection.open);
    await feed(board, boardWrites(n, new Set([700])));
    await page.waitForFunction((count) => window.vrduinoProbe.connection.probe.total >= count, n, { timeout: 20000 });
    await new Promise((r) => setTimeout(r, 300));
    const times = await page.evaluate(() => window.vrduinoProbe.connection.probe.boardUs.slice());
    assert.equal(times.length, n, 'every line once');
    for (let i = 0; i < n; i++) assert.equal(times[i], 1000 + 10000 * i, `line ${i} in order`);
    assert.deepEqual(page.errors, []);
  } finally {
    await browser.close();
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});
