// Runs web/server.js as a child process for tests, on a free port, and waits until it serves.
import { spawn, spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { readFileSync } from 'node:fs';

const SERVER = fileURLToPath(new URL('../../server.js', import.meta.url));

/**
 * When the tests run as root, options that run the bridge as the unprivileged user nobody, so
 * that file permissions apply to it as they do to a user (root may open anything); else {}.
 */
export function unprivileged() {
  return process.getuid && process.getuid() === 0 ? { uid: 65534, gid: 65534 } : {};
}

/** null when the bridge can run with unprivileged(), else why not (e.g. the clone is in /root). */
export function unprivilegedProblem() {
  const r = spawnSync(process.execPath, ['-e', `require('fs').accessSync(${JSON.stringify(SERVER)}, require('fs').constants.R_OK)`],
    { ...unprivileged(), encoding: 'utf8' });
  return r.status === 0 ? null : `the user nobody cannot read ${SERVER} (${(r.stderr || r.error?.message || '').split('\n')[0]})`;
}

/** Runs the bridge until it exits by itself (for start-up faults); resolves {code, signal, stderr, stdout}. */
export function runToExit(args, { timeoutMs = 15000, spawnOptions = {} } = {}) {
  const child = spawn(process.execPath, [SERVER, '--quiet', '--poll-ms', '100', ...args], { stdio: ['pipe', 'pipe', 'pipe'], ...spawnOptions });
  let stderr = '';
  let stdout = '';
  child.stdout.on('data', (d) => { stdout += d; });
  child.stderr.on('data', (d) => { stderr += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => { child.kill('SIGKILL'); reject(new Error(`the bridge did not exit within ${timeoutMs} ms:\n${stderr}`)); }, timeoutMs);
    child.on('exit', (code, signal) => { clearTimeout(timer); resolve({ code, signal, stderr, stdout }); });
  });
}

// nodeArgs go to node before the script (e.g. ['--import', probe] for the benchmark).
export async function startServer(args, { timeoutMs = 10000, spawnOptions = {}, quiet = true, nodeArgs = [] } = {}) {
  const child = spawn(process.execPath, [...nodeArgs, SERVER, '--http-port', '0', ...(quiet ? ['--quiet'] : []), '--poll-ms', '100', ...args],
    { stdio: ['pipe', 'pipe', 'pipe'], ...spawnOptions });
  const state = { stdout: '', stderr: '' };
  child.stdout.on('data', (d) => { state.stdout += d; });
  child.stderr.on('data', (d) => { state.stderr += d; });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  const base = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`server did not start:\n${state.stderr}`)), timeoutMs);
    const check = () => {
      const m = /serving on (http:\/\/[^\s]+)\//.exec(state.stderr);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    };
    child.stderr.on('data', check);
    exited.then((r) => { clearTimeout(timer); reject(new Error(`server exited ${JSON.stringify(r)}:\n${state.stderr}`)); });
  });
  return {
    child,
    base,
    port: Number(new URL(base).port),
    wsUrl: `${base.replace('http', 'ws')}/ws`,
    get stderr() { return state.stderr; },
    get stdout() { return state.stdout; },
    alive: () => child.exitCode === null && child.signalCode === null,
    async waitFor(pattern, ms = 5000) {
      const deadline = Date.now() + ms;
      while (!pattern.test(state.stderr)) {
        if (Date.now() > deadline) throw new Error(`timed out waiting for ${pattern} in:\n${state.stderr}`);
        await new Promise((r) => setTimeout(r, 20));
      }
    },
    async stop() {
      if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
      return exited;
    },
    exited,
    /** The bridge's resident memory in kB (Linux /proc). */
    rssKb() {
      const m = /VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${child.pid}/status`, 'utf8'));
      return m ? Number(m[1]) : null;
    },
  };
}
