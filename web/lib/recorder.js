// Writes the RAW stream (mode 6) into the recording CSV format of the shared data README:
// '#' comment lines, a header, then t_s (seconds since the first sample), gyro deg/s (raw, bias not
// removed) and accelerometer m/s², so `vrduino-replay` and `vrduino-eval` read what users record.
// The board's uint32 µs counter is unwrapped; when the board reconnects (its counter restarts) time
// continues one nominal sample after the last row, noted in a comment, so t_s never goes backwards.

import { createWriteStream } from 'node:fs';

export const RECORDING_HEADER = 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2';

export class Recorder {
  constructor(file, { source = 'board', nominalStepS = 0.001 } = {}) {
    this.file = file;
    this.nominalStepS = nominalStepS;
    this.out = createWriteStream(file, { flags: 'w' });
    this.rows = 0;
    this.skipped = 0;
    this.firstUs = null;   // board time of the segment's first sample
    this.lastUs = null;
    this.wraps = 0;
    this.segmentStartS = 0; // t_s of the segment's first sample
    this.lastT = null;
    this.out.write(`# VRduino recording from ${source}, started ${new Date().toISOString()}, RAW stream (${1 / nominalStepS} Hz nominal)\n`);
    this.out.write(`${RECORDING_HEADER}\n`);
  }

  /** A new segment starts (board reconnected): its counter restarts. */
  newSegment(note) {
    if (this.firstUs === null) return;
    this.firstUs = null;
    this.lastUs = null;
    this.wraps = 0;
    this.segmentStartS = this.lastT === null ? 0 : this.lastT + this.nominalStepS;
    this.out.write(`# ${note}; time continues at t_s = ${this.segmentStartS.toFixed(6)}\n`);
  }

  /** Takes a parsed protocol line; writes a row for RAW lines with finite values. */
  write(parsed) {
    if (!parsed || parsed.kind !== 'RAW') return false;
    const [tUs, ...rest] = parsed.values;
    if (!rest.every(Number.isFinite)) {
      this.skipped += 1;
      return false;
    }
    if (this.firstUs === null) {
      this.firstUs = tUs;
    } else if (tUs < this.lastUs && this.lastUs - tUs > 2 ** 31) {
      this.wraps += 1; // the counter wrapped (every 71.6 min)
    }
    this.lastUs = tUs;
    const t = this.segmentStartS + (this.wraps * 2 ** 32 + tUs - this.firstUs) / 1e6;
    if (this.lastT !== null && t <= this.lastT) { // a repeated or out-of-order sample
      this.skipped += 1;
      return false;
    }
    this.lastT = t;
    const [gx, gy, gz, ax, ay, az] = rest;
    this.out.write(`${t.toFixed(6)},${gx},${gy},${gz},${ax},${ay},${az}\n`);
    this.rows += 1;
    return true;
  }

  close() {
    return new Promise((resolve) => this.out.end(resolve));
  }
}
