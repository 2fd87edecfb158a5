'use strict';
// The --jsonl journal: one JSON line per mutant run, appended as soon as it is known, so that an
// interrupted run can go on with --resume. A last line cut short by a crash is ignored.

const fs = require('fs');

const FIELDS = ['id', 'file', 'line', 'column', 'operator', 'original', 'replacement', 'before', 'after'];

function read(file) {
  const done = new Map();
  if (!fs.existsSync(file)) return { done, warnings: [] };
  const warnings = [];
  fs.readFileSync(file, 'utf8').split('\n').forEach((line, k) => {
    if (!line.trim()) return;
    try {
      const r = JSON.parse(line);
      if (typeof r.id === 'string' && typeof r.verdict === 'string') done.set(r.id, r);
      else warnings.push(`${file}:${k + 1}: not a mutant record; ignored`);
    } catch (_) {
      warnings.push(`${file}:${k + 1}: not JSON (cut short by a crash?); ignored`);
    }
  });
  return { done, warnings };
}

function append(file, mutant, verdict, seconds) {
  const r = {};
  for (const f of FIELDS) r[f] = mutant[f];
  r.verdict = verdict;
  r.seconds = Math.round(seconds * 10) / 10;
  // After a line cut short by a crash, start on a line of its own.
  let sep = '';
  if (fs.existsSync(file) && fs.statSync(file).size > 0) {
    const fd = fs.openSync(file, 'r');
    const last = Buffer.alloc(1);
    fs.readSync(fd, last, 0, 1, fs.statSync(file).size - 1);
    fs.closeSync(fd);
    if (last[0] !== 0x0a) sep = '\n';
  }
  fs.appendFileSync(file, sep + JSON.stringify(r) + '\n');
  return r;
}

module.exports = { read, append };
