// WebSocket hub: every client gets every line (a text message holds one or more lines, see
// joinLines in shared/protocol.js); what a client sends is handed to the owner as a command. Who may
// connect, how many, how fast they may send and how much a slow one may hold (docs/reliability.md):
// - an upgrade is accepted only when the access policy allows its Host and Origin, and while fewer
//   than maxClients are open; refusals are counted and told through 'refused' (kind, text);
// - a client sends at most commandRate messages per second (a token bucket of as many); more are
//   dropped, counted and told through 'rate-limited' (client);
// - a client whose socket cannot keep up (its send backlog above maxBufferedBytes) skips lines
//   instead of letting a queue grow in the bridge, counted per client and in total; one that stays
//   above it for slowClientMs is disconnected ('slow-client' (client)).

import { EventEmitter } from 'node:events';
import { WebSocketServer } from 'ws';

export class WsHub extends EventEmitter {
  /**
   * @param server            the http.Server to attach to (same port as the pages)
   * @param path              URL path of the WebSocket endpoint
   * @param access            AccessPolicy (checkUpgrade(req) → null or reason); null accepts all
   * @param maxClients        clients open at once
   * @param commandRate       messages per second a client may send (bursts of as many)
   * @param maxBufferedBytes  per-client send backlog above which lines are skipped for that client
   * @param slowClientMs      a client above the backlog limit this long is disconnected
   * Emits 'message' (text, client), 'client-connected' (client), 'client-disconnected' (client),
   * 'refused' (kind, text), 'rate-limited' (client), 'slow-client' (client).
   */
  constructor({
    server, path = '/ws', access = null, maxClients = 16, commandRate = 20,
    maxBufferedBytes = 64 * 1024, slowClientMs = 10000, maxMessageBytes = 64, now = () => Date.now(),
  }) {
    super();
    this.maxBufferedBytes = maxBufferedBytes;
    this.maxClients = maxClients;
    this.commandRate = commandRate;
    this.slowClientMs = slowClientMs;
    this.now = now;
    this.access = access;
    this.skipped = 0;          // lines not sent to slow clients, in total
    this.maxBacklogBytes = 0;  // the largest send backlog of any client seen when sending
    this.counts = { refusedClients: 0, rateLimited: 0, slowDisconnects: 0 };
    this.wss = new WebSocketServer({
      server, path, maxPayload: maxMessageBytes,
      verifyClient: (info, done) => this.verify(info.req, done),
    });
    this.wss.on('connection', (socket, request) => {
      socket.remoteLabel = `${request.socket.remoteAddress}:${request.socket.remotePort}`;
      socket.skipped = 0;
      socket.slowSinceMs = null;
      socket.tokens = this.commandRate;
      socket.tokensAtMs = this.now();
      socket.on('message', (data, isBinary) => {
        if (!this.takeToken(socket)) {
          this.counts.rateLimited += 1;
          this.emit('rate-limited', socket);
          return;
        }
        this.emit('message', isBinary ? data.toString('latin1') : data.toString(), socket);
      });
      socket.on('error', () => {}); // a broken client must not take the bridge down
      socket.on('close', () => this.emit('client-disconnected', socket));
      this.emit('client-connected', socket);
    });
    this.wss.on('error', (err) => this.emit('error', err));
  }

  verify(req, done) {
    const who = `${req.socket.remoteAddress}:${req.socket.remotePort}`;
    const problem = this.access ? this.access.checkUpgrade(req) : null;
    if (problem) {
      this.counts.refusedClients += 1;
      const kind = problem.startsWith('Host') ? 'host' : problem.startsWith('no Origin') ? 'no origin' : 'origin';
      this.emit('refused', kind, `refused a WebSocket from ${who}: ${problem}`);
      done(false, 403, 'Forbidden');
      return;
    }
    if (this.wss.clients.size >= this.maxClients) {
      this.counts.refusedClients += 1;
      this.emit('refused', 'full', `refused a WebSocket from ${who}: ${this.maxClients} clients open already (--max-clients)`);
      done(false, 503, 'Too many clients');
      return;
    }
    done(true);
  }

  takeToken(socket) {
    const t = this.now();
    socket.tokens = Math.min(this.commandRate, socket.tokens + ((t - socket.tokensAtMs) / 1000) * this.commandRate);
    socket.tokensAtMs = t;
    if (socket.tokens < 1) return false;
    socket.tokens -= 1;
    return true;
  }

  get clientCount() {
    return this.wss.clients.size;
  }

  /** Sends one message (of `lines` lines) to every open client. */
  broadcast(text, lines = 1) {
    for (const client of this.wss.clients) this.send(client, text, lines);
  }

  /** Sends one message (of `lines` lines) to one client, unless its backlog is over the limit (then
   *  its lines are skipped). */
  send(client, text, lines = 1) {
    if (client.readyState !== client.OPEN) return;
    const backlog = client.bufferedAmount;
    if (backlog > this.maxBacklogBytes) this.maxBacklogBytes = backlog;
    if (backlog > this.maxBufferedBytes) {
      this.skipped += lines;
      client.skipped += lines;
      const t = this.now();
      if (client.slowSinceMs === null) client.slowSinceMs = t;
      else if (t - client.slowSinceMs > this.slowClientMs) {
        this.counts.slowDisconnects += 1;
        this.emit('slow-client', client);
        client.terminate();
      }
      return;
    }
    client.slowSinceMs = null;
    client.send(text);
  }

  close() {
    for (const client of this.wss.clients) client.terminate();
    return new Promise((resolve) => this.wss.close(() => resolve()));
  }
}
