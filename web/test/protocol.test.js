// The line parser against the shared golden lines (test/data/protocol-golden.txt, written with the
// firmware's formatter) and against malformed lines the bridge must drop.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { parseLine, isCommandByte, allFinite, COMMAND_BYTES, MAX_LINE_BYTES, STREAM_MODES, modeOfKind } from '../shared/protocol.js';

const goldenPath = fileURLToPath(new URL('../../test/data/protocol-golden.txt', import.meta.url));

function goldenNumber(token) {
  const special = { nan: NaN, inf: Infinity, '-inf': -Infinity };
  return Object.hasOwn(special, token) ? special[token] : Number(token);
}

function decimalsOf(token) {
  const dot = token.indexOf('.');
  return dot < 0 ? 0 : token.length - dot - 1;
}

test('golden lines parse to their values within half a unit of the last printed decimal', (t) => {
  if (!existsSync(goldenPath)) {
    t.skip(`golden file not there yet: ${goldenPath}`);
    return;
  }
  const rows = readFileSync(goldenPath, 'utf8').split('\n')
    .filter((l) => l.length > 0 && !l.startsWith('#'));
  assert.ok(rows.length > 0, 'golden file has rows');
  const kindsSeen = new Set();
  for (const row of rows) {
    const first = row.indexOf('|');
    const second = row.indexOf('|', first + 1);
    const kind = row.slice(0, first);
    const values = row.slice(first + 1, second).trim().split(/\s+/).map(goldenNumber);
    const line = row.slice(second + 1);
    const parsed = parseLine(line);
    assert.ok(parsed, `parses: ${line}`);
    assert.equal(parsed.kind, kind, `kind of ${line}`);
    assert.equal(parsed.values.length, values.length, `field count of ${line}`);
    // The printed tokens (labels stripped) tell how many decimals each value was rounded to.
    const tokens = line.split(' ').slice(1).map((tok) => tok.replace(/^[a-z]+:/, ''));
    parsed.values.forEach((v, i) => {
      // VALUES are float32 numbers (the firmware's Scalar); integers (counters, times) are exact.
      const integerField = /^\d+$/.test(tokens[i]);
      const expected = integerField ? values[i] : Math.fround(values[i]);
      if (!Number.isFinite(expected)) {
        assert.ok(Object.is(v, expected), `${kind} field ${i}: parsed ${v}, golden ${expected} in "${line}"`);
        return;
      }
      const tolerance = 0.5 * 10 ** -decimalsOf(tokens[i]) + 1e-12 * Math.max(1, Math.abs(expected));
      assert.ok(Math.abs(v - expected) <= tolerance,
        `${kind} field ${i}: parsed ${v}, golden ${expected} (± ${tolerance}) in "${line}"`);
    });
    kindsSeen.add(kind);
  }
  for (const kind of ['QC', 'HEAD', 'RAW', 'FLAT']) assert.ok(kindsSeen.has(kind), `golden file covers ${kind}`);
});

test('well-formed lines of every kind parse with named fields', () => {
  const head = parseLine('HEAD 4294967295 1.0000 0.0000 -0.0000 0.0000 0.7071 0.7071 0.0000 0.0000 10.50 -3.25 0.00');
  assert.equal(head.kind, 'HEAD');
  assert.equal(head.fields.t, 4294967295);
  assert.equal(head.fields.cx, 0.7071);
  assert.equal(head.fields.wy, -3.25);
  const flat = parseLine('FLAT gyr:1.500 acc:-2.000 comp:0.250');
  assert.deepEqual(flat.values, [1.5, -2, 0.25]);
  assert.deepEqual(parseLine('nReads/sec: 1000').values, [1000]);
  assert.equal(parseLine('nReads/sec: 1000.5'), null, 'the read rate is a whole number');
  assert.deepEqual(parseLine('EA 10.000 -20.000 30.000').fields, { pitch: 10, yaw: -20, roll: 30 });
  assert.deepEqual(parseLine('GYR: 0.100 0.200 0.300\r').values, [0.1, 0.2, 0.3]);
  assert.equal(parseLine('RAW 123 1.000 2.000 3.000 0.1000 9.8100 0.0000').fields.ay, 9.81);
});

test('nan and inf fields are protocol but flagged as not finite', () => {
  const line = parseLine('QC nan inf -inf 0.000');
  assert.equal(line.kind, 'QC');
  assert.ok(Number.isNaN(line.values[0]));
  assert.equal(line.values[2], -Infinity);
  assert.equal(allFinite(line.values), false);
  assert.equal(allFinite(parseLine('QC 1.000 0.000 0.000 0.000').values), true);
});

test('messages are recognised, mode acknowledgements decoded', () => {
  assert.deepEqual(parseLine('# mode: 7 HEAD').mode, { number: 7, name: 'HEAD' });
  assert.deepEqual(parseLine('# mode 1 FLAT').mode, { number: 1, name: 'FLAT' }, 'older firmware');
  assert.equal(parseLine('# mode: 7 HEAD plus').mode, undefined);
  assert.equal(parseLine('# ERROR: IMU not found').kind, 'MESSAGE');
  assert.equal(parseLine('#').kind, 'MESSAGE');
  // '# ' with nothing after it is a message with empty text (it starts with '# '), not garbage.
  assert.deepEqual(parseLine('# '), { kind: 'MESSAGE', text: '', line: '# ' });
});

test('RAW with the magnetometer (10 fields) and its calibration (13) and INFO MAG lines parse', () => {
  const six = parseLine('RAW 123 1.000 2.000 3.000 0.1000 9.8100 0.0000');
  assert.equal(six.values.length, 7);
  assert.equal(six.fields.mx, undefined);
  const raw = parseLine('RAW 123 1.000 2.000 3.000 0.1000 9.8100 0.0000 19.25 -70.36 -11.55');
  assert.equal(raw.kind, 'RAW');
  assert.deepEqual([raw.fields.mx, raw.fields.my, raw.fields.mz], [19.25, -70.36, -11.55]);
  assert.equal(raw.fields.cx, undefined);
  const cal = parseLine('RAW 4294967295 0.000 0.000 0.000 0.0000 9.8100 0.0000 25.00 -25.00 0.00 -21.40 -43.30 25.00');
  assert.deepEqual(cal.values.slice(7), [25, -25, 0, -21.4, -43.3, 25]);
  assert.equal(cal.fields.cz, 25);
  const none = parseLine('MAG: none');
  assert.equal(none.kind, 'MAG');
  assert.equal(none.state, 'none');
  assert.deepEqual(none.values, []);
  const mag = parseLine('MAG: uncalibrated 74.46 70.69');
  assert.equal(mag.state, 'uncalibrated');
  assert.deepEqual(mag.fields, { norm: 74.46, dip: 70.69 });
  assert.deepEqual(parseLine('MAG: calibrated 49.98 -61.38').values, [49.98, -61.38]);
  for (const bad of ['RAW 1 0 0 0 0 0 0 1', 'RAW 1 0 0 0 0 0 0 1 2', 'RAW 1 0 0 0 0 0 0 1 2 3 4', 'RAW 1 0 0 0 0 0 0 1 2 x',
    'MAG:', 'MAG: none 1', 'MAG: uncalibrated 1', 'MAG: uncalibrated 1 2 3', 'MAG: Calibrated 1 2', 'MAG: calibrated x 2', 'MAG: 1 2 3']) {
    assert.equal(parseLine(bad), null, `refused: ${bad}`);
  }
});

test('malformed lines are refused', () => {
  const bad = [
    '', 'QC 1 0 0', 'QC 1 0 0 0 0', 'QC 1 0 x 0', 'QC NaN 0 0 0', 'QC Infinity 0 0 0', 'QC 1e3 0 0 0', 'QC 0x1 0 0 0',
    'QC  1 0 0 0', 'qc 1 0 0 0', 'HEAD -5 1 0 0 0 1 0 0 0 0 0 0', 'HEAD 1.5 1 0 0 0 1 0 0 0 0 0 0',
    'RAW 4294967296 0 0 0 0 0 0', 'FLAT acc:1 gyr:2 comp:3', 'FLAT gyr:1 acc:2', 'hello world',
    '#garbage', '# \u0001binary', `QC ${'1'.repeat(MAX_LINE_BYTES)} 0 0 0`, '\u00ff\u00fe QC 1 0 0 0',
  ];
  for (const line of bad) assert.equal(parseLine(line), null, `refused: ${JSON.stringify(line)}`);
  assert.equal(parseLine(undefined), null);
});

test('only the protocol command bytes are commands', () => {
  for (const c of COMMAND_BYTES) assert.ok(isCommandByte(c), c);
  for (const c of ['8', 'x', 'd', 'R', '\n', '\r', '', '12', ' ', 'rr']) assert.equal(isCommandByte(c), false, JSON.stringify(c));
});

test('the widest line the board can print (HEAD, every float at 39 digits) parses; one character more is refused', () => {
  // docs/protocol.md: floats print in full, so the widest HEAD line is 515 characters (516 with '\n').
  const q = ' -340282346638528859811704183484516925440.0000';
  const w = ' -340282346638528859811704183484516925440.00';
  const widest = `HEAD 4294967295${q.repeat(8)}${w.repeat(3)}`;
  assert.equal(widest.length, 515);
  assert.ok(widest.length <= MAX_LINE_BYTES, 'within the one shared limit');
  const parsed = parseLine(widest);
  assert.ok(parsed, 'the widest HEAD line is a protocol line');
  assert.equal(parsed.kind, 'HEAD');
  assert.equal(parsed.values[1], -340282346638528859811704183484516925440);
  assert.equal(parseLine(`${widest}\r`).kind, 'HEAD', 'with a CR too');
  // The limit is one more than the widest line (not just "at least it"): a longer limit would let a
  // line through that the board cannot print, so the bridge would pass garbage of that length on.
  assert.equal(MAX_LINE_BYTES, widest.length + 1, 'the limit is the widest line plus one');
  assert.equal(parseLine(`# ${'x'.repeat(MAX_LINE_BYTES - 2)}`).kind, 'MESSAGE', 'exactly the limit');
  assert.equal(parseLine(`# ${'x'.repeat(MAX_LINE_BYTES - 1)}`), null, 'one more');
});

test('an empty field (two spaces where a number was lost) is refused, not read as 0', () => {
  // A dropped byte on the serial line can turn "QC 1 0 0 0" into "QC  0 0 0": the field count is
  // right, but the empty token is not a number (Number('') would be 0, a made-up value).
  for (const line of ['QC  0 0 0', 'QC 1 0 0 ', 'GYR:  1 2', 'RAW 5  0 0 0 0 0', 'FLAT gyr: acc:1 comp:2', 'MAG: calibrated  60']) {
    assert.equal(parseLine(line), null, `refused: ${JSON.stringify(line)}`);
  }
  for (const line of ['QC . 0 0 0', 'QC - 0 0 0', 'QC -. 0 0 0']) assert.equal(parseLine(line), null, JSON.stringify(line));
});

test('the stream mode names are the firmware\'s (streamModeName in lib/SerialProtocol), by number', () => {
  // The pages name modes from STREAM_MODES; the board acknowledges with `# mode: N NAME` from
  // streamModeName(). Both lists are read here: the firmware's enum numbers and its switch.
  const dir = fileURLToPath(new URL('../../lib/SerialProtocol/src/', import.meta.url));
  const header = readFileSync(`${dir}VrduinoSerialProtocol.h`, 'utf8');
  const source = readFileSync(`${dir}VrduinoSerialProtocol.cpp`, 'utf8');
  const numbers = Object.fromEntries([...header.match(/enum class StreamMode[^{]*\{([^}]*)\}/)[1]
    .matchAll(/(\w+) = (\d+)/g)].map((m) => [m[1], Number(m[2])]));
  const names = {};
  for (const m of source.matchAll(/case StreamMode::(\w+): return "([A-Z]+)";/g)) names[numbers[m[1]]] = m[2];
  assert.equal(Object.keys(names).length, 8, JSON.stringify(names));
  assert.deepEqual({ ...STREAM_MODES }, names);
});

test('each data line belongs to the stream mode of its name (modeOfKind), QC to none', () => {
  // The pages tell which mode the board streams from the lines that arrive (and the render page asks
  // for HEAD only while it sees the start-up mode): a line's mode is the one that prints it.
  const printedBy = {
    INFO_RATE: 'INFO', GYR_BIAS: 'INFO', GYR_VAR: 'INFO', ACC_BIAS: 'INFO', ACC_VAR: 'INFO', MAG: 'INFO',
    FLAT: 'FLAT', QG: 'THREED', EA: 'THREED', QH: 'THREED', GYR: 'GYR', ACC: 'ACC', RAW: 'RAW', HEAD: 'HEAD',
  };
  for (const [kind, name] of Object.entries(printedBy)) assert.equal(STREAM_MODES[modeOfKind(kind)], name, kind);
  assert.equal(modeOfKind('QC'), null, 'QC lines come in THREED and QC modes');
  assert.equal(modeOfKind('MESSAGE'), null);
});
