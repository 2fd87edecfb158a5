'use strict';
// scripts/mutate: checks the unmutated code, then runs each mutant (apply, build, test, restore)
// and prints the report. The parts: options.js (command line), mutants.js (what to change),
// backup.js (nothing lost), shell.js (the user's commands), journal.js (--jsonl), report.js.

const fs = require('fs');
const path = require('path');
const { parse, USAGE, UsageError } = require('./options');
const { languageOf } = require('./scanner');
const { fileMutants, apply, sample } = require('./mutants');
const { Guard, backupPath, leftovers, restoreLeftovers } = require('./backup');
const shell = require('./shell');
const journal = require('./journal');
const { Progress, summary, listing, duration } = require('./report');

const say = (s) => process.stderr.write(`mutate: ${s}\n`);

// The same file named twice: one entry, its ranges joined (a file named without a range: every line).
function filesOf(options) {
  const byPath = new Map();
  for (const f of options.files) {
    const p = path.normalize(f.path);
    if (!byPath.has(p)) byPath.set(p, { path: p, lang: languageOf(p), text: fs.readFileSync(p, 'utf8'), ranges: [] });
    const e = byPath.get(p);
    if (e.ranges !== null) e.ranges = f.range ? [...e.ranges, f.range] : null;
  }
  return [...byPath.values()];
}

function tail(output, lines = 20) { return output.trimEnd().split('\n').slice(-lines).join('\n'); }

async function baseline(options) {
  if (options.build) {
    say(`building the unmutated code: ${options.build}`);
    const b = await shell.run(options.build);
    if (b.code !== 0) return `the build command fails on the unmutated code (exit ${b.code === null ? b.signal : b.code}): ${options.build}\n${tail(b.output)}`;
  }
  say(`testing the unmutated code: ${options.test}`);
  const t = await shell.run(options.test);
  if (t.code !== 0) return `the test command fails on the unmutated code (exit ${t.code === null ? t.signal : t.code}); mutants of a failing suite mean nothing. Fix the tests first: ${options.test}\n${tail(t.output)}`;
  return t.seconds;
}

async function runMutant(m, file, guard, options, timeoutMs) {
  guard.write(m.file, apply(file.text, m));
  try {
    if (options.build) {
      const b = await shell.run(options.build);
      if (b.code !== 0) return 'no-compile';
    }
    const t = await shell.run(options.test, { timeoutMs });
    if (t.timedOut) return 'timeout';
    return t.code === 0 ? 'survived' : 'killed';
  } finally {
    guard.restore(m.file);
  }
}

async function main(argv) {
  let options;
  try {
    options = parse(argv);
  } catch (err) {
    if (!(err instanceof UsageError)) throw err;
    say(err.message);
    return 2;
  }
  if (options.help) { process.stdout.write(USAGE + '\n'); return 0; }
  const files = filesOf(options);
  const paths = files.map((f) => f.path);

  if (options.restore) {
    try {
      for (const line of restoreLeftovers(paths)) say(line);
      return 0;
    } catch (err) { say(err.message); return 1; }
  }
  const left = leftovers(paths);
  if (left.length && options.list) say(`warning: ${left[0]} has a leftover backup (run with --restore): it may hold a mutant, and so may this list`);
  if (left.length && !options.list) {
    say(`${left[0]} has a leftover backup ${backupPath(left[0])} from a run that did not finish (the file may still hold a mutant). Run the same command with --restore to put it back, then start again`);
    return 1;
  }

  let mutants = files.flatMap((f) => fileMutants(f));
  if (options.sample !== null) mutants = sample(mutants, options.sample, options.seed);
  if (options.list) { process.stdout.write(listing(mutants)); return 0; }

  const results = [];
  let todo = mutants;
  if (options.jsonl && options.resume) {
    const { done, warnings } = journal.read(options.jsonl);
    warnings.forEach(say);
    todo = mutants.filter((m) => !done.has(m.id));
    say(`${mutants.length - todo.length} of ${mutants.length} mutants already in ${options.jsonl}; running the other ${todo.length}`);
    for (const m of mutants) if (done.has(m.id)) results.push({ mutant: m, verdict: done.get(m.id).verdict });
  }

  let guard = null;
  const onSignal = (signal) => {
    shell.stopAll();
    const lines = guard ? guard.disarm() : [];
    say(`stopped by ${signal}${lines.length ? `; ${lines.join(', ')}` : ''}`);
    process.exit(signal === 'SIGINT' ? 130 : 143);
  };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);

  if (todo.length) {
    const base = await baseline(options);
    if (typeof base === 'string') { say(base); return 1; }
    const timeoutS = options.timeout || Math.max(10, Math.ceil(4 * base));
    say(`the unmutated tests pass (${base.toFixed(1)} s); ${todo.length} mutant${todo.length === 1 ? '' : 's'} to run, test timeout ${timeoutS} s`);
    guard = new Guard(paths);
    guard.arm();
    const byPath = new Map(files.map((f) => [f.path, f]));
    const progress = new Progress(todo.length);
    try {
      for (const m of todo) {
        const t0 = Date.now();
        const verdict = await runMutant(m, byPath.get(m.file), guard, options, timeoutS * 1000);
        const seconds = (Date.now() - t0) / 1000;
        if (options.jsonl) journal.append(options.jsonl, m, verdict, seconds);
        results.push({ mutant: m, verdict });
        progress.line(m, verdict, seconds);
      }
    } catch (err) {
      say(err.message);  // the files are put back by the finally below, before the return
      return 1;
    } finally {
      guard.disarm();
    }
    say(`done in ${duration(progress.seconds)}; every file is as it was`);
    if (options.build) {
      say('rebuilding the unmutated code');
      const b = await shell.run(options.build);
      if (b.code !== 0) say(`warning: the build of the unmutated code now fails (exit ${b.code}); the sources are as they were`);
    }
  }
  const order = new Map(mutants.map((m, k) => [m.id, k]));
  results.sort((a, b) => order.get(a.mutant.id) - order.get(b.mutant.id));
  const { text, total } = summary(results);
  process.stdout.write(text);
  return options.failOnSurvivor && total.survived > 0 ? 3 : 0;
}

module.exports = { main };
