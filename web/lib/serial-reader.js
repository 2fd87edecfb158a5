// Reads an open serial port (serialport 13 on Linux) without its stream machinery: waits until the
// device is readable (the binding's epoll poller), then reads everything waiting with non-blocking
// read() calls on the event loop and hands it over as one latin1 string. serialport's own stream
// goes through the thread pool for every read (two round trips per line at 1 kHz: one that finds
// nothing, one after the poller fired) and through a readable stream's buffer; this reads each
// burst the board sent in one go, so the bridge can pass it on as one message.

import { readSync } from 'node:fs';

const READ_BYTES = 65536;
/** The most one chunk (and so one bridge message) holds: a flood is handed over in parts of this. */
export const MAX_CHUNK_BYTES = 4 * READ_BYTES;
const RETRY = new Set(['EAGAIN', 'EWOULDBLOCK', 'EINTR']);

/**
 * Starts reading `port` (an open SerialPort). onChunk(text) gets what one wake-up found (latin1,
 * one character per byte); onEnd(reason) is called once when the device reports an error or an end
 * of file (unplugged board, closed pty). Returns {stop()}; closing the port stops it as well.
 */
export function startReading(port, { onChunk, onEnd }) {
  const binding = port.port;
  const buffer = Buffer.allocUnsafe(READ_BYTES);
  let stopped = false;

  const end = (reason) => {
    if (stopped) return;
    stopped = true;
    onEnd(reason);
  };

  const wait = () => {
    if (stopped || !binding.poller) return;
    binding.poller.once('readable', (err) => {
      if (stopped) return;
      if (err) end(err.canceled ? 'closed' : err.message);
      else drain();
    });
  };

  const drain = () => {
    if (stopped || binding.fd === null) return;
    let text = '';
    let reason = null;
    for (;;) {
      let n;
      try {
        n = readSync(binding.fd, buffer, 0, READ_BYTES, null);
      } catch (e) {
        if (!RETRY.has(e.code)) reason = `${e.code ?? 'read error'}: ${e.message}`;
        break;
      }
      if (n === 0) { reason = 'end of file'; break; }
      text += buffer.latin1Slice(0, n);
      // Drained, or a flood: hand over what was read and let others run.
      if (n < READ_BYTES || text.length + READ_BYTES > MAX_CHUNK_BYTES) break;
    }
    if (text.length > 0) onChunk(text);
    if (reason !== null) end(reason);
    else wait();
  };

  drain(); // bytes may be waiting already
  return { stop() { stopped = true; } };
}
