'use strict';
// The report's pieces, in-process: durations of the progress line and the table's counts.

const test = require('node:test');
const assert = require('node:assert');
const { duration, summary } = require('../report');

test('durations in the progress line: whole seconds, never "1 min 60 s"', () => {
  assert.deepStrictEqual([3.4, 59.6, 119.6, 125, 3725].map(duration), ['3 s', '1 min 0 s', '2 min 0 s', '2 min 5 s', '1 h 2 min']);
});

test('the table: a row per file and a total; no-compile is not counted in the score', () => {
  const m = (file, line) => ({ file, line, before: `b${line}`, after: `a${line}` });
  const { text, total } = summary([
    { mutant: m('a.js', 1), verdict: 'killed' }, { mutant: m('a.js', 2), verdict: 'survived' },
    { mutant: m('a.js', 3), verdict: 'no-compile' }, { mutant: m('b.cpp', 4), verdict: 'timeout' },
  ]);
  const rows = text.split('\n').slice(1, 4).map((l) => l.trim().split(/\s{2,}/));
  assert.deepStrictEqual(rows, [['a.js', '3', '1', '1', '0', '1', '50 %'], ['b.cpp', '1', '0', '0', '1', '0', '100 %'],
    ['total', '4', '1', '1', '1', '1', '67 %']]);
  assert.strictEqual(total.survived, 1);
  assert.match(text, /Survivors \(1\): no test noticed these changes\na\.js:2: b2 → a2\n$/);
});
