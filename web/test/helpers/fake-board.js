// A stand-in for the VRduino on the board end of a pty: answers the mode commands like the sketch
// (acknowledging `# mode: N NAME`) and streams protocol lines of a head swinging left and right
// with a small nod. Its sample time `t` is the wall clock (µs mod 2³²) at which the sample was due,
// so a page can measure the absolute delay. Used by the bridge tests, the e2e test until the virtual board is built, and the
// benchmark (`--fake`).
import { writeSync } from 'node:fs';
import { SerialPort } from 'serialport';
import { STREAM_MODES } from '../../shared/protocol.js';
import { multiply, conjugate } from '../../shared/quaternion.js';

const DEG = Math.PI / 180;

export class FakeBoard {
  constructor({ path, rateHz = 100, mode = 2, yawAmplitudeDeg = 35 }) {
    this.path = path;
    this.rateHz = rateHz;
    this.mode = mode;
    this.yawAmplitudeDeg = yawAmplitudeDeg;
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
      this.writeRaw(`# mode: ${ch} ${STREAM_MODES[ch]}\n`);
    } else if (ch === 'r') {
      this.startMs = performance.now();
    }
  }

  // Written straight to the port's non-blocking descriptor, not through port.write(): serialport
  // 13's poller watches one event kind at a time, so a write waiting for room and the read waiting
  // for commands can leave the write waiting for ever. What does not fit while the host is not
  // reading waits here and is retried on a timer, in order, up to maxPendingBytes (a USB device's
  // buffer is small, but the tests send bursts of megabytes and count every line); beyond that it
  // is dropped and counted in droppedBytes.
  writeRaw(text) {
    if (!this.port || !this.port.isOpen || !this.port.port) return;
    const bytes = Buffer.from(text, 'latin1');
    this.pending ??= [];
    this.pendingBytes ??= 0;
    this.droppedBytes ??= 0;
    if (this.pendingBytes + bytes.length > (this.maxPendingBytes ?? 16 * 1024 * 1024)) {
      this.droppedBytes += bytes.length;
      return;
    }
    this.pending.push(bytes);
    this.pendingBytes += bytes.length;
    this.drain();
  }

  drain() {
    while (this.pending.length > 0) {
      if (!this.port || !this.port.isOpen || !this.port.port) {
        this.droppedBytes += this.pendingBytes;
        this.pending = [];
        this.pendingBytes = 0;
        return;
      }
      const head = this.pending[0];
      let done = 0;
      try {
        done = writeSync(this.port.port.fd, head, 0, head.length);
      } catch (e) {
        if (e.code !== 'EAGAIN' && e.code !== 'EWOULDBLOCK' && e.code !== 'EIO') throw e;
      }
      this.pendingBytes -= done;
      if (done < head.length) {
        this.pending[0] = head.subarray(done);
        if (!this.retry) this.retry = setTimeout(() => { this.retry = null; this.drain(); }, 1);
        return;
      }
      this.pending.shift();
    }
  }

  /** Head tracker orientation at time s: a yaw swing (±yawAmplitude, period 10 s) and a small nod. */
  orientationAt(s) {
    const yaw = this.yawAmplitudeDeg * DEG * Math.sin((2 * Math.PI * s) / 10);
    const pitch = 8 * DEG * Math.sin((2 * Math.PI * s) / 7);
    const qy = [Math.cos(yaw / 2), 0, Math.sin(yaw / 2), 0];
    const qx = [Math.cos(pitch / 2), Math.sin(pitch / 2), 0, 0];
    return multiply(qy, qx);
  }

  /** Angular rate in sensor axes, deg/s, from ω = 2 q* ⊗ dq/dt (central difference). */
  rateAt(s) {
    const h = 1e-4;
    const a = this.orientationAt(s - h);
    const b = this.orientationAt(s + h);
    const dq = [0, 1, 2, 3].map((i) => (b[i] - a[i]) / (2 * h));
    const w = multiply(conjugate(this.orientationAt(s)), dq);
    return [2 * w[1] / DEG, 2 * w[2] / DEG, 2 * w[3] / DEG];
  }

  /** The "course filter" differs from the head tracker by a 10° tilt about x, so pages can tell them apart. */
  courseOrientationAt(s) {
    return multiply(this.orientationAt(s), [Math.cos(5 * DEG), Math.sin(5 * DEG), 0, 0]);
  }

  /** Lines of the sample due at performance.now() = dueMs (its board time t: that instant's wall clock). */
  linesFor(s, dueMs = performance.now()) {
    const q = this.orientationAt(s);
    const qc = this.courseOrientationAt(s);
    const f3 = (v) => v.toFixed(3);
    const f4 = (v) => v.toFixed(4);
    const t = Math.round((performance.timeOrigin + dueMs) * 1000) % 2 ** 32;
    switch (this.mode) {
      case 1: {
        const roll = 30 * Math.sin((2 * Math.PI * s) / 6);
        return [`FLAT gyr:${f3(roll + 0.5 * s)} acc:${f3(roll + 3 * Math.sin(40 * s))} comp:${f3(roll)}`];
      }
      case 2: {
        const yawDeg = this.yawAmplitudeDeg * Math.sin((2 * Math.PI * s) / 10);
        const pitchDeg = 8 * Math.sin((2 * Math.PI * s) / 7);
        return [`QG ${q.map(f3).join(' ')}`, `EA ${f3(pitchDeg)} ${f3(yawDeg)} 0.000`, `QC ${qc.map(f3).join(' ')}`, `QH ${q.map(f3).join(' ')}`];
      }
      case 5: return [`QC ${qc.map(f3).join(' ')}`];
      case 6: return [`RAW ${t} 0.100 30.000 -0.100 0.0100 9.8100 0.0200`];
      case 7: {
        const rate = this.rateAt(s).map((v) => v.toFixed(2)).join(' ');
        return [`HEAD ${t} ${q.map(f4).join(' ')} ${qc.map(f4).join(' ')} ${rate}`];
      }
      case 0: return ['nReads/sec: 1000', 'MAG: none'];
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
        for (const line of this.linesFor(s, this.nextDueMs)) out += `${line}\n`;
        this.sent += 1;
        this.nextDueMs += 1000 / this.rateHz;
      }
      if (out) this.writeRaw(out);
    }, tickMs);
  }

  async stop() {
    clearInterval(this.timer);
    clearTimeout(this.retry);
    this.retry = null;
    if (this.port && this.port.isOpen) await new Promise((r) => this.port.close(() => r()));
  }
}
