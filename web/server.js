#!/usr/bin/env node
// VRduino bridge: serial port (a Teensy, a given device, or the virtual board) ↔ WebSocket, and the
// pages over HTTP on the same port. See `node web/server.js --help` and web/README.md.

import './lib/dependency-check.js'; // first: without `npm install`, says what to run and exits
import { parseOptions, UsageError, USAGE } from './lib/options.js';
import { createStaticServer } from './lib/static-server.js';
import { Recorder, explainWriteError } from './lib/recorder.js';
import { AccessPolicy } from './lib/access.js';
import { ThrottledLog } from './lib/throttled-log.js';
import { SimLauncher } from './lib/sim-launcher.js';
import { attachTerminal, keyHint } from './lib/terminal.js';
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
  const refusals = new ThrottledLog(log);
  let notPrinted = 0; // lines the terminal or pipe did not take in time
  let exitCode = 0; // set to 1 by faults the user must hear about again at exit
  if (options.sim) {
    // Whatever ends this process, the virtual board and its temporary folder go with it.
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
      await sim.stop();
      process.exit(1);
    }
    log(`virtual board started (pid ${sim.child?.pid}): ${options.simBin} --pty ${portPath}`);
  }

  const access = new AccessPolicy({ host: options.host, allowNoOrigin: options.allowNoOrigin });
  const http = createStaticServer({ access, onRefused: (text) => refusals.report('refused HTTP requests', text) });
  const hub = new WsHub({
    server: http, access, maxClients: options.maxClients, commandRate: options.commandRate,
    slowClientMs: options.slowClientS * 1000,
  });
  hub.on('refused', (kind, text) => refusals.report(`refused WebSockets (${kind})`, text));
  hub.on('error', () => {}); // the HTTP server's own errors (e.g. the port is busy) are told below
  const link = new SerialLink({ path: portPath, pollMs: options.pollMs });
  link.on('debug', (text) => { if (process.env.VRDUINO_DEBUG) log(text); });
  link.on('open-failed', (path, reason) => log(`cannot open ${path}: ${reason}; still trying`));
  let recorder = null;
  if (options.record) {
    try {
      recorder = new Recorder(options.record, {
        source: portPath ?? 'Teensy',
        onError: (err, rec) => {
          exitCode = 1;
          log(`RECORDING STOPPED: cannot write ${options.record}: ${explainWriteError(err)} (${err.message});`
            + ` it holds the first ${rec.rows} samples, whole rows; the pages keep streaming`);
        },
        onSkip: (kind, text) => refusals.report(`recording notes (${kind})`, text),
      });
    } catch (err) {
      log(`cannot record to ${options.record}: ${explainWriteError(err)} (${err.message})`);
      process.exit(1);
    }
    if (recorder.failed) process.exit(1); // the header could not be written; told by onError
    log(`recording the RAW stream to ${options.record}`);
  }
  const bridge = new Bridge({
    link, hub, recorder, log, refusals, printing: !options.quiet, startMode: options.mode,
    print: (line) => {
      if (!stdoutOpen) return;
      // A pipe that is not read (`| less` scrolled back, a stopped consumer) would queue the lines
      // in memory without end: skip printing while 256 kB wait, and say so.
      if (process.stdout.writableLength > 256 * 1024) {
        notPrinted += 1;
        refusals.report('lines not printed', `standard output does not keep up: ${notPrinted} lines not printed so far (the pages get them all; d turns printing off)`);
        return;
      }
      process.stdout.write(`${line}\n`);
    },
  });

  let quitting = false;
  const quit = async (code = 0) => {
    if (quitting) return;
    quitting = true;
    log(bridge.statsText());
    if (notPrinted > 0) log(`${notPrinted} lines were not printed: standard output did not keep up`);
    refusals.flush({ force: true });
    bridge.log = () => {};
    detach();
    bridge.stop();
    const simStopped = sim ? sim.stop() : Promise.resolve();
    await link.stop();
    await hub.close();
    http.close();
    await simStopped;
    if (recorder) {
      await recorder.close();
      log(recorder.summary());
      if (recorder.failed) code = Math.max(code, 1);
    }
    process.exit(Math.max(code, exitCode));
  };
  const detach = attachTerminal({
    onCommand: (byte) => bridge.command(byte),
    onToggleDisplay: () => bridge.toggleDisplay(),
    onStats: () => log(bridge.statsText()),
    onQuit: () => quit(0),
    onHint: (ch) => log(keyHint(ch)),
  });
  process.on('SIGINT', () => quit(0));
  process.on('SIGTERM', () => quit(0));
  if (sim) {
    let restarts = 0;
    let startedAt = Date.now();
    sim.on('exit', async (code, signal) => {
      if (quitting) return;
      if (Date.now() - startedAt > 60000) restarts = 0; // it ran a minute: count its failures afresh
      const why = SimLauncher.describeExit(code, signal, sim.lastStderr);
      if (restarts >= options.simRestarts) {
        log(`the virtual board ended (${why}); it was restarted ${restarts} times already (--sim-restarts ${options.simRestarts}): stopping`);
        quit(1);
        return;
      }
      restarts += 1;
      log(`the virtual board ended (${why}); restarting it (${restarts} of at most ${options.simRestarts})`);
      try {
        await sim.start();
        startedAt = Date.now();
        log(`virtual board restarted (pid ${sim.child?.pid})`);
      } catch (err) {
        log(`cannot restart the virtual board: ${err.message}; stopping`);
        quit(1);
      }
    });
  }

  http.on('error', (err) => {
    log(`cannot listen on ${options.host}:${options.httpPort}: ${explainListenError(err, options)}`);
    quit(1);
  });
  http.listen(options.httpPort, options.host, () => {
    const { port } = http.address();
    access.setPort(port);
    const host = options.host.includes(':') ? `[${options.host}]` : options.host;
    const base = `http://${host === '0.0.0.0' || host === '[::]' ? '127.0.0.1' : host}:${port}`;
    log(`serving on ${base}/`);
    if (stdoutOpen) process.stdout.write(`VRduino pages:\n  visualizer: ${base}/visualizer.html\n  render:     ${base}/render.html\n`
      + `  WebSocket:  ws://${base.slice(7)}/ws\n`);
    link.start();
  });
}

/** Why the HTTP port cannot be listened on, and what to do. */
function explainListenError(err, options) {
  switch (err.code) {
    case 'EADDRINUSE': return `port ${options.httpPort} is in use (another bridge running?); stop it or pick another with --http-port N (0 = any free port)`;
    case 'EADDRNOTAVAIL': return `${options.host} is not an address of this machine (--host)`;
    case 'ENOTFOUND': case 'EAI_AGAIN': return `${options.host} is not a known host name (--host)`;
    case 'EACCES': return `permission denied (ports below 1024 need privileges; pick another with --http-port N)`;
    default: return err.message;
  }
}

// The bridge must keep serving: an unexpected error is reported, not fatal.
process.on('uncaughtException', (err) => log(`unexpected error (still running): ${err.stack ?? err}`));

main().catch((err) => {
  log(`fatal: ${err.stack ?? err}`);
  process.exit(1);
});
