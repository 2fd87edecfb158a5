'use strict';
// The command line of scripts/mutate: parsing, checking, and the --help text. A bad command line
// throws a UsageError whose message is the one line the user sees (exit status 2).

const fs = require('fs');
const { languageOf } = require('./scanner');

class UsageError extends Error {}

const USAGE = `Usage: scripts/mutate --file PATH[:FIRST-LAST] ... --test "SHELL CMD" [options]

Mutation testing: changes the code at one place (one mutant), rebuilds, runs the tests, and tells
whether any test noticed (the mutant is "killed") or not (it "survived"); then puts the code back.
Every survivor names a line that no test checks closely enough (or an equivalent mutant: see
docs/mutation-testing.md).

  --file PATH[:FIRST-LAST]  a C/C++ (.c .cc .cpp .h .hpp .ino ...) or JavaScript (.js .mjs .cjs)
                            file to mutate, optionally only lines FIRST to LAST; may be repeated
  --test "CMD"              the shell command that runs the tests (exit status 0 = they pass),
                            e.g. "ctest --test-dir build -R '^Quaternion' --output-on-failure"
  --build "CMD"             the shell command that rebuilds after each change, e.g.
                            "cmake --build build --target test_quaternion"; a mutant it fails on
                            "does not compile" and is not counted
  --timeout SECONDS         a test run longer than this is stopped and the mutant counted as
                            "timeout" (killed, shown apart); default: 4 times the unmutated run,
                            at least 10 s
  --sample N                run only N mutants, chosen at random (repeatably: see --seed)
  --seed S                  the seed of --sample (a whole number; default 1)
  --jsonl OUT               append one JSON line per mutant run to OUT
  --resume                  with --jsonl: skip the mutants OUT already holds (same ids: file,
                            line, column, operator, replacement) and report them with the rest
  --list                    print the mutants that would run and stop (runs nothing)
  --restore                 after a crash: put back every --file from its leftover backup
  --fail-on-survivor        exit status 3 when a mutant survived
  -h, --help                this text

Operators: relational flips (< <= > >= == != === !==), arithmetic (+ - * / += -= *= /= ++ --),
&& <-> ||, true <-> false, integer literals (0 -> 1, 1 -> 0, n -> n+1), floats (x.y -> 2*x.y),
hex/binary masks (one bit flipped: 0x03 -> 0x07), deleting an expression statement, negating a
return. Comments, strings, character literals, regular expressions, preprocessor lines
(#include, #define, #if) and JavaScript imports are never changed. In C/C++, binary operators
are changed only with white space on both sides (so std::array<float, 3> and float* p are not).

The build and the tests run first on the unmutated code; if they fail, nothing is mutated (exit 1).
Before the first change every file gets a backup beside it (.NAME.mutate-backup), removed when the
run ends; the file is put back after each mutant, on an error, and on Ctrl-C or SIGTERM. A backup
left by a crash stops the next start until "--restore" (with the same --file options) puts it back.
Progress goes to stderr; the report (a table per file and every survivor) to stdout.

Exit status: 0 the run completed (survivors are findings, not failures), 1 the unmutated code
fails or a backup is left over, 2 a bad command line, 3 survivors with --fail-on-survivor,
130/143 interrupted (sources restored).`;

function wholeNumber(name, value, min) {
  if (value === undefined || !/^[0-9]+$/.test(value) || Number(value) < min) {
    throw new UsageError(`${name} needs a whole number${min > 0 ? ` of at least ${min}` : ''}, not '${value === undefined ? '' : value}'`);
  }
  return Number(value);
}

// PATH or PATH:FIRST-LAST (PATH:N is the line N alone); a PATH that itself holds a ':' is taken whole.
function parseFile(spec) {
  const m = /^(.*):([^:]*)$/.exec(spec);
  if (!m || fs.existsSync(spec)) return { path: spec, range: null };
  const r = /^([0-9]+)-([0-9]+)$/.exec(m[2]) || /^([0-9]+)()$/.exec(m[2]);
  if (!r) throw new UsageError(`--file ${spec}: the line range '${m[2]}' is not FIRST-LAST (two line numbers)`);
  const first = Number(r[1]);
  const last = r[2] === '' ? first : Number(r[2]);
  if (first < 1 || last < first) throw new UsageError(`--file ${spec}: the line range ${m[2]} is empty or starts before line 1`);
  return { path: m[1], range: [first, last] };
}

function parse(argv) {
  const o = { files: [], test: null, build: null, timeout: null, sample: null, seed: 1, jsonl: null,
    resume: false, list: false, restore: false, failOnSurvivor: false, help: false };
  for (let k = 0; k < argv.length; k++) {
    const a = argv[k];
    const value = () => {
      if (k + 1 >= argv.length) throw new UsageError(`${a} needs a value (see scripts/mutate --help)`);
      return argv[++k];
    };
    switch (a) {
      case '-h': case '--help': o.help = true; break;
      case '--file': o.files.push(parseFile(value())); break;
      case '--test': o.test = value(); break;
      case '--build': o.build = value(); break;
      case '--timeout': o.timeout = wholeNumber('--timeout', argv[++k], 1); break;
      case '--sample': o.sample = wholeNumber('--sample', argv[++k], 1); break;
      case '--seed': o.seed = wholeNumber('--seed', argv[++k], 0); break;
      case '--jsonl': o.jsonl = value(); break;
      case '--resume': o.resume = true; break;
      case '--list': o.list = true; break;
      case '--restore': o.restore = true; break;
      case '--fail-on-survivor': o.failOnSurvivor = true; break;
      default: throw new UsageError(`unknown option '${a}' (see scripts/mutate --help)`);
    }
  }
  if (o.help) return o;
  if (o.files.length === 0) throw new UsageError('no --file given: name the file(s) to mutate (see scripts/mutate --help)');
  if (!o.test && !o.list && !o.restore) throw new UsageError('no --test given: name the command that runs the tests (see scripts/mutate --help)');
  if (o.resume && !o.jsonl) throw new UsageError('--resume needs --jsonl OUT (the journal of the earlier run)');
  for (const f of o.files) {
    if (!fs.existsSync(f.path)) throw new UsageError(`--file ${f.path}: no such file`);
    if (!fs.statSync(f.path).isFile()) throw new UsageError(`--file ${f.path}: not a file`);
    if (!languageOf(f.path)) throw new UsageError(`--file ${f.path}: not a C/C++ or JavaScript file (by its extension)`);
    if (f.range) {
      const text = fs.readFileSync(f.path, 'utf8');
      const lines = text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
      if (f.range[1] > lines) throw new UsageError(`--file ${f.path}:${f.range[0]}-${f.range[1]}: the file has only ${lines} lines`);
    }
  }
  return o;
}

module.exports = { parse, USAGE, UsageError };
