'use strict';
// scripts/mutate's command line: --help, --list, and every bad command line (one line naming the
// problem, exit 2, nothing run).

const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const { copyFixture, mutate, mutateAsync } = require('./helpers');

test('--help describes every option', () => {
  const r = mutate(process.cwd(), ['--help']);
  assert.strictEqual(r.code, 0);
  for (const o of ['--file PATH[:FIRST-LAST]', '--test', '--build', '--timeout', '--sample', '--seed', '--jsonl',
    '--resume', '--list', '--restore', '--fail-on-survivor', 'Exit status']) assert.ok(r.stdout.includes(o), o);
});

test('--list prints the mutants and runs nothing; comments, strings, regexes and imports are left alone', () => {
  const dir = copyFixture('js');
  const r = mutate(dir, ['--file', 'ages.js:6', '--test', 'touch ran']);
  assert.ok(fs.existsSync(path.join(dir, 'ran')), 'without --list the test command runs');
  fs.rmSync(path.join(dir, 'ran'));
  assert.strictEqual(r.code, 0);
  const list = mutate(dir, ['--file', 'ages.js', '--list', '--test', 'touch ran']);
  assert.strictEqual(list.code, 0, list.stderr);
  assert.ok(!fs.existsSync(path.join(dir, 'ran')), '--list runs nothing');
  const lines = list.stdout.trim().split('\n');
  assert.strictEqual(lines.pop(), '15 mutants');
  assert.deepStrictEqual(lines.slice(0, 3), [
    'ages.js:6:10: negate-return: return age >= 18; → return !(age >= 18);',
    'ages.js:6:14: relational: return age >= 18; → return age > 18;',
    'ages.js:6:17: integer: return age >= 18; → return age >= 19;',
  ]);
  assert.ok(lines.includes('ages.js:17:14: relational: while (n-- > 0) steps++; → while (n-- >= 0) steps++;'));
  assert.ok(lines.includes('ages.js:17:19: delete-statement: while (n-- > 0) steps++; → while (n-- > 0) {}'));
  const mutatedLines = new Set(lines.map((l) => Number(l.split(':')[1])));
  assert.deepStrictEqual([...mutatedLines], [6, 10, 11, 12, 16, 17, 18, 24], 'not the comments (1-4), LABEL (21) or PATTERN (22)');
  const one = mutate(dir, ['--file', 'ages.js:11-11', '--list']);
  assert.strictEqual(one.stdout, 'ages.js:11:27: delete-statement: for (const p of prices) sum += p; → for (const p of prices) {}\n' +
    'ages.js:11:31: arithmetic: for (const p of prices) sum += p; → for (const p of prices) sum -= p;\n2 mutants\n');
});

test('--sample N --seed S picks the same N mutants for the same seed, others for another', () => {
  const dir = copyFixture('js');
  const pick = (seed) => mutate(dir, ['--file', 'ages.js', '--list', '--sample', '5', '--seed', String(seed)]).stdout;
  assert.strictEqual(pick(3), pick(3));
  assert.strictEqual(pick(3).trim().split('\n').pop(), '5 mutants');
  assert.notStrictEqual(pick(3), pick(4));
});

test('C++: templates, pointers, unary minus, #include, strings and char literals are left alone', () => {
  const dir = copyFixture('cpp');
  const r = mutate(dir, ['--file', 'bits.cpp', '--list']);
  assert.strictEqual(r.code, 0, r.stderr);
  const lines = r.stdout.trim().split('\n');
  assert.strictEqual(lines.pop(), '21 mutants');
  const at = (line) => lines.filter((l) => l.startsWith(`bits.cpp:${line}:`)).map((l) => l.split(': ').slice(1, 2)[0] + ' @' + l.split(':')[2]);
  assert.deepStrictEqual([1, 2, 3, 5, 6].flatMap(at), [], 'comments, #include, the string line');
  assert.deepStrictEqual(at(12), ['relational @9', 'integer @11', 'negate-return @21', 'integer @22'], 'the - of -1 is not arithmetic');
  assert.ok(!at(18).includes('relational @33'), 'std::array<int, 3> is a template, not a comparison');
  assert.ok(lines.includes("bits.cpp:18:78: relational: std::size_t count(const std::array<int, 3>& v) { return v.size() + (kName[0] == 'a' ? 0 : 1); } → std::size_t count(const std::array<int, 3>& v) { return v.size() + (kName[0] != 'a' ? 0 : 1); }"));
});

test('a bad command line: one line naming the problem, exit 2', async () => {
  const dir = copyFixture('js');
  const cases = [
    [['--file', 'ages.js', '--test', 'true', '--frobnicate'], "unknown option '--frobnicate'"],
    [['--test', 'true'], 'no --file given'],
    [['--file', 'ages.js'], 'no --test given'],
    [['--file', 'missing.js', '--test', 'true'], '--file missing.js: no such file'],
    [['--file', 'ages.js:9-3', '--test', 'true'], 'the line range 9-3 is empty'],
    [['--file', 'ages.js:0-3', '--test', 'true'], 'the line range 0-3 is empty or starts before line 1'],
    [['--file', 'ages.js:a-b', '--test', 'true'], "the line range 'a-b' is not FIRST-LAST"],
    [['--file', 'ages.js:1-999', '--test', 'true'], 'ages.js:1-999: the file has only 24 lines'],
    [['--file', 'ages.js', '--test', 'true', '--sample'], "--sample needs a whole number of at least 1, not ''"],
    [['--file', 'ages.js', '--test', 'true', '--sample', 'ten'], "--sample needs a whole number of at least 1, not 'ten'"],
    [['--file', 'ages.js', '--test', 'true', '--timeout', '0'], "--timeout needs a whole number of at least 1, not '0'"],
    [['--file', 'ages.js', '--test'], '--test needs a value'],
    [['--file', 'ages.js', '--test', 'true', '--resume'], '--resume needs --jsonl OUT'],
    [['--file', 'check-ages.txt', '--test', 'true'], 'check-ages.txt: not a C/C++ or JavaScript file'],
  ];
  fs.writeFileSync(path.join(dir, 'check-ages.txt'), 'x < 1\n');
  const results = await Promise.all(cases.map(([args]) => mutateAsync(dir, args)));
  for (const [k, [args, message]] of cases.entries()) {
    const r = results[k];
    assert.strictEqual(r.code, 2, `${args.join(' ')}: exit ${r.code}`);
    assert.strictEqual(r.stderr.split('\n').length, 2, `one line: ${r.stderr}`);
    assert.ok(r.stderr.startsWith('mutate: ') && r.stderr.includes(message), `${args.join(' ')}: ${r.stderr}`);
    assert.strictEqual(r.stdout, '');
  }
});
