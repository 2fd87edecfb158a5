// The bridge proper: board lines → (checked against the protocol) → every WebSocket client, and
// command bytes from pages or the terminal → board. The protocol lines of one serial read go to the
// pages as one WebSocket message (joinLines: in order, '\n' between them). Lines that are not protocol lines (garbage)
// and over-long lines are dropped and counted; page bytes that are not protocol commands are
// refused and counted. Bridge state goes to the pages as protocol message lines
// `# bridge: KEY=VALUE ...`, which every parser already skips.

import { EventEmitter } from 'node:events';
import { existsSync } from 'node:fs';
import { parseLine, joinLines, isCommandByte } from '../shared/protocol.js';

export class Bridge extends EventEmitter {
  /**
   * @param link      SerialLink (or anything with write(), connected, connectedPath and its events)
   * @param hub       WsHub
   * @param recorder  Recorder or null
   * @param log       function(text) for messages to the user
   * @param print     function(line) for the lines, while printing is on
   * @param startMode command byte sent whenever the board connects, or null
   * @param refusals  ThrottledLog for what pages send that is refused (so it cannot flood the log)
   */
  constructor({ link, hub, recorder = null, log = () => {}, print = () => {}, printing = true, startMode = null, refusals = null }) {
    super();
    this.link = link;
    this.hub = hub;
    this.recorder = recorder;
    this.log = log;
    this.refusals = refusals ?? { report: (_kind, text) => this.log(text), flush: () => {} };
    this.print = print;
    this.printing = printing;
    this.startMode = startMode;
    this.counts = { lines: 0, garbage: 0, overlong: 0, refused: 0, connects: 0 };
    this.rate = 0;
    this.linesAtLastTick = 0;
    this.lastGarbage = null;
    this.garbageReported = 0;

    link.on('lines', (lines) => this.onBoardLines(lines));
    link.on('overlong', () => { this.counts.overlong += 1; });
    link.on('connected', (path) => {
      this.counts.connects += 1;
      if (this.counts.connects > 1 && this.recorder) this.recorder.newSegment('board reconnected');
      this.log(`board connected: ${path}`);
      if (this.startMode !== null) link.write(this.startMode);
      this.hub.broadcast(this.statusLine());
    });
    link.on('disconnected', (path, reason) => {
      this.log(`board disconnected: ${path} (${reason}); waiting for it to come back`);
      this.hub.broadcast(this.statusLine());
    });
    link.on('waiting', (what) => {
      const missing = what.startsWith('/') && !existsSync(what) ? ' (not there yet: is the board plugged in, is the path right?)' : '';
      this.log(`waiting for ${what}${missing} ...`);
    });
    hub.on('client-connected', (client) => {
      this.log(`page connected (${client.remoteLabel}), ${hub.clientCount} open`);
      hub.send(client, this.statusLine());
    });
    hub.on('client-disconnected', (client) => {
      const skipped = client.skipped > 0 ? `; ${client.skipped} lines were skipped for it (it did not read fast enough)` : '';
      this.log(`page disconnected (${client.remoteLabel}), ${hub.clientCount} open${skipped}`);
    });
    hub.on('slow-client', (client) => this.log(`disconnecting page ${client.remoteLabel}: it has not read its lines`
      + ` for ${hub.slowClientMs / 1000} s (--slow-client-s); ${client.skipped} lines skipped for it`));
    hub.on('rate-limited', (client) => {
      this.refusals.report('commands over the rate limit', `refused commands from page ${client.remoteLabel}: more than ${hub.commandRate} per second (--command-rate)`);
    });
    hub.on('message', (text, client) => this.onPageMessage(text, client));
    this.ticker = setInterval(() => this.tick(), 1000);
    this.ticker.unref();
  }

  /** The lines of one serial read: each checked, the protocol lines sent on as one message. */
  onBoardLines(lines) {
    const good = [];
    for (const line of lines) {
      const parsed = parseLine(line);
      if (!parsed) {
        this.counts.garbage += 1;
        this.lastGarbage = line;
        continue;
      }
      this.counts.lines += 1;
      good.push(parsed.line);
      if (this.recorder) this.recorder.write(parsed);
      if (this.printing) this.print(parsed.line);
    }
    if (good.length > 0) this.hub.broadcast(joinLines(good), good.length);
  }

  onBoardLine(line) {
    this.onBoardLines([line]);
  }

  onPageMessage(text, client) {
    if (isCommandByte(text)) {
      if (!this.link.write(text)) this.hub.send(client, '# bridge: error=no-board command not sent');
      return;
    }
    this.counts.refused += 1;
    const shown = JSON.stringify(text.length > 16 ? `${text.slice(0, 16)}...` : text);
    this.refusals.report('refused page commands', `refused a page command that is not a protocol command: ${shown}`);
    this.hub.send(client, `# bridge: refused=${this.counts.refused} (not a protocol command byte)`);
  }

  /** Terminal command byte. */
  command(byte) {
    if (!this.link.write(byte)) this.log(`board not connected: '${byte}' not sent`);
  }

  toggleDisplay() {
    this.printing = !this.printing;
    this.log(`printing lines ${this.printing ? 'on' : 'off'} (d toggles)`);
  }

  statusLine() {
    const c = this.counts;
    return `# bridge: board=${this.link.connected ? 'connected' : 'disconnected'} rate=${this.rate}`
      + ` lines=${c.lines} garbage=${c.garbage} overlong=${c.overlong} refused=${c.refused}`
      + ` skipped=${this.hub.skipped} clients=${this.hub.clientCount} refused_clients=${this.hub.counts.refusedClients}`
      + ` rate_limited=${this.hub.counts.rateLimited} slow_disconnects=${this.hub.counts.slowDisconnects}`
      + ` max_backlog=${this.hub.maxBacklogBytes} heap_kb=${Math.round(process.memoryUsage().heapUsed / 1024)}${this.recorderStatus()}`;
  }

  statsText() {
    const c = this.counts;
    return `board ${this.link.connected ? `connected (${this.link.connectedPath})` : 'not connected'}, ${this.rate} lines/s,`
      + ` ${c.lines} lines, dropped ${c.garbage} garbage + ${c.overlong} over-long, refused ${c.refused} page commands,`
      + ` skipped ${this.hub.skipped} for slow pages (${this.hub.counts.slowDisconnects} disconnected for not reading,`
      + ` largest send backlog ${this.hub.maxBacklogBytes} bytes), refused ${this.hub.counts.refusedClients} WebSocket clients`
      + ` and ${this.hub.counts.rateLimited} commands over the rate limit, ${this.hub.clientCount} pages open`;
  }

  recorderStatus() {
    const r = this.recorder;
    if (!r) return '';
    return ` recording=${r.failed ? 'failed' : 'ok'} recorded=${r.rows + r.pendingRows} record_skipped=${r.skipped} record_lost=${r.lost}`;
  }

  tick() {
    this.rate = this.counts.lines - this.linesAtLastTick;
    this.linesAtLastTick = this.counts.lines;
    const dropped = this.counts.garbage + this.counts.overlong;
    if (dropped > this.garbageReported) {
      const last = this.lastGarbage === null ? '' : ` (last garbage: ${JSON.stringify(this.lastGarbage.slice(0, 40))})`;
      this.log(`dropped ${this.counts.garbage} garbage and ${this.counts.overlong} over-long lines so far${last}`);
      this.garbageReported = dropped;
    }
    this.refusals.flush();
    this.hub.broadcast(this.statusLine());
  }

  stop() {
    clearInterval(this.ticker);
  }
}
