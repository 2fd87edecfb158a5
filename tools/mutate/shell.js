'use strict';
// Runs one shell command (the user's --build or --test) in its own process group, so that a
// timeout or an interrupt stops it with everything it started (ctest, make, the test programs).
// Keeps the last 16 kB of its output for messages.

const { spawn } = require('child_process');

const KEEP_BYTES = 16384;
let current = null; // the running child, for stopAll()

function run(command, { timeoutMs = 0 } = {}) {
  return new Promise((resolve) => {
    const t0 = Date.now();
    const child = spawn('/bin/sh', ['-c', command], { detached: true, stdio: ['ignore', 'pipe', 'pipe'] });
    current = child;
    let output = '';
    const keep = (chunk) => {
      output += chunk.toString('utf8');
      if (output.length > 2 * KEEP_BYTES) output = output.slice(-KEEP_BYTES);
    };
    child.stdout.on('data', keep);
    child.stderr.on('data', keep);
    let timedOut = false;
    const timer = timeoutMs > 0 ? setTimeout(() => { timedOut = true; kill(child); }, timeoutMs) : null;
    child.on('error', (err) => { keep(`mutate: cannot run /bin/sh: ${err.message}\n`); });
    child.on('close', (code, signal) => {
      if (timer) clearTimeout(timer);
      if (current === child) current = null;
      resolve({ code, signal, timedOut, seconds: (Date.now() - t0) / 1000, output: output.slice(-KEEP_BYTES) });
    });
  });
}

function kill(child) {
  try { process.kill(-child.pid, 'SIGKILL'); } catch (_) { /* already gone */ }
}

// Stops the running command and its whole process group (on SIGINT/SIGTERM of the tool).
function stopAll() { if (current) kill(current); }

module.exports = { run, stopAll };
