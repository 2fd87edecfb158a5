// The bridge's terminal: single key presses (raw mode when stdin is a TTY; bytes of piped input
// otherwise) become actions. Protocol command bytes go to the board; 'd' toggles printing the
// lines; 's' prints the counters; 'q' or Ctrl-C quits; anything else prints a short hint.

import { isCommandByte } from '../shared/protocol.js';

/** The hint printed for a key that does nothing: every key the terminal acts on. */
export const KEYS_HINT = 'keys: 0-7 r b m ? (board), d s q (bridge)';

export function keyHint(ch) {
  return `key ${JSON.stringify(ch)} does nothing; ${KEYS_HINT}`;
}

export function attachTerminal({ input = process.stdin, onCommand, onToggleDisplay, onStats, onQuit, onHint }) {
  if (input.isTTY && typeof input.setRawMode === 'function') input.setRawMode(true);
  input.setEncoding('latin1');
  input.on('data', (text) => {
    for (const ch of text) {
      if (ch === '\u0003' || ch === 'q') onQuit();
      else if (ch === 'd') onToggleDisplay();
      else if (ch === 's') onStats();
      else if (isCommandByte(ch)) onCommand(ch);
      else if (ch !== '\n' && ch !== '\r') onHint(ch);
    }
  });
  input.on('error', () => {});
  input.resume();
  return () => {
    if (input.isTTY && typeof input.setRawMode === 'function') input.setRawMode(false);
    input.pause();
  };
}
