// The pages' link to the bridge: a WebSocket to /ws on the page's own host, held by link-worker.js
// off the main thread and reconnecting when the bridge restarts. Once per animation frame (and every
// 50 ms when frames stop) the page takes all messages received since the last time; a message holds
// the lines of one serial read (splitMessage), each is parsed with the shared protocol parser and
// handed on with its message's arrival time (stamped in the worker). Keeps what
// the status line shows: connection, board state, sample and line rate, stream mode, and in INFO
// the board's filter rate and its magnetometer (none, or uncalibrated/calibrated/unused with field and
// dip: shared/magnetometer-status.js).
// With `?probe=N` in the page URL it also keeps the arrival of the last N timestamped lines
// (HEAD/RAW: board µs, arrival epoch ms, epoch ms when this thread handled it) for the latency
// benchmark.

import { parseLine, splitMessage, modeOfKind, isCommandByte, STREAM_MODES } from '/shared/protocol.js';
import { magnetometerInfo, magnetometerText } from '/shared/magnetometer-status.js';

export class BridgeConnection {
  constructor({ url = defaultUrl(), onLine = () => {}, onOpen = () => {}, retryMs = 1000 } = {}) {
    this.url = url;
    this.onLine = onLine;
    this.onOpen = onOpen;
    this.open = false;
    this.board = 'unknown';      // from the bridge's status lines
    this.bridgeStatus = {};
    this.mode = null;            // stream mode number, from acknowledgements or the line kinds
    this.lines = 0;              // protocol data lines received
    this.rate = 0;               // data lines per second
    this.sampleRate = 0;         // samples per second: lines per second of the most frequent kind
    this.kindCounts = new Map();
    this.lastMessage = '';
    this.magInfo = null;         // INFO's MAG line: {state, norm µT, dip °} (norm/dip absent for none)
    this.linesAtTick = 0;
    this.workerDropped = 0;      // lines the worker dropped because the page did not ask for them
    const probe = Number(new URLSearchParams(location.search).get('probe') ?? 0);
    this.probe = probe > 0 ? { capacity: probe, boardUs: [], arrivalMs: [], handledMs: [], total: 0 } : null;
    setInterval(() => {
      this.rate = this.lines - this.linesAtTick;
      this.linesAtTick = this.lines;
      // One sample gives one line of each kind of its mode (THREED: QG, EA, QC, QH).
      this.sampleRate = Math.max(0, ...this.kindCounts.values());
      this.kindCounts.clear();
    }, 1000);

    this.worker = new Worker(new URL('./link-worker.js', import.meta.url), { type: 'module' });
    this.worker.onmessage = (event) => this.fromWorker(event.data);
    this.worker.postMessage({ type: 'connect', url, retryMs });
    this.pulling = false;
    this.lastPullMs = 0;
    const onFrame = () => { this.pull(); requestAnimationFrame(onFrame); };
    requestAnimationFrame(onFrame);
    setInterval(() => { if (performance.now() - this.lastPullMs > 50) this.pull(); }, 50);
  }

  /** Asks the worker for the lines received since the last time (one request at a time). */
  pull() {
    if (this.pulling) return;
    this.pulling = true;
    this.lastPullMs = performance.now();
    this.worker.postMessage({ type: 'pull' });
  }

  fromWorker(m) {
    if (m.type === 'open') {
      this.open = true;
      this.onOpen();
    } else if (m.type === 'close') {
      this.open = false;
      this.board = 'unknown';
      this.forgetBoard();
    } else if (m.type === 'lines') {
      this.pulling = false;
      this.workerDropped = m.dropped;
      this.handledEpochMs = performance.timeOrigin + performance.now();
      for (const [text, arrivalEpochMs] of m.lines) {
        const arrivalMs = arrivalEpochMs - performance.timeOrigin;
        for (const line of splitMessage(text)) this.receive(line, arrivalMs);
      }
    }
  }

  /** One line; arrivalMs on this page's performance.now() clock. */
  receive(text, arrivalMs) {
    const parsed = parseLine(text);
    if (!parsed) return;
    if (parsed.kind === 'MESSAGE') {
      if (parsed.text.startsWith('bridge: ')) {
        for (const m of parsed.text.matchAll(/(\w+)=(\S+)/g)) this.bridgeStatus[m[1]] = m[2];
        if (this.bridgeStatus.board) {
          if (this.bridgeStatus.board !== 'connected') this.forgetBoard();
          this.board = this.bridgeStatus.board;
        }
      } else {
        this.lastMessage = parsed.text;
        if (parsed.mode) this.mode = parsed.mode.number;
      }
      this.onLine(parsed, arrivalMs);
      return;
    }
    this.lines += 1;
    if (parsed.kind === 'INFO_RATE') this.boardReadRate = parsed.values[0];
    if (parsed.kind === 'MAG') this.magInfo = magnetometerInfo(parsed);
    this.kindCounts.set(parsed.kind, (this.kindCounts.get(parsed.kind) ?? 0) + 1);
    const mode = modeOfKind(parsed.kind);
    if (mode !== null) this.mode = mode;
    else if (parsed.kind === 'QC' && this.mode !== 2) this.mode = 5;
    if (this.probe && (parsed.kind === 'HEAD' || parsed.kind === 'RAW')) {
      const p = this.probe;
      p.boardUs.push(parsed.values[0]);
      p.arrivalMs.push(performance.timeOrigin + arrivalMs);
      p.handledMs.push(this.handledEpochMs ?? performance.timeOrigin + performance.now());
      p.total += 1;
      if (p.boardUs.length > p.capacity) { p.boardUs.shift(); p.arrivalMs.shift(); p.handledMs.shift(); }
    }
    this.onLine(parsed, arrivalMs);
  }

  /** Forgets what INFO said about the board: the next board may be another one. */
  forgetBoard() {
    this.magInfo = null;
    this.boardReadRate = undefined;
    this.mode = null;  // a board that comes back starts in its start-up mode; its lines will say
  }

  /** Sends one protocol command byte to the board (others are not sent). */
  send(byte) {
    if (!isCommandByte(byte) || !this.open) return false;
    this.worker.postMessage({ type: 'send', byte });
    return true;
  }

  /** One line for the status bar. */
  statusText() {
    if (!this.open) return 'bridge: not connected (retrying)';
    const mode = this.mode === null ? '?' : `${this.mode} ${STREAM_MODES[this.mode]}`;
    const s = this.bridgeStatus;
    const dropped = Number(s.garbage ?? 0) + Number(s.overlong ?? 0);
    const reads = this.mode === 0 && this.boardReadRate !== undefined ? ` · board filters ${this.boardReadRate} samples/s` : '';
    const mag = this.mode === 0 && this.magInfo ? ` · ${magnetometerText(this.magInfo)}` : '';
    return `board: ${this.board} · ${this.sampleRate} samples/s (${this.rate} lines/s) · mode ${mode}${reads}${mag}`
      + (dropped > 0 ? ` · dropped ${dropped}` : '') + (this.lastMessage ? ` · “${this.lastMessage}”` : '');
  }
}

function defaultUrl() {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/ws`;
}
