// Preloaded into the bridge by the latency benchmark (`node --import ./bench/bridge-probe.js
// server.js ...`), never by the bridge itself: once a second it prints the bridge's event-loop delay
// (the time a ready callback waits for the loop: median, 99th percentile, max, ms) and its
// event-loop utilisation to stderr, as
//   bridge-probe: at=EPOCH_MS eld_p50=MS eld_p99=MS eld_max=MS elu=FRACTION
// which the benchmark reads back for its measured window. (The histogram samples every 10 ms, so
// the probe itself costs the bridge little.)

import { monitorEventLoopDelay, performance } from 'node:perf_hooks';

const RESOLUTION_MS = 10;
const histogram = monitorEventLoopDelay({ resolution: RESOLUTION_MS });
histogram.enable();
let lastElu = performance.eventLoopUtilization();

const timer = setInterval(() => {
  const elu = performance.eventLoopUtilization(lastElu);
  lastElu = performance.eventLoopUtilization();
  // The histogram holds whole timer intervals; the delay is what exceeds the resolution.
  const ms = (ns) => Math.max(0, ns / 1e6 - RESOLUTION_MS).toFixed(3);
  process.stderr.write(`bridge-probe: at=${Math.round(performance.timeOrigin + performance.now())}`
    + ` eld_p50=${ms(histogram.percentile(50))} eld_p99=${ms(histogram.percentile(99))} eld_max=${ms(histogram.max)}`
    + ` elu=${elu.utilization.toFixed(4)}\n`);
  histogram.reset();
}, 1000);
timer.unref();
