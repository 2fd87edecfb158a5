// Splits the serial byte stream into lines with a bound on the line length: a board that sends
// noise without line ends (wrong baud rate, a crashed sketch) cannot make the bridge buffer without
// limit. Bytes are decoded as latin1 (one byte, one character), so non-ASCII noise stays visible to
// the protocol parser, which refuses it. A trailing CR is removed. split() takes one serial read
// and returns its complete lines at once (the bridge sends them to the pages as one message); an
// unfinished line waits for the next read.

import { MAX_LINE_BYTES } from '../shared/protocol.js';

export class LineSplitter {
  /** @param maxLineBytes longest line passed on; longer ones are dropped whole and counted */
  constructor({ maxLineBytes = MAX_LINE_BYTES } = {}) {
    this.maxLineBytes = maxLineBytes;
    this.rest = '';          // the unfinished line so far
    this.discarding = false; // inside an over-long line: drop bytes up to the next '\n'
    this.overlong = 0;
  }

  /** The complete lines of `chunk` (a latin1 string or a Buffer), in order. */
  split(chunk) {
    const text = typeof chunk === 'string' ? chunk : chunk.toString('latin1');
    const lines = [];
    let start = 0;
    for (;;) {
      const nl = text.indexOf('\n', start);
      if (nl < 0) {
        if (!this.discarding && start < text.length) {
          if (this.rest.length + text.length - start > this.maxLineBytes + 1) { // +1 allows a CR
            this.discarding = true;
            this.rest = '';
          } else {
            this.rest += start === 0 ? text : text.slice(start);
          }
        }
        return lines;
      }
      if (this.discarding) {
        this.discarding = false;
        this.overlong += 1;
      } else {
        let line = this.rest.length > 0 ? this.rest + text.slice(start, nl) : text.slice(start, nl);
        this.rest = '';
        if (line.length > 0 && line.charCodeAt(line.length - 1) === 0x0d) line = line.slice(0, -1);
        if (line.length > this.maxLineBytes) this.overlong += 1;
        else lines.push(line);
      }
      start = nl + 1;
    }
  }
}
