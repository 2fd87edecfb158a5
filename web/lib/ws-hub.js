// WebSocket hub: every client gets every line (a text message holds one or more lines, see
// joinLines in shared/protocol.js); what a client sends is handed to the owner as a command. A client whose socket cannot keep up (its send
// buffer above maxBufferedBytes) skips lines instead of letting a queue grow in the bridge; skipped
// lines are counted.

import { EventEmitter } from 'node:events';
import { WebSocketServer } from 'ws';

export class WsHub extends EventEmitter {
  /**
   * @param server            the http.Server to attach to (same port as the pages)
   * @param path              URL path of the WebSocket endpoint
   * @param maxBufferedBytes  per-client send backlog above which lines are skipped for that client
   * Emits 'message' (text, client), 'client-connected' (client), 'client-disconnected' (client).
   */
  constructor({ server, path = '/ws', maxBufferedBytes = 1 << 20, maxMessageBytes = 64 }) {
    super();
    this.maxBufferedBytes = maxBufferedBytes;
    this.skipped = 0;
    this.wss = new WebSocketServer({ server, path, maxPayload: maxMessageBytes });
    this.wss.on('connection', (socket, request) => {
      socket.remoteLabel = `${request.socket.remoteAddress}:${request.socket.remotePort}`;
      socket.on('message', (data, isBinary) => {
        this.emit('message', isBinary ? data.toString('latin1') : data.toString(), socket);
      });
      socket.on('error', () => {}); // a broken client must not take the bridge down
      socket.on('close', () => this.emit('client-disconnected', socket));
      this.emit('client-connected', socket);
    });
    this.wss.on('error', (err) => this.emit('error', err));
  }

  get clientCount() {
    return this.wss.clients.size;
  }

  /** Sends one message (of `lines` lines) to every open client. */
  broadcast(text, lines = 1) {
    for (const client of this.wss.clients) this.send(client, text, lines);
  }

  send(client, text, lines = 1) {
    if (client.readyState !== client.OPEN) return;
    if (client.bufferedAmount > this.maxBufferedBytes) {
      this.skipped += lines;
      return;
    }
    client.send(text);
  }

  close() {
    for (const client of this.wss.clients) client.terminate();
    return new Promise((resolve) => this.wss.close(() => resolve()));
  }
}
