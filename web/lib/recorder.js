// Writes the RAW stream (mode 6) into the recording CSV format of the shared data README:
// '#' comment lines, a header, then t_s (seconds since the first sample), gyro deg/s (raw, bias not
// removed) and accelerometer m/s², so `vrduino-replay` and `vrduino-eval` read what users record.
// The board's uint32 µs counter is unwrapped; when the board reconnects or restarts its counter
// without a reconnect, time continues one nominal sample after the last row, noted in a comment,
// so t_s never goes backwards.
//
// A recording is whole or the user hears of it: the file is opened at once (a missing folder or a
// read-only file fails before streaming starts), rows are written in batches of whole rows, and a
// write that fails (disk full, I/O error) cuts the file back to the last whole row, stops the
// recording, and is told through onError; `failed`, `lost` and summary() say it again at exit.
// Samples not written (non-finite values, a repeated time) are counted in `skipped`/`skippedBy`.
//
// The magnetometer: RAW lines of a board with a working magnetometer carry mx my mz (µT,
// factory-adjusted, no hard/soft-iron correction; docs/protocol.md). The header is written with
// the first RAW line that carries the field, or after MAG_WAIT_LINES lines without (the board
// sends the field from the magnetometer's first sample on, about 10 ms after it starts): with the
// field, the three `mag_*_uT` columns follow the accelerometer (what host/recording reads) and the
// few rows before it are left out (said in a comment line); without, the rows are the 6D ones. If
// the magnetometer stops later, its mag_*_uT columns repeat the last field (said once in a comment line);
// one that starts after a 6D header is not recorded (said once too). A recording that gets no RAW
// line at all still has the 6D header. With the field, the three `magcal_*_uT` columns follow:
// the field after the board's hard/soft-iron calibration (the RAW line's cx cy cz), `nan` on rows
// whose line has none (no calibration in use, or put aside), so that vrduino-eval's 9D tracker
// gets the field the board's tracker got.

import { openSync, writeSync, ftruncateSync, closeSync } from 'node:fs';

export const RECORDING_HEADER = 't_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2';
export const RECORDING_HEADER_MAG = `${RECORDING_HEADER},mag_x_uT,mag_y_uT,mag_z_uT,magcal_x_uT,magcal_y_uT,magcal_z_uT`;
/** RAW lines without the field the recorder waits for one with it before writing a 6D header (100 ms at 1 kHz). */
export const MAG_WAIT_LINES = 100;

/** A sentence for why a recording file cannot be opened or written. */
export function explainWriteError(err) {
  switch (err.code) {
    case 'ENOENT': return 'its folder does not exist';
    case 'EACCES': case 'EPERM': return 'permission denied (the file or its folder is not writable)';
    case 'EROFS': return 'the file system is read-only';
    case 'EISDIR': return 'it is a folder';
    case 'ENOSPC': return 'the disk is full';
    case 'EDQUOT': return 'the disk quota is used up';
    case 'EIO': return 'input/output error (disk or USB stick failing or removed?)';
    default: return err.message;
  }
}

export class Recorder {
  /**
   * @param file          path of the CSV file (created or truncated)
   * @param source        what is recorded (for the comment line)
   * @param nominalStepS  sample period of the RAW stream
   * @param flushMs       rows are written at least this often
   * @param onError       function(err, recorder) called once when writing fails (maybe from the constructor)
   * @param onSkip        function(kind, text) for each sample not written or segment started
   * Throws (with err.code) when the file cannot be opened.
   */
  constructor(file, { source = 'board', nominalStepS = 0.001, flushMs = 200, onError = () => {}, onSkip = () => {} } = {}) {
    this.file = file;
    this.nominalStepS = nominalStepS;
    this.onError = onError;
    this.onSkip = onSkip;
    this.fd = openSync(file, 'w');
    this.committedBytes = 0; // the file's length after the last whole batch written
    this.pending = [];
    this.pendingBytes = 0;
    this.pendingRows = 0;
    this.rows = 0;           // whole rows in the file
    this.lost = 0;           // rows that could not be written (after a failure)
    this.failed = null;      // the error that stopped the recording
    this.skipped = 0;
    this.skippedBy = { nonFinite: 0, repeated: 0 };
    this.segments = 1;
    this.firstUs = null;     // board time of the segment's first sample
    this.lastUs = null;
    this.wraps = 0;
    this.segmentStartS = 0;  // t_s of the segment's first sample
    this.lastT = null;
    this.add(`# VRduino recording from ${source}, started ${new Date().toISOString()}, RAW stream (${1 / nominalStepS} Hz nominal)\n`, 0);
    this.hasMag = null;      // decided by the first RAW line: whether the file has mag columns
    this.lastMag = null;
    this.magNoted = false;
    this.held = [];          // RAW lines before the header is decided
    this.flush();
    this.timer = setInterval(() => this.flush(), flushMs);
    this.timer.unref();
  }

  add(text, rows) {
    if (this.failed) {
      this.lost += rows;
      return;
    }
    this.pending.push(text);
    this.pendingBytes += text.length;
    this.pendingRows += rows;
    if (this.pendingBytes > 64 * 1024) this.flush();
  }

  /** Writes the pending rows, all or none of them. */
  flush() {
    if (this.failed || this.pending.length === 0 || this.fd === null) return;
    const buf = Buffer.from(this.pending.join(''), 'utf8');
    const rows = this.pendingRows;
    this.pending = [];
    this.pendingBytes = 0;
    this.pendingRows = 0;
    try {
      for (let off = 0; off < buf.length;) {
        const n = writeSync(this.fd, buf, off, buf.length - off);
        if (n <= 0) throw Object.assign(new Error('nothing written'), { code: 'ENOSPC' });
        off += n;
      }
      this.committedBytes += buf.length;
      this.rows += rows;
    } catch (err) {
      this.fail(err, rows);
    }
  }

  fail(err, rowsNotWritten) {
    this.failed = err;
    this.lost += rowsNotWritten;
    // A batch written in part ends mid-row: cut the file back to the last whole batch.
    try { ftruncateSync(this.fd, this.committedBytes); } catch { /* not a regular file (e.g. /dev/full) */ }
    this.onError(err, this);
  }

  /** The header, once: with the mag columns when the first RAW line has the magnetometer. */
  writeHeader(withMag) {
    if (this.hasMag !== null) return;
    this.hasMag = withMag;
    this.add(`${withMag ? RECORDING_HEADER_MAG : RECORDING_HEADER}\n`, 0);
  }

  /** A new segment starts (board reconnected, or its counter restarted): time continues. */
  newSegment(note) {
    if (this.held.length > 0) this.settleHeader(false);  // a board that reconnects so soon: 6D
    if (this.firstUs === null) return;
    this.firstUs = null;
    this.lastUs = null;
    this.wraps = 0;
    this.segments += 1;
    this.segmentStartS = this.lastT === null ? 0 : this.lastT + this.nominalStepS;
    this.add(`# ${note}; time continues at t_s = ${this.segmentStartS.toFixed(6)}\n`, 0);
  }

  skip(kind, text) {
    this.skipped += 1;
    this.skippedBy[kind] += 1;
    this.onSkip(kind, text);
    return false;
  }

  /** Takes a parsed protocol line; writes a row for RAW lines with finite values. */
  write(parsed) {
    if (!parsed || parsed.kind !== 'RAW') return false;
    if (this.hasMag === null) {
      const withMag = parsed.values.length >= 10;
      if (!withMag && this.held.length < MAG_WAIT_LINES) {
        this.held.push(parsed);
        return true;
      }
      this.settleHeader(withMag);
    }
    return this.writeRow(parsed);
  }

  /** Decides the header and writes (6D) or leaves out (with the field) the rows held until now. */
  settleHeader(withMag) {
    if (this.hasMag !== null) return;
    const held = this.held;
    this.held = [];
    this.writeHeader(withMag);
    if (withMag && held.length > 0) {
      this.add(`# the ${held.length} samples before the magnetometer's first one are not in this file\n`, 0);
    } else {
      for (const p of held) this.writeRow(p);
    }
  }

  writeRow(parsed) {
    const [tUs, ...rest] = parsed.values;
    if (!rest.every(Number.isFinite)) return this.skip('nonFinite', `recording: skipped a sample with non-finite values: ${parsed.line.slice(0, 80)}`);
    if (this.firstUs !== null && tUs === this.lastUs) return this.skip('repeated', `recording: skipped a sample repeating board time ${tUs} µs`);
    if (this.firstUs !== null && tUs < this.lastUs) {
      if (this.lastUs - tUs > 2 ** 31) {
        this.wraps += 1; // the counter wrapped (every 71.6 min)
      } else {
        const at = this.lastUs;
        this.newSegment(`board clock restarted (from ${at} to ${tUs} µs) without a reconnect`);
        this.onSkip('restart', `recording: the board's clock went back from ${at} to ${tUs} µs (board reset?); time continues after the last row`);
      }
    }
    if (this.firstUs === null) this.firstUs = tUs;
    this.lastUs = tUs;
    const t = this.segmentStartS + (this.wraps * 2 ** 32 + tUs - this.firstUs) / 1e6;
    this.lastT = t;
    const [gx, gy, gz, ax, ay, az, ...magAndCalibrated] = rest;
    const mag = magAndCalibrated.length >= 3 ? magAndCalibrated.slice(0, 3) : null;
    const calibrated = magAndCalibrated.length >= 6 ? magAndCalibrated.slice(3, 6) : null;
    this.writeHeader(mag !== null);
    let magText = '';
    if (this.hasMag) {
      if (mag) {
        this.lastMag = mag;
      } else if (!this.magNoted) {
        this.magNoted = true;
        this.add(`# the magnetometer stopped at t_s = ${t.toFixed(6)}; the mag_*_uT columns repeat its last value, magcal_*_uT are nan\n`, 0);
      }
      magText = `,${this.lastMag.join(',')},${calibrated ? calibrated.join(',') : 'nan,nan,nan'}`;
    } else if (mag && !this.magNoted) {
      this.magNoted = true;
      this.add(`# the magnetometer started at t_s = ${t.toFixed(6)}, after this file's header: its field is not recorded\n`, 0);
    }
    this.add(`${t.toFixed(6)},${gx},${gy},${gz},${ax},${ay},${az}${magText}\n`, 1);
    return true;
  }

  /** One line for the user: what the file holds, what was skipped, and whether it failed. */
  summary() {
    const skipped = this.skipped === 0 ? ''
      : `; skipped ${this.skipped} samples (${this.skippedBy.nonFinite} non-finite, ${this.skippedBy.repeated} repeated time)`;
    const segments = this.segments > 1 ? `; ${this.segments} segments (board reconnected or its clock restarted; see the # lines)` : '';
    if (this.failed) {
      return `recording FAILED: ${this.file}: ${explainWriteError(this.failed)}; it holds the first ${this.rows} samples`
        + ` (whole rows), ${this.lost} samples after them were not written${skipped}`;
    }
    return `recording: ${this.rows} samples written to ${this.file}${skipped}${segments}`;
  }

  close() {
    clearInterval(this.timer);
    this.settleHeader(false);
    this.flush();
    if (this.fd !== null) {
      try { closeSync(this.fd); } catch (err) { if (!this.failed) this.fail(err, 0); }
      this.fd = null;
    }
    return Promise.resolve();
  }
}
