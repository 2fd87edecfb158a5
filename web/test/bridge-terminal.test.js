// The bridge's terminal (web/server.js as a child process, keys piped to its standard input, a fake
// board on a socat pty): `s` prints the counters as they are, `d` turns the printing of the lines off
// and on, and a command key while no board is connected is told, not lost silently.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { connectClient, parseBridgeStatus } from './helpers/ws-client.js';

let dir;
before(() => { dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-terminal-test-')); });
after(() => rmSync(dir, { recursive: true, force: true }));

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

test('s prints the counters; d turns printing the lines off and on again', async () => {
  const pty = await startPtyPair(dir);
  const board = new FakeBoard({ path: pty.boardPath, rateHz: 100, mode: 5 });
  await board.open();
  board.start();
  const server = await startServer(['--port', pty.hostPath], { quiet: false });
  try {
    const c = await connectClient(server.wsUrl);
    await c.next((m) => m.startsWith('QC '), 5000, 'QC lines');
    board.writeRaw('not a protocol line\n');
    c.send('x'); // refused: not a command byte
    await c.next((m) => parseBridgeStatus(m)?.garbage === 1 && parseBridgeStatus(m).refused === 1 && parseBridgeStatus(m).rate > 50,
      5000, 'the garbage line and the refusal counted, the rate measured');
    await server.waitFor(/dropped 1 garbage and 0 over-long lines so far \(last garbage: "not a protocol line"\)/);
    await server.waitFor(/refused a page command that is not a protocol command: "x"/);
    const before = server.stderr.length;
    server.child.stdin.write('s');
    await server.waitFor(/board connected \(.*\), \d+ lines\/s, \d+ lines, dropped 1 garbage \+ 0 over-long, refused 1 page commands,/);
    const stats = server.stderr.slice(before).split('\n').find((l) => l.includes('lines/s,'));
    const m = /, (\d+) lines\/s, (\d+) lines, .* skipped (\d+) for slow pages \((\d+) disconnected for not reading, largest send backlog (\d+) bytes\), refused (\d+) WebSocket clients and (\d+) commands over the rate limit, (\d+) pages open$/.exec(stats);
    assert.ok(m, `the counters: ${stats}`);
    const [rate, lines, skipped, slow, , refusedClients, limited, pages] = m.slice(1).map(Number);
    assert.ok(rate > 50 && rate < 200, `QC at 100 Hz: ${rate} lines/s`);
    assert.ok(lines >= rate, `${lines} lines so far`);
    assert.deepEqual([skipped, slow, refusedClients, limited, pages], [0, 0, 0, 0, 1]);
    assert.ok(stats.includes(`board connected (${pty.hostPath})`), stats);

    // Printing: the lines go to standard output until d, then none until d again.
    assert.match(server.stdout, /^QC /m);
    server.child.stdin.write('d');
    await server.waitFor(/printing lines off \(d toggles\)/);
    await sleep(200); // lines read before the key may still be printed
    const off = server.stdout.length;
    await sleep(500);
    assert.equal(server.stdout.length, off, 'no line printed while printing is off');
    server.child.stdin.write('d');
    await server.waitFor(/printing lines on \(d toggles\)/);
    await sleep(300);
    assert.match(server.stdout.slice(off), /^QC /m, 'printed again');
    // Seconds later the status still gives the lines of the last second (QC at 100 Hz), and the
    // dropped line has been told once, not once a second.
    const later = parseBridgeStatus(await c.next((l) => parseBridgeStatus(l)?.lines > 250, 5000, 'a status after 3 s'));
    assert.ok(later.rate > 50 && later.rate < 200, `rate=${later.rate} lines=${later.lines}`);
    assert.equal(server.stderr.match(/dropped \d+ garbage and/g).length, 1, server.stderr);
    await c.close();
  } finally {
    await server.stop();
    await board.stop();
    await pty.stop();
  }
});

test('a command key while no board is connected is told and not sent', async () => {
  const server = await startServer(['--port', path.join(dir, 'no-board-here')]);
  try {
    await server.waitFor(/waiting for /);
    server.child.stdin.write('5');
    await server.waitFor(/board not connected: '5' not sent/);
    server.child.stdin.write('s');
    await server.waitFor(/board not connected, 0 lines\/s, 0 lines, dropped 0 garbage \+ 0 over-long, refused 0 page commands,/);
  } finally {
    await server.stop();
  }
});
