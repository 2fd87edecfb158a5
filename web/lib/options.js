// Command-line options of web/server.js. parseOptions throws UsageError with a clear message on bad
// input; server.js prints it with the usage and exits with status 2.

import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { MAX_LINE_BYTES } from '../shared/protocol.js';

const REPO_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

export class UsageError extends Error {}

export const USAGE = `Usage: node web/server.js [options]

Bridges a VRduino's USB serial port to WebSocket clients and serves the pages on one port.

Board (pick one; default: find a Teensy by USB id 16c0:0483 and wait for it):
  --port PATH          open this serial device (e.g. /dev/ttyACM0, or a pty)
  --sim                start the virtual board (vrduino-sim --pty) and use it
  --auto               use a Teensy when one is plugged in at start, else start the virtual board
  --sim-bin PATH       virtual board executable (default: build/vrduino-sim of the repository)
  --replay FILE.csv    with --sim: the virtual board replays this recording instead of synthetic motion
  --sim-arg ARG        with --sim: pass ARG to the virtual board (repeatable)

Server:
  --host ADDR          address to listen on (default 127.0.0.1; 0.0.0.0 opens it to the network)
  --http-port N        port of the pages and of the WebSocket endpoint /ws (default 8081; 0 = any free)
  --record FILE.csv    switch the board to RAW mode (6) and write its samples to FILE.csv
                       (the recording CSV format read by vrduino-replay / vrduino-eval)
  --mode N             send stream mode N (0-7) to the board whenever it connects
  --quiet              start with the line printing off (toggle with d)
  --poll-ms N          how often to look for an unplugged board (default 500)

Access and limits (docs/reliability.md):
  --allow-no-origin    accept WebSocket clients that send no Origin header (non-browser programs);
                       browsers always send one, and only the bridge's own pages' origins are accepted
  --max-clients N      WebSocket clients at once (default 16); more are refused
  --command-rate N     commands a client may send per second (default 20, bursts of as many); more
                       are refused and counted
  --slow-client-s S    a client that has not read its lines for S seconds (its send queue above
                       64 kB all that time) is disconnected (default 10); until then it skips lines
  --sim-restarts N     with --sim: restart a virtual board that dies, at most N times in a row
                       (default 3; one that ran for a minute counts afresh)
  --help               show this help

Keys in this terminal: 0-7 stream mode, r reset, b re-measure bias, m magnetometer calibration
  (turn the board through all orientations for 20 s), ? board help, d toggle printing the lines,
  s print counters, q or Ctrl-C quit.
Pages: http://HOST:PORT/ (index), /visualizer.html, /render.html; WebSocket: ws://HOST:PORT/ws`;

function intArg(name, text, min, max) {
  if (text === undefined || !/^\d+$/.test(text)) throw new UsageError(`${name} needs an integer, not '${text ?? ''}'`);
  const v = Number(text);
  if (v < min || v > max) throw new UsageError(`${name} must be between ${min} and ${max}, not ${v}`);
  return v;
}

export function parseOptions(argv) {
  const o = {
    port: null, sim: false, auto: false, simBin: path.join(REPO_DIR, 'build', 'vrduino-sim'), simArgs: [],
    host: '127.0.0.1', httpPort: 8081, record: null, mode: null, quiet: false,
    pollMs: 500, help: false, allowNoOrigin: false, maxClients: 16, commandRate: 20, slowClientS: 10,
    simRestarts: 3,
  };
  const args = [...argv];
  const value = (name) => {
    const v = args.shift();
    if (v === undefined || v === '') throw new UsageError(`${name} needs a value`);
    return v;
  };
  while (args.length > 0) {
    let arg = args.shift();
    const eq = arg.startsWith('--') ? arg.indexOf('=') : -1;
    if (eq > 0) { args.unshift(arg.slice(eq + 1)); arg = arg.slice(0, eq); }
    switch (arg) {
      case '--help': case '-h': o.help = true; break;
      case '--port': o.port = value(arg); break;
      case '--sim': o.sim = true; break;
      case '--auto': o.auto = true; break;
      case '--sim-bin': o.simBin = path.resolve(value(arg)); break;
      case '--replay': o.simArgs.push('--replay', path.resolve(value(arg))); break;
      case '--sim-arg': o.simArgs.push(value(arg)); break;
      case '--host': o.host = value(arg); break;
      case '--http-port': o.httpPort = intArg(arg, args.shift(), 0, 65535); break;
      case '--record': o.record = path.resolve(value(arg)); break;
      case '--mode': o.mode = String(intArg(arg, args.shift(), 0, 7)); break;
      case '--quiet': o.quiet = true; break;
      case '--max-line': throw new UsageError(`--max-line is gone: the line limit is the protocol's, ${MAX_LINE_BYTES} characters (docs/protocol.md)`);
      case '--allow-no-origin': o.allowNoOrigin = true; break;
      case '--max-clients': o.maxClients = intArg(arg, args.shift(), 1, 10000); break;
      case '--command-rate': o.commandRate = intArg(arg, args.shift(), 1, 100000); break;
      case '--slow-client-s': o.slowClientS = intArg(arg, args.shift(), 1, 3600); break;
      case '--sim-restarts': o.simRestarts = intArg(arg, args.shift(), 0, 100); break;
      case '--poll-ms': o.pollMs = intArg(arg, args.shift(), 10, 60000); break;
      default: throw new UsageError(`unknown option '${arg}'`);
    }
  }
  if ([o.sim, o.auto, o.port !== null].filter(Boolean).length > 1) throw new UsageError('--sim, --auto and --port exclude each other');
  if (!o.sim && !o.auto && o.simArgs.length > 0) throw new UsageError('--replay and --sim-arg need --sim or --auto');
  if (o.record && o.mode !== null && o.mode !== '6') throw new UsageError('--record needs the RAW mode; drop --mode');
  if (o.record) o.mode = '6';
  return o;
}
