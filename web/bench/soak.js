#!/usr/bin/env node
// Soak benchmark of the bridge (docs/reliability.md): the virtual board streams RAW lines at 1 kHz
// through the bridge to several pages in headless Chromium (the latency probe page, which only
// receives) and to clients that never read (paused sockets, like a frozen tab; when the bridge drops
// one for not reading, another takes its place). Prints, per reading page, the lines lost between
// the bridge and the page (lines the bridge sent — as received by a WebSocket client in this
// process — in the board-time span the page covers, minus the lines the page got; must be 0), the
// gaps in the board's sample times (lines lost before the bridge too: a CPU-starved virtual board
// or serial link), the delay percentiles, and the bridge's memory (RSS) at the start, the end and
// its largest, sampled through the run (and its JavaScript heap in use, from its status line). Not
// part of the tests.
//
// Delay: arrival in the page − board sample time, above the run's fastest line (the minimum-offset
// clock mapping of bench/latency.js): a lower bound of the true delay.

import { existsSync, readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../test/helpers/server-process.js';
import { launchBrowser } from '../test/helpers/browser.js';
import { connectClient, parseBridgeStatus } from '../test/helpers/ws-client.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));
const USAGE = `Usage: node web/bench/soak.js [options]
  --minutes M        measured minutes (default 10)
  --pages N          reading pages in headless Chromium (default 2; 0: the bridge's memory alone)
  --never-reading N  clients that never read (default 1; replaced when the bridge drops one)
  --warmup S         seconds before measuring (default 5)
  --every S          seconds between progress lines and memory samples (default 30)
  --sim-bin PATH     virtual board executable (default build/vrduino-sim)
  --help`;

function parseArgs(argv) {
  const o = { minutes: 10, pages: 2, neverReading: 1, warmup: 5, every: 30, simBin: path.join(REPO, 'build', 'vrduino-sim') };
  const num = (name, v, min = 0) => {
    const x = Number(v);
    if (!Number.isFinite(x) || x < min) throw new Error(`${name} needs a number ≥ ${min}, not '${v ?? ''}'`);
    return x;
  };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--help' || a === '-h') { console.log(USAGE); process.exit(0); }
    else if (a === '--minutes') o.minutes = num(a, argv[++i], 0.05);
    else if (a === '--pages') o.pages = num(a, argv[++i], 0);
    else if (a === '--never-reading') o.neverReading = num(a, argv[++i], 0);
    else if (a === '--warmup') o.warmup = num(a, argv[++i], 0);
    else if (a === '--every') o.every = num(a, argv[++i], 1);
    else if (a === '--sim-bin') o.simBin = path.resolve(argv[++i] ?? '');
    else throw new Error(`unknown option '${a}'`);
  }
  if (!existsSync(o.simBin)) throw new Error(`virtual board not found: ${o.simBin} (cmake --build build --target vrduino-sim -j2)`);
  return o;
}

const percentile = (sorted, p) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1))];

/** Per reading page: board times and arrivals drained from the page, gaps counted as they come. */
class PageRecord {
  constructor(name) {
    this.name = name;
    this.offsets = [];  // arrival ms − unwrapped board time ms, per line
    this.lines = 0;
    this.lost = 0;
    this.lastUs = null;
    this.wraps = 0;
    this.firstUs = null;
  }

  add(boardUs, arrivalMs) {
    for (let i = 0; i < boardUs.length; i++) {
      const t = boardUs[i];
      if (this.lastUs !== null) {
        if (t < this.lastUs && this.lastUs - t > 2 ** 31) this.wraps += 1;
        const dt = (t - this.lastUs + 2 ** 32) % 2 ** 32;
        if (dt > 1500) this.lost += Math.round(dt / 1000) - 1; // 1 kHz: one missing sample per ms
      }
      if (this.firstUs === null) this.firstUs = t;
      this.lastUs = t;
      this.offsets.push(arrivalMs[i] - (this.wraps * 2 ** 32 + t) / 1000);
      this.lines += 1;
    }
  }

  delays() {
    const min = this.offsets.reduce((a, b) => Math.min(a, b), Infinity);
    return Float64Array.from(this.offsets, (x) => x - min).sort();
  }
}

async function main() {
  let o;
  try { o = parseArgs(process.argv.slice(2)); } catch (e) { console.error(`soak.js: ${e.message}\n\n${USAGE}`); process.exit(2); }
  const server = await startServer(['--sim', '--sim-bin', o.simBin, '--mode', '6']);
  const browser = await launchBrowser({ width: 640, height: 360 });
  const pages = [];
  const records = [];
  const stalled = [];
  let stalledOpened = 0;
  let droppedSeen = 0;
  const openStalled = async () => {
    const c = await connectClient(server.wsUrl);
    c.socket._socket.pause(); // never reads: its backlog grows until the bridge drops it
    stalledOpened += 1;
    stalled.push(c);
  };
  // A paused socket does not see its own close: the bridge's count of clients dropped for not
  // reading tells; the oldest never-reading client is the one that fell behind first.
  const replaceDropped = async (s) => {
    while ((s.slow_disconnects ?? 0) > droppedSeen && stalled.length > 0) {
      droppedSeen += 1;
      stalled.shift().socket.terminate();
      await openStalled();
    }
  };
  const tap = await connectClient(server.wsUrl); // every line the bridge sends, and its status lines
  const tapUs = [];
  let lastStatus = {};
  const drainTap = () => {
    for (const m of tap.messages.splice(0)) {
      if (m.startsWith('RAW ')) tapUs.push(Number(m.slice(4, m.indexOf(' ', 4))));
      else if (m.startsWith('# bridge: board=')) lastStatus = parseBridgeStatus(m);
    }
    tap.arrivals.length = 0;
  };
  try {
    for (let i = 0; i < o.pages; i++) {
      const page = await browser.newPage();
      await page.goto(`${server.base}/probe.html?probe=400000&mode=none`);
      pages.push(page);
      records.push(new PageRecord(`page ${i + 1}`));
    }
    for (let i = 0; i < o.neverReading; i++) await openStalled();
    const drain = () => Promise.all(pages.map((page) => page.evaluate(() => {
      const p = window.vrduinoProbe.connection.probe;
      return { boardUs: p.boardUs.splice(0), arrivalMs: p.arrivalMs.splice(0) };
    })));
    await new Promise((r) => setTimeout(r, o.warmup * 1000));
    await drain(); // the warm-up is not measured
    drainTap();
    const rssStart = server.rssKb();
    const heapStart = lastStatus.heap_kb;
    const rssSamples = [rssStart];
    const heapSamples = [heapStart];
    const t0 = Date.now();
    const endMs = t0 + o.minutes * 60000;
    process.stderr.write(`soak: ${o.minutes} min, ${o.pages} reading pages, ${o.neverReading} never-reading clients; bridge RSS ${rssStart} kB at start\n`);
    while (Date.now() < endMs) {
      await new Promise((r) => setTimeout(r, Math.min(o.every * 1000, endMs - Date.now())));
      const got = await drain();
      got.forEach((g, i) => records[i].add(g.boardUs, g.arrivalMs));
      drainTap();
      await replaceDropped(lastStatus);
      const rss = server.rssKb();
      rssSamples.push(rss);
      heapSamples.push(lastStatus.heap_kb);
      process.stderr.write(`  ${((Date.now() - t0) / 60000).toFixed(1)} min: RSS ${rss} kB, heap ${lastStatus.heap_kb} kB, lines in pages ${records.map((r) => r.lines).join('/')}\n`);
    }
    const rssEnd = server.rssKb();
    drainTap();
    const status = lastStatus;
    heapSamples.push(status.heap_kb);
    console.log(`\nsoak: ${o.minutes} min at 1 kHz RAW (virtual board), ${os.cpus().length} CPUs, load average ${os.loadavg().map((x) => x.toFixed(1)).join(' ')}, ${new Date().toISOString()}`);
    console.log(`bridge RSS: start ${rssStart} kB, end ${rssEnd} kB, largest ${Math.max(...rssSamples)} kB (sampled every ${o.every} s);`
      + ` JavaScript heap in use: start ${heapStart} kB, end ${status.heap_kb} kB, largest ${Math.max(...heapSamples)} kB`);
    console.log(`never-reading clients: ${stalledOpened} opened, ${status.slow_disconnects ?? '?'} dropped by the bridge for not reading, `
      + `${status.skipped ?? '?'} lines skipped for them, largest send backlog ${status.max_backlog ?? '?'} bytes`);
    console.log('page | lines | lines/s | lost bridge→page | board-time gaps (lost before the bridge too) | delay median ms | p99 | p99.9 | max');
    let lostTotal = 0;
    for (const r of records) {
      const d = r.delays();
      // The lines the bridge sent within the page's span (the board clock does not wrap in a soak: it starts at 0).
      const sent = tapUs.filter((t) => t >= r.firstUs && t <= r.lastUs).length;
      const lost = sent - r.lines;
      lostTotal += Math.abs(lost);
      console.log(`${r.name} | ${r.lines} | ${(r.lines / (o.minutes * 60)).toFixed(1)} | ${lost} | ${r.lost} | ${percentile(d, 0.5).toFixed(2)}`
        + ` | ${percentile(d, 0.99).toFixed(2)} | ${percentile(d, 0.999).toFixed(2)} | ${d.at(-1).toFixed(2)}`);
    }
    if (records.length === 0) console.log('(no pages)');
    process.exitCode = lostTotal === 0 ? 0 : 1;
    if (lostTotal > 0) console.log(`LOST ${lostTotal} lines in reading pages`);
  } finally {
    for (const c of stalled) c.socket.terminate();
    await tap.close();
    await browser.close();
    await server.stop();
    const sim = /vrduino-sim: (stopped.*)/.exec(server.stderr);
    if (sim) console.log(`virtual board: ${sim[1]}`);
  }
}

main().catch((e) => { console.error(`soak.js: ${e.stack ?? e}`); process.exit(1); });
