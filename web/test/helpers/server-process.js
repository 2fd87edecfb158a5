// Runs web/server.js as a child process for tests, on a free port, and waits until it serves.
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const SERVER = fileURLToPath(new URL('../../server.js', import.meta.url));

// nodeArgs go to node before the script (e.g. ['--import', probe] for the benchmark).
export async function startServer(args, { timeoutMs = 10000, nodeArgs = [] } = {}) {
  const child = spawn(process.execPath, [...nodeArgs, SERVER, '--http-port', '0', '--quiet', '--poll-ms', '100', ...args],
    { stdio: ['pipe', 'pipe', 'pipe'] });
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
  };
}
