'use strict';
// scripts/mutate with a --build command, for real, on a copy of the C++ fixture (fixture/cpp,
// built with g++): a mutant that does not compile is shown apart and not counted.

const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { copyFixture, mutate, tableRow, survivors } = require('./helpers');

test('C++ with --build: killed, an equivalent survivor, and "does not compile" not counted; bits.cpp unchanged', () => {
  const dir = copyFixture('cpp');
  const cxx = process.env.MUTATE_TEST_CXX || 'g++'; // ctest passes the build's C++ compiler
  execFileSync(cxx, ['-std=c++17', '-c', 'check_bits.cpp'], { cwd: dir });
  const original = fs.readFileSync(path.join(dir, 'bits.cpp'));
  // Line 8: v & 0x03 -> 0x07 and !(v & 0x03), both killed. Line 16: a < b -> a <= b survives (it
  // is equivalent: for a == b both branches give the same Pair); !(a < b ? Pair... : Pair...)
  // does not compile.
  const r = mutate(dir, ['--file', 'bits.cpp:8', '--file', 'bits.cpp:16',
    '--build', `"${cxx}" -std=c++17 -Wall -Wextra -Werror -o check bits.cpp check_bits.o`, '--test', './check']);
  assert.strictEqual(r.code, 0, r.stderr);
  assert.deepStrictEqual(tableRow(r.stdout, 'bits.cpp'), ['bits.cpp', '4', '2', '1', '0', '1', '67 %']);
  assert.deepStrictEqual(survivors(r.stdout), [
    'bits.cpp:16: Pair order(int a, int b) { return a < b ? Pair{a, b} : Pair{b, a}; } → Pair order(int a, int b) { return a <= b ? Pair{a, b} : Pair{b, a}; }',
  ]);
  assert.match(r.stderr, /bits\.cpp:16: negate-return .*: does not compile \(not counted\)/);
  assert.match(r.stderr, /bits\.cpp:8: bitmask "0x03" → "0x07": killed/);
  assert.ok(fs.readFileSync(path.join(dir, 'bits.cpp')).equals(original), 'bits.cpp is byte-identical afterwards');
  assert.ok(!fs.existsSync(path.join(dir, '.bits.cpp.mutate-backup')));
  execFileSync('./check', { cwd: dir }); // rebuilt from the unmutated code at the end: it passes
});
