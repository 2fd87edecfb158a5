// Splits the serial byte stream into lines with a bound on the line length: a board that sends
// noise without line ends (wrong baud rate, a crashed sketch) cannot make the bridge buffer without
// limit. Bytes are decoded as latin1 (one byte, one character), so non-ASCII noise stays visible to
// the protocol parser, which refuses it. A trailing CR is removed.

import { Transform } from 'node:stream';
import { MAX_LINE_BYTES } from '../shared/protocol.js';

export class LineSplitter extends Transform {
  /** @param maxLineBytes longest line passed on; longer ones are dropped whole and counted */
  constructor({ maxLineBytes = MAX_LINE_BYTES } = {}) {
    super({ readableObjectMode: true });
    this.maxLineBytes = maxLineBytes;
    this.parts = [];
    this.partBytes = 0;
    this.discarding = false; // inside an over-long line: drop bytes up to the next '\n'
    this.overlong = 0;
  }

  _transform(chunk, _encoding, done) {
    let start = 0;
    for (;;) {
      const nl = chunk.indexOf(0x0a, start);
      const end = nl < 0 ? chunk.length : nl;
      if (!this.discarding) {
        const piece = chunk.subarray(start, end);
        if (this.partBytes + piece.length > this.maxLineBytes + 1) { // +1 allows a CR
          this.discarding = true;
          this.parts = [];
          this.partBytes = 0;
        } else if (piece.length > 0) {
          this.parts.push(piece);
          this.partBytes += piece.length;
        }
      }
      if (nl < 0) break;
      if (this.discarding) {
        this.discarding = false;
        this.overlong += 1;
        this.emit('overlong', this.overlong);
      } else {
        let line = Buffer.concat(this.parts, this.partBytes).toString('latin1');
        if (line.endsWith('\r')) line = line.slice(0, -1);
        if (line.length > this.maxLineBytes) {
          this.overlong += 1;
          this.emit('overlong', this.overlong);
        } else {
          this.push(line);
        }
      }
      this.parts = [];
      this.partBytes = 0;
      start = nl + 1;
    }
    done();
  }
}
