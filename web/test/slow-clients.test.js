// Slow pages cannot make the bridge's memory grow (docs/reliability.md): clients that never read
// (their sockets paused, like a frozen tab) skip lines once their send backlog passes the limit, and
// are disconnected when they stay behind for --slow-client-s; a page that reads loses nothing. The
// checks are on the bridge's own counters (largest backlog, lines skipped, disconnections); its
// memory is printed for information (web/bench/soak.js measures it over minutes).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { connectClient, parseBridgeStatus } from './helpers/ws-client.js';
import { MAX_CHUNK_BYTES } from '../lib/serial-reader.js';

let dir;
before(() => { dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-slow-test-')); });
after(() => rmSync(dir, { recursive: true, force: true }));

const status = (pred) => (m) => { const s = parseBridgeStatus(m); return s !== null && pred(s); };
const BACKLOG_LIMIT = 64 * 1024; // ws-hub.js maxBufferedBytes
// One message holds the lines of one serial read, at most MAX_CHUNK_BYTES: the backlog check lets
// one more message in while the backlog is below the limit.
const NEVER_READING = 12;

test(`${NEVER_READING} never-reading clients: backlog capped, lines skipped and counted, clients dropped; the reading client loses none`, async () => {
  const pty = await startPtyPair(dir, { boardName: 'b', hostName: 'h' });
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 100, mode: 0 });
  await board.open();
  const server = await startServer(['--port', pty.hostPath, '--slow-client-s', '2', '--max-clients', '20']);
  try {
    const reader = await connectClient(server.wsUrl);
    await reader.next(status((s) => s.board === 'connected'), 5000, 'board connected');
    const stalled = [];
    for (let i = 0; i < NEVER_READING; i++) {
      const c = await connectClient(server.wsUrl);
      c.socket._socket.pause(); // never reads again: the kernel buffers fill, then the bridge's queue
      stalled.push(c);
    }
    const rssStartKb = server.rssKb();
    // Bursts of numbered RAW lines, 120 bytes each: 40 bursts × 2000 lines ≈ 9.6 MB per client.
    let seq = 0;
    for (let burst = 0; burst < 40; burst++) {
      let text = '';
      for (let i = 0; i < 2000; i++, seq++) text += `RAW ${seq} ${'1'.repeat(40)}.000 2.000 3.000 ${'4'.repeat(30)}.0000 5.0000 6.0000\n`;
      board.writeRaw(text);
      await new Promise((r) => setTimeout(r, 100));
    }
    const total = seq;
    const last = `RAW ${total - 1} `;
    for (let i = 0; i < 300 && !reader.messages.some((m) => m.startsWith(last)); i++) await new Promise((r) => setTimeout(r, 100));
    const rssEndKb = server.rssKb();
    const got = reader.messages.filter((m) => m.startsWith('RAW ')).map((m) => Number(m.split(' ')[1]));
    assert.equal(got.length, total, `the reading client got every line (${got.length} of ${total})`);
    for (let i = 0; i < total; i++) if (got[i] !== i) assert.fail(`line ${i} out of order or lost (got ${got[i]})`);
    const s = parseBridgeStatus(await reader.next(status((x) => x.slow_disconnects >= NEVER_READING), 15000, 'all stalled clients dropped'));
    assert.equal(s.slow_disconnects, NEVER_READING);
    assert.equal(s.clients, 1);
    assert.ok(s.skipped > 0, 'lines were skipped for the stalled clients');
    assert.ok(s.max_backlog <= BACKLOG_LIMIT + MAX_CHUNK_BYTES, `largest send backlog ${s.max_backlog} bytes ≤ ${BACKLOG_LIMIT} + one message (≤ ${MAX_CHUNK_BYTES})`);
    assert.match(server.stderr, /disconnecting page .*: it has not read its lines for 2 s \(--slow-client-s\); \d+ lines skipped for it/);
    process.stderr.write(`# slow clients: bridge RSS ${rssStartKb} kB → ${rssEndKb} kB with ${NEVER_READING} never-reading clients and `
      + `${(total * 120 / 1e6).toFixed(1)} MB of lines each; largest backlog ${s.max_backlog} B; skipped ${s.skipped}\n`);
    for (const c of stalled) c.socket.terminate();
    await reader.close();
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});
