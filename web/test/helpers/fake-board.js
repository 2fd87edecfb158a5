// A stand-in for the VRduino on the board end of a pty: answers the mode commands like the sketch
// (acknowledging `# mode N NAME`) and streams protocol lines of a constant-rate turn about the
// sensor y axis. Its sample time `t` is the wall clock in µs (mod 2³²), so a page can measure the
// absolute delay. Used by the bridge tests, the e2e test until the virtual board is built, and the
// benchmark (`--fake`).
import { SerialPort } from 'serialport';
import { STREAM_MODES } from '../../shared/protocol.js';

const DEG = Math.PI / 180;

export function wallMicros() {
  return Math.round((performance.timeOrigin + performance.now()) * 1000) % 2 ** 32;
}

export class FakeBoard {
  constructor({ path, rateHz = 100, mode = 2, yawRateDegS = 30 }) {
    this.path = path;
    this.rateHz = rateHz;
    this.mode = mode;
    this.yawRateDegS = yawRateDegS;
    this.received = [];
    this.sent = 0;
    this.port = null;
    this.timer = null;
    this.startMs = performance.now();
    this.nextDueMs = this.startMs;
  }

  open() {
    return new Promise((resolve, reject) => {
      this.port = new SerialPort({ path: this.path, baudRate: 115200 }, (err) => (err ? reject(err) : resolve()));
      this.port.on('error', () => {});
      this.port.on('data', (data) => {
        for (const ch of data.toString('latin1')) this.onCommand(ch);
      });
    });
  }

  onCommand(ch) {
    this.received.push(ch);
    if (/^[0-7]$/.test(ch)) {
      this.mode = Number(ch);
      this.writeRaw(`# mode ${ch} ${STREAM_MODES[ch]}\n`);
    } else if (ch === 'r') {
      this.startMs = performance.now();
    }
  }

  writeRaw(text) {
    if (this.port && this.port.isOpen) this.port.write(text);
  }

  /** Orientation at time s: a turn about sensor y at the yaw rate, with a slow nod about x. */
  orientationAt(s) {
    const yaw = this.yawRateDegS * DEG * s;
    const qy = [Math.cos(yaw / 2), 0, Math.sin(yaw / 2), 0];
    return qy;
  }

  linesFor(s) {
    const q = this.orientationAt(s);
    const f3 = (v) => v.toFixed(3);
    const f4 = (v) => v.toFixed(4);
    const t = wallMicros();
    switch (this.mode) {
      case 1: return [`FLAT gyr:${f3(this.yawRateDegS * s % 360)} acc:${f3(10 * Math.sin(s))} comp:${f3(5 * Math.sin(s))}`];
      case 2: {
        const yawDeg = (2 * Math.atan2(q[2], q[0])) / DEG;
        return [`QG ${q.map(f3).join(' ')}`, `EA 0.000 ${f3(yawDeg)} 0.000`, `QC ${q.map(f3).join(' ')}`, `QH ${q.map(f3).join(' ')}`];
      }
      case 5: return [`QC ${q.map(f3).join(' ')}`];
      case 6: return [`RAW ${t} 0.100 ${f3(this.yawRateDegS)} -0.100 0.0100 9.8100 0.0200`];
      case 7: return [`HEAD ${t} ${q.map(f4).join(' ')} ${q.map(f4).join(' ')} 0.00 ${this.yawRateDegS.toFixed(2)} 0.00`];
      case 0: return ['nReads/sec: 1000'];
      default: return [];
    }
  }

  start() {
    const tickMs = Math.min(10, 1000 / this.rateHz);
    this.nextDueMs = performance.now();
    this.timer = setInterval(() => {
      const now = performance.now();
      let out = '';
      while (this.nextDueMs <= now) {
        const s = (this.nextDueMs - this.startMs) / 1000;
        for (const line of this.linesFor(s)) out += `${line}\n`;
        this.sent += 1;
        this.nextDueMs += 1000 / this.rateHz;
      }
      if (out) this.writeRaw(out);
    }, tickMs);
  }

  async stop() {
    clearInterval(this.timer);
    if (this.port && this.port.isOpen) await new Promise((r) => this.port.close(() => r()));
  }
}
