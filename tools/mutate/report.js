'use strict';
// What the user reads: one progress line per mutant on stderr (n/N, file:line, verdict, ETA) and
// at the end, on stdout, a table per file and every survivor as "file:line: before → after".

const VERDICTS = ['killed', 'survived', 'timeout', 'no-compile'];
const SHOWN = { killed: 'killed', survived: 'SURVIVED', timeout: 'timeout (killed)', 'no-compile': 'does not compile (not counted)' };

function duration(seconds) {
  const s = Math.round(seconds);
  if (s < 60) return `${s} s`;
  const m = Math.floor(s / 60);
  return m < 60 ? `${m} min ${s - 60 * m} s` : `${Math.floor(m / 60)} h ${m % 60} min`;
}

class Progress {
  constructor(total, stream = process.stderr) { this.total = total; this.done = 0; this.seconds = 0; this.stream = stream; }
  line(m, verdict, seconds) {
    this.done++;
    this.seconds += seconds;
    const left = this.total - this.done;
    const eta = left > 0 ? `, ETA ${duration((this.seconds / this.done) * left)}` : '';
    this.stream.write(`[${this.done}/${this.total}] ${m.file}:${m.line}: ${m.operator} ${JSON.stringify(m.original)} → ${JSON.stringify(m.replacement)}: ${SHOWN[verdict]} (${seconds.toFixed(1)} s${eta})\n`);
  }
}

function pad(cells, widths) { return cells.map((c, k) => (k === 0 ? String(c).padEnd(widths[k]) : String(c).padStart(widths[k]))).join('  '); }

// results: [{ mutant, verdict }] in file order. Returns the report's text.
function summary(results) {
  const files = new Map();
  for (const r of results) {
    if (!files.has(r.mutant.file)) files.set(r.mutant.file, Object.fromEntries([['mutants', 0], ...VERDICTS.map((v) => [v, 0])]));
    const f = files.get(r.mutant.file);
    f.mutants++;
    f[r.verdict]++;
  }
  const total = Object.fromEntries([['mutants', 0], ...VERDICTS.map((v) => [v, 0])]);
  for (const f of files.values()) for (const k of Object.keys(total)) total[k] += f[k];
  const score = (f) => {
    const counted = f.killed + f.timeout + f.survived;
    return counted ? `${Math.round((100 * (f.killed + f.timeout)) / counted)} %` : '-';
  };
  const head = ['file', 'mutants', 'killed', 'survived', 'timeout', 'no-compile', 'killed+timeout of counted'];
  const rows = [...files].map(([name, f]) => [name, f.mutants, f.killed, f.survived, f.timeout, f['no-compile'], score(f)]);
  if (files.size > 1) rows.push(['total', total.mutants, total.killed, total.survived, total.timeout, total['no-compile'], score(total)]);
  const widths = head.map((h, k) => Math.max(h.length, ...rows.map((r) => String(r[k]).length)));
  const out = [pad(head, widths), ...rows.map((r) => pad(r, widths))];
  const survivors = results.filter((r) => r.verdict === 'survived');
  out.push('');
  if (survivors.length === 0) out.push('No mutant survived.');
  else {
    out.push(`Survivors (${survivors.length}): no test noticed these changes`);
    for (const { mutant: m } of survivors) out.push(`${m.file}:${m.line}: ${m.before} → ${m.after}`);
  }
  return { text: out.join('\n') + '\n', total };
}

function listing(mutants) {
  const lines = mutants.map((m) => `${m.file}:${m.line}:${m.column}: ${m.operator}: ${m.before} → ${m.after}`);
  lines.push(`${mutants.length} mutant${mutants.length === 1 ? '' : 's'}`);
  return lines.join('\n') + '\n';
}

module.exports = { Progress, summary, listing, duration };
