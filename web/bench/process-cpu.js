// CPU time of the processes a benchmark started, read from Linux's /proc: every descendant of this
// process, grouped by role (the bridge, the virtual board it started, the browser's processes by
// Chromium's --type), plus this process itself. Figures are user + system CPU seconds; sample at
// the start and end of a window and divide the difference by the window's length for "cores used".

import { readFileSync, readdirSync } from 'node:fs';

const TICKS_PER_S = 100; // USER_HZ on Linux

function readStat(pid) {
  try {
    const text = readFileSync(`/proc/${pid}/stat`, 'latin1');
    const fields = text.slice(text.lastIndexOf(')') + 2).split(' '); // after "pid (comm) "
    return { ppid: Number(fields[1]), cpuS: (Number(fields[11]) + Number(fields[12])) / TICKS_PER_S };
  } catch {
    return null; // gone
  }
}

function readCmdline(pid) {
  // Chromium rewrites its children's command lines into one space-separated string.
  try { return readFileSync(`/proc/${pid}/cmdline`, 'latin1').split(/[\0 ]/); } catch { return []; }
}

/** CPU seconds so far per role among this process's descendants; bridgePid names the bridge. */
export function cpuByRole(bridgePid) {
  const stats = new Map();
  for (const name of readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    const s = readStat(Number(name));
    if (s) stats.set(Number(name), s);
  }
  const roleOf = new Map();
  const role = (pid) => {
    if (roleOf.has(pid)) return roleOf.get(pid);
    let r = null;
    if (pid === process.pid) r = 'bench';
    else if (pid === bridgePid) r = 'bridge';
    else {
      const s = stats.get(pid);
      const parent = s && s.ppid > 1 ? role(s.ppid) : null;
      if (parent === 'bridge' || parent === 'board') r = 'board';
      else if (parent === 'bench' || (parent && parent.startsWith('chromium'))) {
        const cmd = readCmdline(pid);
        const type = cmd.find((a) => a.startsWith('--type='));
        if (parent === 'bench' && !/chrom/.test(cmd[0] ?? '')) r = 'other';
        else r = type ? `chromium ${type.slice(7)}` : 'chromium main';
      }
    }
    roleOf.set(pid, r);
    return r;
  };
  const out = {};
  for (const [pid, s] of stats) {
    const r = role(pid);
    if (r && r !== 'bench') out[r] = (out[r] ?? 0) + s.cpuS;
  }
  const own = process.cpuUsage();
  out.bench = (own.user + own.system) / 1e6;
  return out;
}

/** Cores used per role between two cpuByRole() samples taken seconds apart. */
export function coresUsed(before, after, seconds) {
  const out = {};
  for (const k of Object.keys(after)) out[k] = ((after[k] ?? 0) - (before[k] ?? 0)) / seconds;
  return out;
}
