#!/usr/bin/env node
// VRduino bridge: serial port (a Teensy, a given device, or the virtual board) ↔ WebSocket, and the
// pages over HTTP on the same port. See `node web/server.js --help` and web/README.md.

import './lib/dependency-check.js'; // first: without `npm install`, says what to run and exits
import { parseOptions, UsageError, USAGE } from './lib/options.js';
import { createStaticServer } from './lib/static-server.js';
import { Recorder } from './lib/recorder.js';
import { SimLauncher } from './lib/sim-launcher.js';
import { attachTerminal } from './lib/terminal.js';
import { Bridge } from './lib/bridge.js';
import { findTeensy } from './lib/port-finder.js';

// These use npm packages, so they are loaded after the dependency check.
const { SerialLink } = await import('./lib/serial-link.js');
const { WsHub } = await import('./lib/ws-hub.js');

const log = (text) => { if (process.stderr.writable) process.stderr.write(`bridge: ${text}\n`); };
// A closed terminal or pipe (e.g. `| head`) must not take the bridge down: stop writing to it.
process.stderr.on('error', () => {});

async function main() {
  let options;
  try {
    options = parseOptions(process.argv.slice(2));
  } catch (err) {
    if (!(err instanceof UsageError)) throw err;
    process.stderr.write(`server.js: ${err.message}\n\n${USAGE}\n`);
    process.exit(2);
  }
  if (options.help) {
    process.stdout.write(`${USAGE}\n`);
    return;
  }

  let stdoutOpen = true;
  process.stdout.on('error', () => { stdoutOpen = false; });

  let sim = null;
  let portPath = options.port;
  if (options.auto) {
    const teensy = await findTeensy();
    if (teensy) {
      log(`found a Teensy at ${teensy}; using it (--sim forces the virtual board)`);
      portPath = teensy;
    } else {
      log('no Teensy (USB 16c0:0483) plugged in: starting the virtual board (--port PATH picks a serial device)');
      options.sim = true;
    }
  }
  if (options.sim) {
    // Whatever ends this process, the virtual board goes with it.
    process.on('exit', () => { if (sim) sim.stop({ now: true }); });
    sim = new SimLauncher({ bin: options.simBin, args: options.simArgs });
    let partial = '';
    sim.on('stderr', (text) => {
      const lines = (partial + text).split('\n');
      partial = lines.pop();
      for (const line of lines) process.stderr.write(line.startsWith('vrduino-sim') ? `${line}\n` : `vrduino-sim: ${line}\n`);
    });
    try {
      portPath = await sim.start();
    } catch (err) {
      log(err.message);
      process.exit(1);
    }
    log(`virtual board started: ${options.simBin} --pty ${portPath}`);
  }

  const http = createStaticServer();
  const hub = new WsHub({ server: http });
  const link = new SerialLink({ path: portPath, pollMs: options.pollMs, maxLineBytes: options.maxLine });
  link.on('debug', (text) => { if (process.env.VRDUINO_DEBUG) log(text); });
  let recorder = null;
  if (options.record) {
    try {
      recorder = new Recorder(options.record, { source: portPath ?? 'Teensy' });
    } catch (err) {
      log(`cannot write ${options.record}: ${err.message}`);
      process.exit(1);
    }
    recorder.out.on('error', (err) => { log(`recording failed: ${err.message}`); });
    log(`recording the RAW stream to ${options.record}`);
  }
  const bridge = new Bridge({
    link, hub, recorder, log, printing: !options.quiet, startMode: options.mode,
    print: (line) => { if (stdoutOpen) process.stdout.write(`${line}\n`); },
  });

  let quitting = false;
  const quit = async (code = 0) => {
    if (quitting) return;
    quitting = true;
    log(bridge.statsText());
    bridge.log = () => {};
    detach();
    bridge.stop();
    if (sim) sim.stop();
    await link.stop();
    await hub.close();
    http.close();
    if (recorder) {
      await recorder.close();
      log(`recording: ${recorder.rows} samples written to ${options.record}`);
    }
    process.exit(code);
  };
  const detach = attachTerminal({
    onCommand: (byte) => bridge.command(byte),
    onToggleDisplay: () => bridge.toggleDisplay(),
    onStats: () => log(bridge.statsText()),
    onQuit: () => quit(0),
    onHint: (ch) => log(`key ${JSON.stringify(ch)} does nothing; keys: 0-7 r b ? (board), d s q (bridge)`),
  });
  process.on('SIGINT', () => quit(0));
  process.on('SIGTERM', () => quit(0));
  if (sim) {
    sim.on('exit', (code, signal) => {
      if (quitting) return;
      log(`the virtual board ended (exit code ${code}, signal ${signal}); stopping`);
      quit(1);
    });
  }

  http.on('error', (err) => {
    log(`cannot listen on ${options.host}:${options.httpPort}: ${err.message}`);
    quit(1);
  });
  http.listen(options.httpPort, options.host, () => {
    const { port } = http.address();
    const host = options.host.includes(':') ? `[${options.host}]` : options.host;
    const base = `http://${host === '0.0.0.0' ? '127.0.0.1' : host}:${port}`;
    log(`serving on ${base}/`);
    if (stdoutOpen) process.stdout.write(`VRduino pages:\n  visualizer: ${base}/visualizer.html\n  render:     ${base}/render.html\n`
      + `  WebSocket:  ws://${base.slice(7)}/ws\n`);
    link.start();
  });
}

// The bridge must keep serving: an unexpected error is reported, not fatal.
process.on('uncaughtException', (err) => log(`unexpected error (still running): ${err.stack ?? err}`));

main().catch((err) => {
  log(`fatal: ${err.stack ?? err}`);
  process.exit(1);
});
