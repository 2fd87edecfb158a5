// The connection to the board: opens the serial port (an explicit path, or a Teensy found by USB
// id), splits its bytes into lines, and when the port goes away (board unplugged, pty closed)
// polls until it is back and reopens it. A watchdog also checks that the device path still leads
// to the device that was opened: a closed pty does not always wake a pending read, and a replugged
// board may come back as a new device under the same name. The port is read directly
// (serial-reader.js): each wake-up's bytes become one batch of lines. Emits:
//   'lines' (texts)                  the complete lines (within the length limit) of one read, in order
//   'overlong' (count)               a line longer than the limit was dropped
//   'connected' (path), 'disconnected' (path, reason)
//   'waiting' (description)          once per disconnection, while polling for the board
//   'open-failed' (path, reason)     the device exists but cannot be opened, and why (once per
//                                    different reason; the link keeps trying)

import { EventEmitter } from 'node:events';
import { existsSync, realpathSync } from 'node:fs';
import { SerialPort } from 'serialport';
import { LineSplitter } from './line-splitter.js';
import { startReading } from './serial-reader.js';
import { MAX_LINE_BYTES } from '../shared/protocol.js';
import { findTeensy } from './port-finder.js';

const AUTO_TARGET = 'a Teensy (USB 16c0:0483): plug in the VRduino, or run with --sim for the virtual board';

/** Why a serial device that exists cannot be opened, in words a user can act on. */
export function explainOpenError(path, err) {
  const m = String(err.message ?? err);
  if (err.code === 'EACCES' || err.code === 'EPERM' || /permission denied|operation not permitted/i.test(m)) {
    return `permission denied: this user may not open ${path} (ls -l ${path}); on Linux add the user to the`
      + ' group that owns serial ports, usually dialout (sudo usermod -aG dialout $USER, then log out and in)';
  }
  if (/inappropriate ioctl|not a typewriter|ENOTTY|is a directory/i.test(m)) return `${path} is not a serial device (${m})`;
  if (err.code === 'EBUSY' || /resource busy|cannot lock/i.test(m)) return `${path} is in use by another program (a serial monitor?): ${m}`;
  return m;
}

function realDevice(path) {
  try { return realpathSync(path); } catch { return null; }
}

export class SerialLink extends EventEmitter {
  /**
   * @param path         serial device to open; null = find a Teensy by USB id
   * @param pollMs       how often to look for the board while disconnected
   * @param baudRate     ignored by the Teensy's USB serial; 115200 for real UARTs
   * @param maxLineBytes longer lines are dropped
   * @param find         finder used when path is null (for tests)
   */
  constructor({ path = null, pollMs = 500, baudRate = 115200, maxLineBytes = MAX_LINE_BYTES, find = findTeensy } = {}) {
    super();
    this.path = path;
    this.pollMs = pollMs;
    this.baudRate = baudRate;
    this.maxLineBytes = maxLineBytes;
    this.find = find;
    this.port = null;
    this.connectedPath = null;
    this.timer = null;
    this.stopped = true;
    this.opening = false;
    this.openProblem = null; // the last reason told through 'open-failed'
    this.lastTriedPath = null;
  }

  get connected() {
    return this.connectedPath !== null;
  }

  start() {
    this.stopped = false;
    this.emit('waiting', this.path ?? AUTO_TARGET);
    this.poll();
  }

  async stop() {
    this.stopped = true;
    clearTimeout(this.timer);
    clearInterval(this.watchdog);
    const port = this.port;
    if (port && port.isOpen) await new Promise((resolve) => port.close(() => resolve()));
  }

  /** Sends bytes to the board; returns false when not connected. */
  write(text) {
    if (!this.port || !this.port.isOpen) return false;
    this.port.write(Buffer.from(text, 'latin1'));
    return true;
  }

  schedule() {
    if (this.stopped) return;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.poll(), this.pollMs);
  }

  async poll() {
    if (this.stopped || this.port || this.opening) return;
    this.opening = true;
    try {
      const path = this.path ?? (await this.find());
      if (!path || !existsSync(path) || this.stopped) {
        this.schedule();
        return;
      }
      this.lastTriedPath = path;
      await this.open(path);
      this.openProblem = null;
    } catch (err) {
      this.emit('debug', `open failed: ${err.message}`);
      const reason = explainOpenError(this.lastTriedPath, err);
      if (reason !== this.openProblem) {
        this.openProblem = reason;
        this.emit('open-failed', this.lastTriedPath, reason);
      }
      this.schedule();
    } finally {
      this.opening = false;
    }
  }

  open(path) {
    return new Promise((resolve, reject) => {
      const port = new SerialPort({ path, baudRate: this.baudRate, autoOpen: false });
      port.open((err) => {
        if (err) {
          reject(err);
          return;
        }
        this.port = port;
        this.connectedPath = path;
        this.connectedDevice = realDevice(path);
        this.watchdog = setInterval(() => {
          if (this.port === port && realDevice(path) !== this.connectedDevice) this.drop(port, 'device gone');
        }, this.pollMs);
        let reason = 'closed';
        port.on('error', (e) => { reason = e.message; });
        port.on('close', () => this.onClose(port, reason));
        this.emit('connected', path);
        const splitter = new LineSplitter({ maxLineBytes: this.maxLineBytes });
        this.reader = startReading(port, {
          onChunk: (text) => this.onChunk(splitter, text),
          onEnd: (why) => { if (this.port === port) this.drop(port, why); },
        });
        resolve();
      });
    });
  }

  /** One read: its complete lines as one 'lines' event, and 'overlong' for each line dropped. */
  onChunk(splitter, text) {
    const overlongBefore = splitter.overlong;
    const lines = splitter.split(text);
    for (let n = overlongBefore + 1; n <= splitter.overlong; n++) this.emit('overlong', n);
    if (lines.length > 0) this.emit('lines', lines);
  }

  /** Forgets a port whose device went away, even if the port itself never reports it. */
  drop(port, reason) {
    this.onClose(port, reason);
    port.removeAllListeners('close');
    port.on('error', () => {});
    if (port.isOpen) port.close(() => {});
  }

  onClose(port, reason) {
    if (this.port !== port) return;
    clearInterval(this.watchdog);
    if (this.reader) this.reader.stop();
    this.reader = null;
    const path = this.connectedPath;
    this.port = null;
    this.connectedPath = null;
    port.removeAllListeners('data');
    this.emit('disconnected', path, reason);
    if (!this.stopped) {
      this.emit('waiting', this.path ?? AUTO_TARGET);
      this.schedule();
    }
  }
}
