// Starts the virtual VRduino (`build/vrduino-sim --pty PATH`) as a child process and waits until
// its pseudo-terminal link appears, so the serial link can open it like a real board. start() may
// be called again after the simulator ended (a restart): the pty link keeps its path, so the serial
// link finds the new board where the old one was. The temporary folder of the link is removed when
// the simulator is stopped.

import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, lstatSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { EventEmitter } from 'node:events';

export class SimLauncher extends EventEmitter {
  /**
   * @param bin   path of the vrduino-sim executable
   * @param args  extra arguments (e.g. ['--replay', 'FILE.csv'])
   * Emits 'exit' (code, signal) when the simulator ends, 'stderr' (text).
   */
  constructor({ bin, args = [] }) {
    super();
    this.bin = bin;
    this.args = args;
    this.child = null;
    this.dir = null;
    this.ptyPath = null;
    this.lastStderr = ''; // the simulator's last line on stderr (the reason it ended, often)
  }

  /** Why the simulator ended, for messages: exit code or signal and its last words. */
  static describeExit(code, signal, lastLine) {
    const how = signal ? `killed by ${signal}` : `exit code ${code}`;
    return lastLine ? `${how}; its last message: ${lastLine}` : how;
  }

  /** Starts the simulator; resolves with the pty path once it exists. */
  async start({ timeoutMs = 10000 } = {}) {
    if (!existsSync(this.bin)) {
      throw new Error(`virtual board not found: ${this.bin}\n`
        + '  build it with: cmake -S . -B build && cmake --build build --target vrduino-sim -j2\n'
        + '  or give its path with --sim-bin PATH');
    }
    if (!this.dir) {
      this.dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-sim-'));
      this.ptyPath = path.join(this.dir, 'tty');
    }
    // A simulator that was killed leaves its link behind, pointing at a pty that is gone.
    try { lstatSync(this.ptyPath); rmSync(this.ptyPath, { force: true }); } catch { /* no old link */ }
    const child = spawn(this.bin, ['--pty', this.ptyPath, ...this.args], { stdio: ['ignore', 'ignore', 'pipe'] });
    this.child = child;
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (text) => {
      const lines = text.split('\n').filter((l) => l.trim() !== '');
      if (lines.length > 0) this.lastStderr = lines.at(-1).slice(0, 200);
      this.emit('stderr', text);
    });
    const exited = new Promise((resolve) => {
      child.on('exit', (code, signal) => {
        this.child = null;
        this.emit('exit', code, signal);
        resolve({ code, signal });
      });
      child.on('error', (err) => {
        this.child = null;
        resolve({ code: null, signal: null, error: err });
      });
    });
    const deadline = Date.now() + timeoutMs;
    while (!existsSync(this.ptyPath)) {
      const done = await Promise.race([exited, new Promise((r) => setTimeout(() => r(null), 50))]);
      if (done) {
        throw new Error(`virtual board ${this.bin} ended before creating its pty`
          + (done.error ? `: ${done.error.message}` : ` (exit code ${done.code}, signal ${done.signal})`));
      }
      if (Date.now() > deadline) {
        this.stop();
        throw new Error(`virtual board did not create ${this.ptyPath} within ${timeoutMs} ms`);
      }
    }
    return this.ptyPath;
  }

  /**
   * Ends the simulator and removes the pty's temporary folder once it has ended (`now`: at once,
   * for process exit). Resolves when both are done.
   */
  stop({ now = false } = {}) {
    const child = this.child;
    const dir = this.dir;
    this.dir = null;
    const remove = () => { if (dir) rmSync(dir, { recursive: true, force: true }); };
    if (child) child.kill('SIGTERM');
    if (now || !child) {
      remove();
      return Promise.resolve();
    }
    return new Promise((resolve) => {
      const timer = setTimeout(() => { child.kill('SIGKILL'); }, 2000);
      child.once('exit', () => { clearTimeout(timer); remove(); resolve(); });
    });
  }
}
