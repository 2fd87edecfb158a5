// Starts the virtual VRduino (`build/vrduino-sim --pty PATH`) as a child process and waits until
// its pseudo-terminal link appears, so the serial link can open it like a real board.

import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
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
  }

  /** Starts the simulator; resolves with the pty path once it exists. */
  async start({ timeoutMs = 10000 } = {}) {
    if (!existsSync(this.bin)) {
      throw new Error(`virtual board not found: ${this.bin}\n`
        + '  build it with: cmake -S . -B build && cmake --build build --target vrduino-sim -j2\n'
        + '  or give its path with --sim-bin PATH');
    }
    this.dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-sim-'));
    this.ptyPath = path.join(this.dir, 'tty');
    const child = spawn(this.bin, ['--pty', this.ptyPath, ...this.args], { stdio: ['ignore', 'ignore', 'pipe'] });
    this.child = child;
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (text) => this.emit('stderr', text));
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

  /** Ends the simulator; `now` removes the pty directory at once (for process exit). */
  stop({ now = false } = {}) {
    if (this.child) this.child.kill('SIGTERM');
    if (this.dir) {
      const dir = this.dir;
      this.dir = null;
      if (now) rmSync(dir, { recursive: true, force: true });
      else setTimeout(() => rmSync(dir, { recursive: true, force: true }), 200).unref();
    }
  }
}
