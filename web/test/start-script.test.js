// The README's first command, scripts/start.sh, run as a user runs it (no board plugged in, so the
// virtual one): it checks the dependencies, builds the virtual board, starts the bridge and the
// pages; a page's WebSocket gets the board's lines and a command reaches the board; SIGTERM (as
// Ctrl-C or closing the terminal) stops the bridge and the virtual board with it.
// Only the HTTP port is added to the README's command (0: any free one, so tests can run at once).
// With a Teensy plugged in the command uses it, and the test says so and skips.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { connectClient } from './helpers/ws-client.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));

// The pids of a process's children (Linux /proc: each thread lists the children it started).
function childrenOf(pid) {
  const taskDir = `/proc/${pid}/task`;
  if (!existsSync(taskDir)) return [];
  return readdirSync(taskDir).flatMap((tid) => {
    try {
      return readFileSync(`${taskDir}/${tid}/children`, 'utf8').trim().split(/\s+/).filter(Boolean).map(Number);
    } catch { return []; }
  });
}

const commandOf = (pid) => {
  try { return readFileSync(`/proc/${pid}/cmdline`, 'utf8').split('\0').join(' '); } catch { return null; }
};

test('scripts/start.sh serves the pages and streams the virtual board until stopped', { timeout: 600000 }, async (t) => {
  const child = spawn('bash', ['scripts/start.sh', '--http-port', '0'], { cwd: REPO, stdio: ['pipe', 'pipe', 'pipe'] });
  let log = '';
  child.stdout.on('data', (d) => { log += d; });
  child.stderr.on('data', (d) => { log += d; });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  try {
    // The build may take minutes on a fresh clone; the URL line says the bridge serves.
    const base = await new Promise((resolve, reject) => {
      const timer = setInterval(() => {
        const m = /serving on (http:\/\/[^\s]+)\//.exec(log);
        if (m) { clearInterval(timer); resolve(m[1]); }
      }, 50);
      exited.then((r) => { clearInterval(timer); reject(new Error(`start.sh exited ${JSON.stringify(r)}:\n${log}`)); });
    });
    if (/found a Teensy at /.test(log)) {
      t.skip('a Teensy is plugged in, so the README command uses it and not the virtual board');
      return;
    }
    assert.match(log, /no Teensy \(USB 16c0:0483\) plugged in: starting the virtual board/);
    assert.match(log, /start: checking dependencies/);
    assert.match(log, /start: building the virtual board/);
    assert.match(log, /\[100%\] Built target vrduino-sim/, 'the build shows its progress');

    for (const page of ['/', '/visualizer.html', '/render.html']) {
      const r = await fetch(base + page);
      assert.equal(r.status, 200, `${page} is served`);
      assert.match(await r.text(), /<html/i);
    }

    const client = await connectClient(`${base.replace('http', 'ws')}/ws`);
    try {
      await client.next((m) => /^(HEAD|QC|QG|EA|FLAT|RAW|nReads\/sec:) /.test(m), 30000, 'a protocol line from the board');
      const ack = client.next((m) => m === '# mode: 0 INFO', 15000, 'INFO acknowledged');
      client.socket.send('0');
      await ack;
      await client.next((m) => /^MAG: /.test(m), 15000, 'an INFO MAG line');
    } finally {
      await client.close();
    }

    // start.sh execs the bridge, so the child is node web/server.js, and its child the virtual board.
    const sim = childrenOf(child.pid).find((pid) => /vrduino-sim/.test(commandOf(pid) ?? ''));
    assert.ok(sim, `the bridge runs the virtual board (children: ${childrenOf(child.pid).map(commandOf).join(' | ')})`);
    child.kill('SIGTERM');
    const end = await exited;
    assert.ok(end.code === 0 || end.signal === 'SIGTERM', `stopped cleanly: ${JSON.stringify(end)}\n${log.slice(-2000)}`);
    const deadline = Date.now() + 5000;
    while (commandOf(sim) !== null && Date.now() < deadline) await new Promise((r) => setTimeout(r, 50));
    assert.equal(commandOf(sim), null, 'the virtual board stopped with the bridge');
  } finally {
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGKILL');
  }
});

test('scripts/start.sh --sim --board: told they exclude each other, exit 2, nothing started', async () => {
  const child = spawn('bash', ['scripts/start.sh', '--sim', '--board'], { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  let err = '';
  child.stdout.on('data', (d) => { out += d; });
  child.stderr.on('data', (d) => { err += d; });
  const code = await new Promise((resolve) => child.on('exit', resolve));
  assert.equal(code, 2);
  assert.match(err, /--sim and --board exclude each other/);
  assert.doesNotMatch(out, /checking dependencies/);
});
