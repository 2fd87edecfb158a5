#!/usr/bin/env node
// Latency and throughput of the whole chain: board on a pty → bridge (web/server.js) → WebSocket →
// a page in headless Chromium. Not part of the tests. Prints, per line rate: lines per second that
// reached the page, lines lost, the delay from a sample's board time to its arrival in the page
// (median, 99th percentile, max), the same split into stages (board → bridge → a WebSocket client in
// this process; that client → the page's worker; the worker → the page's main thread, i.e. the
// frame that takes the line), the render page's frame rate and the age of the sample each frame
// shows, the drift of the delay over the run (a growing queue shows as a positive slope), WebSocket
// messages per second, the bridge's event-loop delay (bench/bridge-probe.js, preloaded into the
// bridge), and the CPU used by each process (bench/process-cpu.js) with the bridge's CPU per 1,000
// lines/s. CPU time is less sensitive to other load on the machine than the delays.
//
// Delay method: the page records, for every timestamped line (HEAD, or RAW at 1 kHz), the board
// time t (µs) and its arrival time (performance.timeOrigin + now, ms). The board's clock is mapped
// to the page's by the minimum offset: offset = min(arrival − t) over the run's lines, so the fastest
// line counts as 0 delay and every delay is measured above it (a lower bound of the true delay, too
// low by the fastest transit, ≈ 0.2–2 ms here). With the fake board, whose t is the wall clock, the
// absolute delay is printed as well. The later stages use the wall clock of both ends (same machine).
// A virtual board starved of CPU falls behind real time ("board s per wall s" < 1); its delays
// then grow for that reason alone.

import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startPtyPair } from '../test/helpers/pty-pair.js';
import { FakeBoard } from '../test/helpers/fake-board.js';
import { startServer } from '../test/helpers/server-process.js';
import { launchBrowser } from '../test/helpers/browser.js';
import { connectClient, parseBridgeStatus } from '../test/helpers/ws-client.js';
import { cpuByRole, coresUsed } from './process-cpu.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));
const USAGE = `Usage: node web/bench/latency.js [options]
  --duration S     measured seconds per line rate (default 10; the issue's queue check is 600)
  --warmup S       seconds before measuring (default 3)
  --rates LIST     line rates in Hz, comma-separated (default 100,1000)
  --board KIND     sim (build/vrduino-sim: 100 Hz = HEAD lines, 1000 Hz = RAW lines) or fake
                   (test/helpers/fake-board.js: HEAD lines at any rate, wall-clock t); default sim
                   when built, else fake
  --sim-bin PATH   virtual board executable (default build/vrduino-sim)
  --page NAME      render (default; the WebGL render page, antialiasing off), visualizer, or
                   probe (receives only: the transport delay without the rendering load)
  --help`;

function parseArgs(argv) {
  const o = { duration: 10, warmup: 3, rates: [100, 1000], board: null, simBin: path.join(REPO, 'build', 'vrduino-sim'), page: 'render' };
  const num = (name, v) => {
    const x = Number(v);
    if (!Number.isFinite(x) || x <= 0) throw new Error(`${name} needs a positive number, not '${v ?? ''}'`);
    return x;
  };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--help' || a === '-h') { console.log(USAGE); process.exit(0); }
    else if (a === '--duration') o.duration = num(a, argv[++i]);
    else if (a === '--warmup') o.warmup = num(a, argv[++i]);
    else if (a === '--rates') o.rates = (argv[++i] ?? '').split(',').map((r) => num(a, r));
    else if (a === '--board') { o.board = argv[++i]; if (!['sim', 'fake'].includes(o.board)) throw new Error('--board is sim or fake'); }
    else if (a === '--sim-bin') o.simBin = path.resolve(argv[++i] ?? '');
    else if (a === '--page') { o.page = argv[++i]; if (!['render', 'visualizer', 'probe'].includes(o.page)) throw new Error('--page is render, visualizer or probe'); }
    else throw new Error(`unknown option '${a}'`);
  }
  if (o.board === null) o.board = existsSync(o.simBin) ? 'sim' : 'fake';
  if (o.board === 'sim' && !existsSync(o.simBin)) throw new Error(`virtual board not found: ${o.simBin}`);
  return o;
}

// Delay of each line above the fastest one: arrival − board time − min(arrival − board time).
function delaysAboveMinimum(boardUs, arrivalMs) {
  const offsets = [];
  let wraps = 0;
  for (let i = 0; i < boardUs.length; i++) {
    if (i > 0 && boardUs[i] < boardUs[i - 1] && boardUs[i - 1] - boardUs[i] > 2 ** 31) wraps += 1;
    offsets.push(arrivalMs[i] - (wraps * 2 ** 32 + boardUs[i]) / 1000);
  }
  const min = offsets.reduce((a, b) => Math.min(a, b), Infinity);
  return offsets.map((x) => x - min);
}

const percentile = (sorted, p) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1))];
const median = (sorted) => percentile(sorted, 0.5);
function slope(xs, ys) {
  const n = xs.length;
  const mx = xs.reduce((a, b) => a + b, 0) / n;
  const my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0; let sxx = 0;
  for (let i = 0; i < n; i++) { sxy += (xs[i] - mx) * (ys[i] - my); sxx += (xs[i] - mx) ** 2; }
  return sxx > 0 ? sxy / sxx : 0;
}

function stats(values) {
  if (values.length === 0) return { median: undefined, p99: undefined, max: undefined };
  const s = [...values].sort((a, b) => a - b);
  return { median: median(s), p99: percentile(s, 0.99), max: s.at(-1) };
}

// The bridge's event-loop figures for the window [fromMs, toMs], from bench/bridge-probe.js lines.
function bridgeLoopFigures(stderr, fromMs, toMs) {
  const rows = [...stderr.matchAll(/bridge-probe: at=(\d+) eld_p50=([\d.]+) eld_p99=([\d.]+) eld_max=([\d.]+) elu=([\d.]+)/g)]
    .map((m) => m.slice(1).map(Number)).filter(([at]) => at > fromMs + 1000 && at <= toMs + 500);
  if (rows.length === 0) return {};
  const col = (i) => rows.map((r) => r[i]).sort((a, b) => a - b);
  return { eldP50: median(col(1)), eldP99: col(2).at(-1), eldMax: col(3).at(-1), elu: col(4).reduce((a, b) => a + b, 0) / rows.length };
}

const PROBE = fileURLToPath(new URL('./bridge-probe.js', import.meta.url));

async function measure(o, rateHz, browser, dir) {
  let pty = null; let board = null; let server;
  let mode;
  const nodeArgs = ['--import', PROBE];
  if (o.board === 'fake') {
    pty = await startPtyPair(dir, { boardName: `b${rateHz}`, hostName: `h${rateHz}` });
    board = new FakeBoard({ path: pty.boardPath, rateHz, mode: 7 });
    await board.open();
    board.start();
    server = await startServer(['--port', pty.hostPath], { nodeArgs });
    mode = '7';
  } else {
    if (rateHz !== 100 && rateHz !== 1000) throw new Error('with --board sim the rates are 100 (HEAD) and 1000 (RAW)');
    server = await startServer(['--sim', '--sim-bin', o.simBin], { nodeArgs });
    mode = rateHz === 100 ? '7' : '6';
  }
  const tap = await connectClient(server.wsUrl);
  const page = await browser.newPage();
  const capacity = Math.ceil(rateHz * (o.duration + o.warmup + 5));
  const query = `probe=${capacity}&mode=none`;
  const url = { render: `/render.html?${query}&ui=0&aa=0`, visualizer: `/visualizer.html?${query}`, probe: `/probe.html?${query}` }[o.page];
  await page.goto(server.base + url);
  tap.send(mode);
  await new Promise((r) => setTimeout(r, o.warmup * 1000));
  // Start of the measured window.
  await page.evaluate(() => {
    const c = (window.vrduinoRender ?? window.vrduinoVisualizer ?? window.vrduinoProbe).connection;
    c.probe.boardUs.length = 0; c.probe.arrivalMs.length = 0; c.probe.handledMs.length = 0;
    if (window.vrduinoRender) { window.vrduinoRender.appliedAgeMs.length = 0; window.vrduinoRender.frames = 0; }
  });
  const sentAtStart = board ? board.sent : 0;
  const tapStart = tap.messages.length;
  const framesAtStart = tap.frames;
  const windowStartMs = performance.timeOrigin + performance.now();
  const cpuStart = cpuByRole(server.child.pid);
  const loadStart = os.loadavg()[0];
  await new Promise((r) => setTimeout(r, o.duration * 1000));
  const cpuEnd = cpuByRole(server.child.pid);
  const windowEndMs = performance.timeOrigin + performance.now();
  const result = await page.evaluate(() => {
    const r = window.vrduinoRender;
    const c = (r ?? window.vrduinoVisualizer ?? window.vrduinoProbe).connection;
    return {
      boardUs: c.probe.boardUs.slice(), arrivalMs: c.probe.arrivalMs.slice(), handledMs: c.probe.handledMs.slice(), total: c.probe.total,
      applied: r ? r.appliedAgeMs.slice() : [], frames: r ? r.frames : 0,
    };
  });
  const sent = board ? board.sent - sentAtStart : null;
  const tapFrames = tap.frames - framesAtStart;
  // The same lines as seen by a plain WebSocket client in this process (bridge side of the browser).
  const tapBoardUs = [];
  const tapArrivalMs = [];
  const tapArrivalByT = new Map();
  for (let i = tapStart; i < tap.messages.length; i++) {
    const m = /^(?:HEAD|RAW) (\d+) /.exec(tap.messages[i]);
    if (m) { tapBoardUs.push(Number(m[1])); tapArrivalMs.push(tap.arrivals[i]); tapArrivalByT.set(Number(m[1]), tap.arrivals[i]); }
  }
  const tapLines = tapBoardUs.length;
  const lastStatus = [...tap.messages].reverse().map(parseBridgeStatus).find((s) => s && 'skipped' in s) ?? {};
  await page.close();
  await tap.close();
  await server.stop();
  if (board) await board.stop();
  if (pty) await pty.stop();
  const simSummary = /vrduino-sim: (stopped.*)/.exec(server.stderr);
  if (simSummary) process.stderr.write(`  virtual board: ${simSummary[1]}\n`);
  const lagWarnings = /cannot keep up with real time \((\d+) times/.exec([...server.stderr.matchAll(/cannot keep up with real time \(\d+ times/g)].at(-1)?.[0] ?? '');

  const tapDelays = delaysAboveMinimum(tapBoardUs, tapArrivalMs).sort((a, b) => a - b);
  const n = result.boardUs.length;
  if (n < 10) throw new Error(`only ${n} timestamped lines reached the page at ${rateHz} Hz`);
  // Unwrap the board's uint32 µs counter, then offset = arrival − board time for every line.
  const offsets = [];
  const times = [];
  let wraps = 0;
  for (let i = 0; i < n; i++) {
    if (i > 0 && result.boardUs[i] < result.boardUs[i - 1] && result.boardUs[i - 1] - result.boardUs[i] > 2 ** 31) wraps += 1;
    offsets.push(result.arrivalMs[i] - (wraps * 2 ** 32 + result.boardUs[i]) / 1000);
    times.push((result.arrivalMs[i] - result.arrivalMs[0]) / 1000);
  }
  const minOffset = offsets.reduce((a, b) => Math.min(a, b), Infinity);
  const delays = offsets.map((x) => x - minOffset);
  const sorted = [...delays].sort((a, b) => a - b);
  // Per stage: bridge → page = page arrival − arrival of the same line at the bench's client (same
  // wall clock); page → frame = when the page's main thread took the line − its arrival in the worker.
  const bridgeToPage = [];
  const bridgeToPageAtS = [];
  const pageToFrame = [];
  for (let i = 0; i < n; i++) {
    const tapAt = tapArrivalByT.get(result.boardUs[i]);
    if (tapAt !== undefined) { bridgeToPage.push(result.arrivalMs[i] - tapAt); bridgeToPageAtS.push(times[i]); }
    pageToFrame.push(result.handledMs[i] - result.arrivalMs[i]);
  }
  // Lines lost: gaps in the board time (nominal step 1/rate).
  const stepUs = 1e6 / rateHz;
  let missing = 0;
  for (let i = 1; i < n; i++) {
    const dt = (result.boardUs[i] - result.boardUs[i - 1] + 2 ** 32) % 2 ** 32;
    if (dt > 1.5 * stepUs) missing += Math.round(dt / stepUs) - 1;
  }
  const cores = coresUsed(cpuStart, cpuEnd, (windowEndMs - windowStartMs) / 1000);
  const out = {
    rateHz, lines: n, linesPerS: n / o.duration, missing, sent,
    median: median(sorted), p99: percentile(sorted, 0.99), max: sorted.at(-1),
    slopeMsPerMin: slope(times, delays) * 60,
    // On the wall clock alone: a queue between the bridge and the page grows this, a slow board clock does not.
    bridgeToPageSlopeMsPerMin: bridgeToPage.length > 1 ? slope(bridgeToPageAtS, bridgeToPage) * 60 : undefined,
    firstTenth: median(delays.slice(0, Math.ceil(n / 10)).sort((a, b) => a - b)),
    lastTenth: median(delays.slice(-Math.ceil(n / 10)).sort((a, b) => a - b)),
    skipped: lastStatus.skipped ?? 0,
    fps: result.frames / o.duration,
    tap: stats(tapDelays), bridgeToPage: stats(bridgeToPage), pageToFrame: stats(pageToFrame),
    linesPerMessage: tapFrames > 0 ? tapLines / tapFrames : undefined,
    messagesPerS: tapFrames / o.duration,
    boardSecondsPerSecond: n > 1 ? ((result.boardUs.at(-1) - result.boardUs[0] + 2 ** 32) % 2 ** 32) / 1000 / (result.arrivalMs.at(-1) - result.arrivalMs[0]) : 0,
    cores, loadStart, loadEnd: os.loadavg()[0], lagWarnings: lagWarnings ? Number(lagWarnings[1]) : 0,
    loop: bridgeLoopFigures(server.stderr, windowStartMs, windowEndMs),
  };
  out.bridgeCpuPer1000 = cores.bridge !== undefined && out.linesPerS > 0 ? cores.bridge / (out.linesPerS / 1000) : undefined;
  if (result.applied.length > 0) {
    const a = [...result.applied].sort((x, y) => x - y);
    out.appliedMedian = median(a);
    out.appliedP99 = percentile(a, 0.99);
  }
  if (o.board === 'fake') {
    // The fake board's t is the wall clock in µs mod 2³²: the absolute delay is measurable.
    const abs = result.boardUs.map((t, i) => (((Math.round(result.arrivalMs[i] * 1000) - t) % 2 ** 32) + 2 ** 32) % 2 ** 32 / 1000);
    const s = abs.sort((a, b) => a - b);
    out.absMedian = median(s);
    out.absP99 = percentile(s, 0.99);
  }
  return out;
}

async function main() {
  let o;
  try { o = parseArgs(process.argv.slice(2)); } catch (e) { console.error(`latency.js: ${e.message}\n\n${USAGE}`); process.exit(2); }
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-bench-'));
  const browser = await launchBrowser({ width: 960, height: 540 });
  const rows = [];
  try {
    for (const rate of o.rates) {
      process.stderr.write(`measuring ${rate} Hz for ${o.duration} s (board ${o.board}, page ${o.page}) ...\n`);
      rows.push(await measure(o, rate, browser, dir));
    }
  } finally {
    await browser.close();
    rmSync(dir, { recursive: true, force: true });
  }
  const f = (x, d = 2) => (x === undefined || x === null ? '-' : x.toFixed(d));
  const ms3 = (st) => `${f(st.median)} / ${f(st.p99)} / ${f(st.max)}`;
  console.log(`\nboard ${o.board}, page ${o.page}, ${o.duration} s per rate, ${os.cpus().length} CPUs, ${new Date().toISOString()}`);
  for (const r of rows) {
    console.log(`\n== ${r.rateHz} Hz (${o.board === 'sim' ? (r.rateHz === 100 ? 'HEAD' : 'RAW') : 'HEAD'}) → ${o.page} page; load average ${f(r.loadStart)} → ${f(r.loadEnd)}`);
    console.log(`lines/s in page ${f(r.linesPerS, 1)}, lost ${r.missing}, skipped by the bridge ${r.skipped}; board s per wall s ${f(r.boardSecondsPerSecond, 3)}`
      + (r.lagWarnings ? ` (board fell behind real time ${r.lagWarnings}×)` : ''));
    console.log(`sample → page (worker arrival), ms above the fastest line: median ${f(r.median)}, p99 ${f(r.p99)}, max ${f(r.max)}`
      + (r.absMedian !== undefined ? `; absolute median ${f(r.absMedian)}, p99 ${f(r.absP99)}` : ''));
    console.log(`  stage board → bridge → bench client (above the fastest): median / p99 / max ${ms3(r.tap)}`);
    console.log(`  stage bridge → page worker (bench client arrival → page arrival):  ${ms3(r.bridgeToPage)}`);
    console.log(`  stage page worker → main thread (frame):                           ${ms3(r.pageToFrame)}`);
    if (r.appliedMedian !== undefined) console.log(`  shown sample's age per frame: median ${f(r.appliedMedian)}, p99 ${f(r.appliedP99)} ms; ${f(r.fps, 1)} frames/s`);
    console.log(`queue: drift ${f(r.slopeMsPerMin, 3)} ms/min, median first → last 10 %: ${f(r.firstTenth)} → ${f(r.lastTenth)}`
      + `; bridge → page stage alone (wall clock): drift ${f(r.bridgeToPageSlopeMsPerMin, 3)} ms/min`);
    console.log(`WebSocket messages/s ${f(r.messagesPerS, 1)} (${f(r.linesPerMessage, 2)} timestamped lines per message)`);
    const l = r.loop;
    console.log(`bridge event loop: delay median ${f(l.eldP50)} ms, worst per-second p99 ${f(l.eldP99)} ms, max ${f(l.eldMax)} ms; utilisation ${f(l.elu, 3)}`);
    console.log(`CPU (cores used): ${Object.entries(r.cores).filter(([, v]) => v > 0.0005).sort((a, b) => b[1] - a[1]).map(([k, v]) => `${k} ${f(v, 3)}`).join(', ')}`);
    console.log(`bridge CPU per 1,000 lines/s: ${f(r.bridgeCpuPer1000, 3)} cores`);
  }
}

main().catch((e) => { console.error(`latency.js: ${e.stack ?? e}`); process.exit(1); });
