// The bridge's terminal keys: every protocol command byte the terminal forwards to the board is
// named where a user looks for it — `node web/server.js --help` (the real process), the hint for a
// key that does nothing, and web/README.md — and the terminal really forwards it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { PassThrough } from 'node:stream';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { COMMAND_BYTES } from '../shared/protocol.js';
import { attachTerminal, keyHint } from '../lib/terminal.js';

const WEB_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const LETTER_KEYS = COMMAND_BYTES.filter((k) => !/^[0-7]$/.test(k));

// True when `text` names key k as a key of its own (a word by itself, or `k` in Markdown).
function namesKey(text, k) {
  const esc = k.replace(/[?]/g, '\\?');
  return new RegExp(`(^|[\\s\`])${esc}([\\s\`]|$)`).test(text);
}

test('the command bytes besides 0-7 include m (magnetometer calibration)', () => {
  assert.ok(LETTER_KEYS.includes('m'));
});

test('node web/server.js --help names every command key', () => {
  const help = execFileSync(process.execPath, [path.join(WEB_DIR, 'server.js'), '--help'], { encoding: 'utf8' });
  const section = help.slice(help.indexOf('Keys in this terminal:'), help.indexOf('Pages:'));
  assert.ok(section.length > 0, help);
  assert.match(section, /0-7 stream mode/);
  for (const k of LETTER_KEYS) assert.ok(namesKey(section, k), `--help's keys do not name '${k}':\n${section}`);
  assert.match(section, /\bm magnetometer calibration\b/);
});

test('the hint for a key that does nothing names every command key', () => {
  const hint = keyHint('x');
  assert.match(hint, /^key "x" does nothing; keys: 0-7 /);
  const board = hint.slice(hint.indexOf('keys:') + 5, hint.indexOf('(board)'));
  for (const k of LETTER_KEYS) assert.ok(namesKey(board, k), `hint does not name '${k}': ${hint}`);
});

test('web/README.md names every command key of the terminal', () => {
  const readme = readFileSync(path.join(WEB_DIR, 'README.md'), 'utf8');
  const start = readme.indexOf("Keys in the bridge's terminal:");
  assert.ok(start >= 0);
  const paragraph = readme.slice(start, readme.indexOf('\n\n', start));
  assert.match(paragraph, /`0`–`7` stream mode/);
  for (const k of LETTER_KEYS) assert.ok(namesKey(paragraph, k), `README does not name '${k}':\n${paragraph}`);
  assert.match(paragraph, /`m`\s+magnetometer calibration/);
});

test('the terminal forwards every command byte to the board and hints at other keys', async () => {
  const input = new PassThrough();
  const commands = [];
  const hints = [];
  const detach = attachTerminal({
    input,
    onCommand: (b) => commands.push(b),
    onToggleDisplay: () => {},
    onStats: () => {},
    onQuit: () => {},
    onHint: (ch) => hints.push(ch),
  });
  input.write(COMMAND_BYTES.join('') + 'x');
  await new Promise((resolve) => setImmediate(resolve));
  detach();
  assert.deepEqual(commands, COMMAND_BYTES);
  assert.deepEqual(hints, ['x']);
});

test('the terminal\'s own keys: d toggles the display, s prints the counters, q and Ctrl-C quit; line ends are no key', async () => {
  // Piped input (as from a script or a test) gives the bytes as typed; the actions are told in order.
  const input = new PassThrough();
  const seen = [];
  const detach = attachTerminal({
    input,
    onCommand: (b) => seen.push(`cmd ${b}`),
    onToggleDisplay: () => seen.push('display'),
    onStats: () => seen.push('stats'),
    onQuit: () => seen.push('quit'),
    onHint: (ch) => seen.push(`hint ${ch}`),
  });
  input.write(Buffer.from('d\r\ns1q\u0003\u00e9', 'latin1'));
  await new Promise((resolve) => setImmediate(resolve));
  detach();
  // A byte above 0x7f stays one character (latin1), so the hint names the byte that came.
  assert.deepEqual(seen, ['display', 'stats', 'cmd 1', 'quit', 'quit', 'hint \u00e9']);
  assert.equal(input.isPaused(), true, 'detaching stops reading');
});
