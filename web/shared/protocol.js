// The VRduino serial protocol (docs/protocol.md) as seen by the bridge and the pages:
// the command bytes a host may send, the stream modes, and a strict parser for the lines the
// board prints. Plain ES module without dependencies, so Node (bridge, tests) and the
// browser (pages) import the same file.

/** Stream modes by number, as acknowledged by the board with `# mode: N NAME`. */
export const STREAM_MODES = Object.freeze({
  0: 'INFO', 1: 'FLAT', 2: 'THREED', 3: 'GYR', 4: 'ACC', 5: 'QC', 6: 'RAW', 7: 'HEAD',
});

/** Every byte the board understands; the bridge forwards only these from pages. */
export const COMMAND_BYTES = Object.freeze(['0', '1', '2', '3', '4', '5', '6', '7', 'r', 'b', 'm', '?']);

const COMMAND_SET = new Set(COMMAND_BYTES);

/** True when `text` is exactly one protocol command byte. */
export function isCommandByte(text) {
  return typeof text === 'string' && text.length === 1 && COMMAND_SET.has(text);
}

/**
 * WebSocket messages from the bridge: the protocol lines of one serial read, in order, joined by
 * '\n' (no line end after the last), so a message of one line is that line as before.
 */
export function joinLines(lines) {
  return lines.join('\n');
}

/** The lines of one bridge message, in order (see joinLines). */
export function splitMessage(text) {
  return typeof text === 'string' ? text.split('\n') : [];
}

/**
 * The one line-length limit of the protocol, counted without the line end: the longest line the
 * board can print is a HEAD line with every float at its widest (39 integer digits, docs/protocol.md),
 * 515 characters, 516 bytes with its '\n' (the firmware's buffer, protocol::kMaxLineChars in
 * lib/SerialProtocol, is 517: that line, '\n' and NUL). The limit is 516, one more than the longest
 * line. The bridge drops longer lines before parsing them and this parser refuses them, so a line
 * that the board may print is never garbage and nothing longer reaches a page.
 */
export const MAX_LINE_BYTES = 516;

// Line layouts: prefix token, then the number of numeric fields and which of them are integers.
// `fields` names the values (in order) for convenience; `values` keeps them as an array.
const LAYOUTS = {
  'nReads/sec:': { kind: 'INFO_RATE', fields: ['n'], integer: [0] },
  'GYR_BIAS:': { kind: 'GYR_BIAS', fields: ['x', 'y', 'z'] },
  'GYR_VAR:': { kind: 'GYR_VAR', fields: ['x', 'y', 'z'] },
  'ACC_BIAS:': { kind: 'ACC_BIAS', fields: ['x', 'y', 'z'] },
  'ACC_VAR:': { kind: 'ACC_VAR', fields: ['x', 'y', 'z'] },
  QG: { kind: 'QG', fields: ['w', 'x', 'y', 'z'] },
  EA: { kind: 'EA', fields: ['pitch', 'yaw', 'roll'] },
  QC: { kind: 'QC', fields: ['w', 'x', 'y', 'z'] },
  QH: { kind: 'QH', fields: ['w', 'x', 'y', 'z'] },
  'GYR:': { kind: 'GYR', fields: ['x', 'y', 'z'] },
  'ACC:': { kind: 'ACC', fields: ['x', 'y', 'z'] },
  // RAW: 7 fields, + mx my mz (magnetometer, µT, factory-adjusted only) on a board with a working
  // magnetometer, + cx cy cz (the same field calibrated) when a calibration is set.
  RAW: {
    kind: 'RAW',
    fields: ['t', 'gx', 'gy', 'gz', 'ax', 'ay', 'az', 'mx', 'my', 'mz', 'cx', 'cy', 'cz'],
    counts: [7, 10, 13],
    integer: [0],
  },
  HEAD: {
    kind: 'HEAD',
    fields: ['t', 'hw', 'hx', 'hy', 'hz', 'cw', 'cx', 'cy', 'cz', 'wx', 'wy', 'wz'],
    integer: [0],
  },
};

const NONE = Object.freeze([]);

// FLAT carries labelled values, in this order.
const FLAT_LABELS = ['gyr:', 'acc:', 'comp:'];

const DECIMAL = /^[-+]?(?:\d+\.?\d*|\.\d+)$/;
const UNSIGNED = /^\d+$/;
const UINT32_MAX = 4294967295;

// The firmware prints non-finite floats as nan, inf and -inf (docs/protocol.md, golden lines).
const NON_FINITE = { nan: NaN, inf: Infinity, '-inf': -Infinity };

function parseDecimal(token) {
  if (Object.hasOwn(NON_FINITE, token)) return NON_FINITE[token];
  if (!DECIMAL.test(token)) return null;
  const v = Number(token);
  return Number.isFinite(v) ? v : null;
}

function parseUnsigned(token) {
  if (!UNSIGNED.test(token)) return null;
  const v = Number(token);
  return v <= UINT32_MAX ? v : null;
}

function build(kind, fieldNames, values, line) {
  const fields = {};
  fieldNames.forEach((name, i) => { fields[name] = values[i]; });
  return { kind, values, fields, line };
}

/**
 * Parses one line (without its line ending; a trailing CR is tolerated).
 * Returns `{kind, values, fields, line}` for a data line, `{kind: 'MESSAGE', text, mode?, line}`
 * for a `# ` message (with `mode: {number, name}` for a mode acknowledgement), or null when the
 * line is not a protocol line (garbage, wrong field count, non-numeric field). `nan`, `inf` and
 * `-inf` fields are protocol (the formatter prints them) and parse to NaN/±Infinity: users of the
 * values must check `allFinite` before applying them.
 */
export function parseLine(rawLine) {
  if (typeof rawLine !== 'string') return null;
  const line = rawLine.endsWith('\r') ? rawLine.slice(0, -1) : rawLine;
  if (line.length === 0 || line.length > MAX_LINE_BYTES) return null;
  if (line.startsWith('#')) {
    // Messages for people: printable text only, so binary noise that happens to start with '#' is refused.
    if (!/^#( [\x20-\x7e]*)?$/.test(line)) return null;
    const text = line.slice(2);
    const message = { kind: 'MESSAGE', text, line };
    // `mode: N NAME` (firmware before the Serial Plotter-neutral messages: `mode N NAME`).
    const ack = /^mode:? (\d+) ([A-Z]+)$/.exec(text);
    if (ack) message.mode = { number: Number(ack[1]), name: ack[2] };
    const magcal = parseMagCalibration(text);
    if (magcal) message.magcal = magcal;
    return message;
  }
  const tokens = line.split(' ');
  if (tokens[0] === 'FLAT') {
    if (tokens.length !== 1 + FLAT_LABELS.length) return null;
    const values = [];
    for (let i = 0; i < FLAT_LABELS.length; i++) {
      const token = tokens[i + 1];
      if (!token.startsWith(FLAT_LABELS[i])) return null;
      const v = parseDecimal(token.slice(FLAT_LABELS[i].length));
      if (v === null) return null;
      values.push(v);
    }
    return build('FLAT', ['gyr', 'acc', 'comp'], values, line);
  }
  if (tokens[0] === 'MAG:') return parseMagInfo(tokens, line);
  const layout = LAYOUTS[tokens[0]];
  if (!layout) return null;
  const count = tokens.length - 1;
  if (layout.counts ? !layout.counts.includes(count) : count !== layout.fields.length) return null;
  const integer = layout.integer ?? NONE;
  const values = [];
  for (let i = 0; i < count; i++) {
    const v = integer.includes(i) ? parseUnsigned(tokens[i + 1]) : parseDecimal(tokens[i + 1]);
    if (v === null) return null;
    values.push(v);
  }
  return build(layout.kind, layout.fields.slice(0, count), values, line);
}

// The magnetometer in INFO (docs/protocol.md): `MAG: none`, or `MAG: STATE NORM DIP` with STATE a
// lower-case word (`uncalibrated`, `calibrated`), the field norm in µT and its dip in degrees.
// Parsed as kind MAG with `state`, and `values`/`fields` {norm, dip} (empty for none).
function parseMagInfo(tokens, line) {
  const state = tokens[1];
  if (tokens.length < 2 || !/^[a-z]+$/.test(state)) return null;
  if (state === 'none') {
    if (tokens.length !== 2) return null;
    return { ...build('MAG', [], [], line), state };
  }
  if (tokens.length !== 4) return null;
  const values = [parseDecimal(tokens[2]), parseDecimal(tokens[3])];
  if (values.includes(null)) return null;
  return { ...build('MAG', ['norm', 'dip'], values, line), state };
}

/**
 * The magnetometer calibration's messages (command `m`, docs/protocol.md "Magnetometer
 * calibration"), given the text after `# `: `{phase: 'start', seconds}`, `{phase: 'progress',
 * secondsLeft, coverage (0..1), bins, totalBins, hint}` (hint: the board's advice while no
 * direction can be counted yet, or null), `{phase: 'accepted', stored, detail}`,
 * `{phase: 'refused', detail}` or, when the calibration in use no longer fits the board,
 * `{phase: 'misfit', detail}` (detail from the opening parenthesis on); null for any other message.
 */
export function parseMagCalibration(text) {
  if (typeof text !== 'string') return null;
  let m = /^magcal: turn the board .* for (\d+) s$/.exec(text);
  if (m) return { phase: 'start', seconds: Number(m[1]) };
  m = /^magcal: (\d+(?:\.\d+)?) s left, coverage (\d+) % \((\d+) of (\d+) directions(?:; ([^)]+))?\)$/.exec(text);
  if (m) {
    const bins = Number(m[3]);
    const totalBins = Number(m[4]);
    if (totalBins === 0 || bins > totalBins) return null;
    return { phase: 'progress', secondsLeft: Number(m[1]), coverage: bins / totalBins, bins, totalBins, hint: m[5] ?? null };
  }
  m = /^(WARNING: )?magcal: accepted, (.*)$/.exec(text);
  if (m) return { phase: 'accepted', stored: !m[1], detail: m[2] };
  m = /^WARNING: magcal: refused, (.*)$/.exec(text);
  if (m) return { phase: 'refused', detail: m[1] };
  m = /^WARNING: magcal: the calibration does not fit this board any more \((.*)$/.exec(text);
  if (m) return { phase: 'misfit', detail: `(${m[1]}` };
  return null;
}

/** True when every value of a parsed data line is a finite number. */
export function allFinite(values) {
  return Array.isArray(values) && values.every((v) => Number.isFinite(v));
}

/** Which stream mode a data line belongs to (a hint for status displays), or null. */
export function modeOfKind(kind) {
  switch (kind) {
    case 'INFO_RATE': case 'GYR_BIAS': case 'GYR_VAR': case 'ACC_BIAS': case 'ACC_VAR': case 'MAG': return 0;
    case 'FLAT': return 1;
    case 'QG': case 'EA': case 'QH': return 2;
    case 'GYR': return 3;
    case 'ACC': return 4;
    case 'QC': return null; // both THREED and QC mode print QC lines
    case 'RAW': return 6;
    case 'HEAD': return 7;
    default: return null;
  }
}
