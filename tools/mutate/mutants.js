'use strict';
// All mutants of the files the user named: scans each file, runs every operator, drops what
// lies outside the asked line ranges or in an import statement, and gives each mutant its stable
// id (file, line, column, operator, replacement) and the line as it reads before and after.

const { scan, lineStarts, locate } = require('./scanner');
const { tokenMutants } = require('./operators');
const { statementMutants, importRanges } = require('./statements');

function collapse(s) { return s.replace(/\s+/g, ' ').trim(); }

// file: { path, lang, text, ranges: [[first, last], ...] or null (every line) }
function fileMutants(file) {
  const { text, lang } = file;
  const tokens = scan(text, lang);
  const skip = lang === 'js' ? importRanges(tokens) : [];
  const starts = lineStarts(text);
  const found = [...tokenMutants(tokens, text, lang), ...statementMutants(tokens, text, lang)]
    .filter((m) => !skip.some(([a, b]) => m.start >= a && m.start < b));
  const out = [];
  const seen = new Set();
  for (const m of found) {
    const { line, column } = locate(starts, m.start);
    if (file.ranges && !file.ranges.some(([a, b]) => line >= a && line <= b)) continue;
    const id = `${file.path}:${line}:${column}:${m.operator}:${m.replacement}`;
    if (seen.has(id)) continue;
    seen.add(id);
    const lineStart = starts[line - 1];
    const endLine = locate(starts, Math.max(m.start, m.end - 1)).line;
    const lineEnd = endLine < starts.length ? starts[endLine] - 1 : text.length;
    const before = text.slice(lineStart, lineEnd);
    const after = before.slice(0, m.start - lineStart) + m.replacement + before.slice(m.end - lineStart);
    out.push({
      id, file: file.path, line, column, operator: m.operator, start: m.start, end: m.end,
      original: text.slice(m.start, m.end), replacement: m.replacement,
      before: collapse(before), after: collapse(after) || '(line deleted)',
    });
  }
  out.sort((a, b) => a.start - b.start || a.end - b.end || (a.id < b.id ? -1 : 1));
  return out;
}

function apply(text, m) { return text.slice(0, m.start) + m.replacement + text.slice(m.end); }

// A seeded choice of n mutants (mulberry32), kept in file order: the same seed gives the same set.
function sample(mutants, n, seed) {
  if (n >= mutants.length) return mutants.slice();
  let s = seed >>> 0;
  const random = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const index = mutants.map((_, k) => k);
  for (let k = 0; k < n; k++) {
    const j = k + Math.floor(random() * (index.length - k));
    [index[k], index[j]] = [index[j], index[k]];
  }
  return index.slice(0, n).sort((a, b) => a - b).map((k) => mutants[k]);
}

module.exports = { fileMutants, apply, sample };
