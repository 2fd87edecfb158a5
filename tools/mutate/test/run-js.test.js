'use strict';
// scripts/mutate run for real on a copy of the JavaScript fixture (fixture/js: ages.js and its
// node:test file check-ages.js, which leaves isAdult's boundary untested on purpose).

const test = require('node:test');
const assert = require('node:assert');
const fs = require('fs');
const path = require('path');
const { copyFixture, mutate, startUntilMutated, alive, tableRow, survivors } = require('./helpers');

const TEST = 'node check-ages.js';

test('every mutant of ages.js: the two planted survivors exactly, the rest killed or timed out; the file unchanged', () => {
  const dir = copyFixture('js');
  const file = path.join(dir, 'ages.js');
  const original = fs.readFileSync(file);
  const r = mutate(dir, ['--file', 'ages.js', '--test', TEST, '--timeout', '8', '--jsonl', 'out.jsonl']);
  assert.strictEqual(r.code, 0, r.stderr);
  assert.deepStrictEqual(survivors(r.stdout), [
    'ages.js:6: return age >= 18; → return age > 18;',
    'ages.js:6: return age >= 18; → return age >= 19;',
  ]);
  // file, mutants, killed, survived, timeout, no-compile, score: the timeout is line 17's
  // n-- -> n++ (countdown never ends).
  assert.deepStrictEqual(tableRow(r.stdout, 'ages.js'), ['ages.js', '15', '12', '2', '1', '0', '87 %']);
  assert.match(r.stderr, /\[15\/15\] ages\.js:24: delete-statement "module\.exports = .*": killed/);
  assert.match(r.stderr, /\[9\/15\] ages\.js:17: arithmetic "--" → "\+\+": timeout/);
  assert.ok(fs.readFileSync(file).equals(original), 'ages.js is byte-identical afterwards');
  assert.deepStrictEqual(fs.readdirSync(dir).sort(), ['ages.js', 'check-ages.js', 'out.jsonl'], 'no backup left');
  const records = fs.readFileSync(path.join(dir, 'out.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  assert.strictEqual(records.length, 15);
  assert.strictEqual(new Set(records.map((x) => x.id)).size, 15);
  assert.deepStrictEqual(records[1], { ...records[1], id: 'ages.js:6:14:relational:>', line: 6, column: 14, verdict: 'survived' });
});

test('--jsonl/--resume: a resumed run skips what the journal holds and reports the whole set', () => {
  const dir = copyFixture('js');
  const args = ['--file', 'ages.js:5-10', '--test', `echo run >> runs.txt; ${TEST}`, '--jsonl', 'out.jsonl'];
  const first = mutate(dir, [...args, '--fail-on-survivor']);
  assert.strictEqual(first.code, 3, 'survivors with --fail-on-survivor: exit 3');
  const runs = () => fs.readFileSync(path.join(dir, 'runs.txt'), 'utf8').split('\n').filter(Boolean).length;
  assert.strictEqual(runs(), 1 + 4, 'the unmutated run and 4 mutants');
  const journal = path.join(dir, 'out.jsonl');
  const lines = fs.readFileSync(journal, 'utf8').trim().split('\n');
  assert.strictEqual(lines.length, 4);
  // Keep 2 records and a third cut short, as a crash while writing would leave it.
  fs.writeFileSync(journal, lines.slice(0, 2).join('\n') + '\n' + lines[2].slice(0, 20));
  fs.rmSync(path.join(dir, 'runs.txt'));
  const second = mutate(dir, [...args, '--resume']);
  assert.strictEqual(second.code, 0, second.stderr);
  assert.match(second.stderr, /2 of 4 mutants already in out\.jsonl; running the other 2/);
  assert.match(second.stderr, /out\.jsonl:3: not JSON \(cut short by a crash\?\); ignored/);
  assert.strictEqual(runs(), 1 + 2);
  assert.strictEqual(tableRow(second.stdout, 'ages.js').join(' '), tableRow(first.stdout, 'ages.js').join(' '));
  assert.deepStrictEqual(survivors(second.stdout), survivors(first.stdout));
  fs.rmSync(path.join(dir, 'runs.txt'));
  const third = mutate(dir, [...args, '--resume']);
  assert.strictEqual(third.code, 0, third.stderr);
  assert.match(third.stderr, /4 of 4 mutants already in/);
  assert.ok(!fs.existsSync(path.join(dir, 'runs.txt')), 'nothing run when the journal holds every mutant');
  assert.deepStrictEqual(tableRow(third.stdout, 'ages.js'), ['ages.js', '4', '2', '2', '0', '0', '50 %']);
});

// The test command sleeps only on mutated code, so the tool is caught with a mutant applied.
const SLOW_ON_MUTANT = `echo $$ > sh.pid; cmp -s ages.js ../ages.orig || sleep 30; ${TEST}`;

function slowFixture() {
  const root = copyFixture('js');
  const dir = path.join(root, 'work');
  fs.mkdirSync(dir);
  for (const f of ['ages.js', 'check-ages.js']) fs.renameSync(path.join(root, f), path.join(dir, f));
  fs.copyFileSync(path.join(dir, 'ages.js'), path.join(root, 'ages.orig'));
  return { dir, file: path.join(dir, 'ages.js'), original: fs.readFileSync(path.join(dir, 'ages.js')) };
}

test('SIGTERM in the middle of a mutant: the source is restored, the test command stopped, exit 143', async () => {
  const { dir, file, original } = slowFixture();
  const run = startUntilMutated(dir, ['--file', 'ages.js', '--test', SLOW_ON_MUTANT], file, original);
  await run.mutated;
  await new Promise((r) => setTimeout(r, 200)); // the test command is sleeping now
  const shPid = Number(fs.readFileSync(path.join(dir, 'sh.pid'), 'utf8'));
  run.child.kill('SIGTERM');
  const { code, stderr } = await run.exited;
  assert.strictEqual(code, 143, stderr);
  assert.match(stderr, /stopped by SIGTERM; ages\.js restored/);
  assert.ok(fs.readFileSync(file).equals(original), 'ages.js is byte-identical after SIGTERM');
  assert.ok(!fs.existsSync(path.join(dir, '.ages.js.mutate-backup')), 'backup removed');
  assert.ok(!alive(shPid), 'the test command was stopped with the tool');
});

test('a crash (SIGKILL) leaves the backup: the next start refuses, --restore puts the file back', async () => {
  const { dir, file, original } = slowFixture();
  const args = ['--file', 'ages.js', '--test', SLOW_ON_MUTANT];
  const run = startUntilMutated(dir, args, file, original);
  await run.mutated;
  run.child.kill('SIGKILL');
  await run.exited;
  try { process.kill(-Number(fs.readFileSync(path.join(dir, 'sh.pid'), 'utf8')), 'SIGKILL'); } catch (_) { /* gone */ }
  const backup = path.join(dir, '.ages.js.mutate-backup');
  const mutated = fs.readFileSync(file);
  assert.ok(!mutated.equals(original), 'the crash left a mutant in ages.js');
  assert.ok(fs.readFileSync(backup).equals(original), 'and the original in its backup');

  const refused = mutate(dir, args);
  assert.strictEqual(refused.code, 1);
  assert.match(refused.stderr, /^mutate: ages\.js has a leftover backup \.ages\.js\.mutate-backup from a run that did not finish .*Run the same command with --restore/);
  assert.ok(fs.readFileSync(file).equals(mutated), 'refusing changes nothing');
  assert.match(mutate(dir, [...args, '--list']).stderr, /warning: ages\.js has a leftover backup \(run with --restore\)/);

  const restored = mutate(dir, [...args, '--restore']);
  assert.strictEqual(restored.code, 0, restored.stderr);
  assert.match(restored.stderr, /ages\.js: restored from \.ages\.js\.mutate-backup/);
  assert.ok(fs.readFileSync(file).equals(original), 'ages.js is byte-identical after --restore');
  assert.ok(!fs.existsSync(backup));
});

test('a failing unmutated suite or build: exit 1 with the reason, nothing mutated', () => {
  const dir = copyFixture('js');
  const original = fs.readFileSync(path.join(dir, 'ages.js'));
  const t = mutate(dir, ['--file', 'ages.js', '--test', 'echo one test broke; exit 4']);
  assert.strictEqual(t.code, 1);
  assert.match(t.stderr, /the test command fails on the unmutated code \(exit 4\); mutants of a failing suite mean nothing/);
  assert.match(t.stderr, /one test broke/);
  const b = mutate(dir, ['--file', 'ages.js', '--build', 'exit 2', '--test', TEST]);
  assert.strictEqual(b.code, 1);
  assert.match(b.stderr, /the build command fails on the unmutated code \(exit 2\)/);
  assert.ok(fs.readFileSync(path.join(dir, 'ages.js')).equals(original));
  assert.deepStrictEqual(fs.readdirSync(dir).sort(), ['ages.js', 'check-ages.js']);
});

test('a file changed by something else during the run: stop (exit 1) and leave that change alone', () => {
  const dir = copyFixture('js');
  fs.copyFileSync(path.join(dir, 'ages.js'), path.join(dir, 'ages.orig'));
  const original = fs.readFileSync(path.join(dir, 'ages.js'));
  // While a mutant of ages.js runs, the test command edits check-ages.js, the next file to mutate.
  const r = mutate(dir, ['--file', 'ages.js:6', '--file', 'check-ages.js:8', '--test',
    `cmp -s ages.js ages.orig || echo '// edited' >> check-ages.js; ${TEST}`]);
  assert.strictEqual(r.code, 1, r.stderr);
  assert.match(r.stderr, /check-ages\.js was changed by something else while mutants were running \(it held no mutant then\); stopped, and left it as it is now/);
  assert.match(fs.readFileSync(path.join(dir, 'check-ages.js'), 'utf8'), /\/\/ edited\n$/, 'the edit is kept');
  assert.ok(fs.readFileSync(path.join(dir, 'ages.js')).equals(original), 'ages.js restored');
  assert.ok(!fs.existsSync(path.join(dir, '.ages.js.mutate-backup')));
  assert.ok(!fs.existsSync(path.join(dir, '.check-ages.js.mutate-backup')), 'no stale backup that --restore would put over the edit');
});
