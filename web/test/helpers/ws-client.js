// A WebSocket client for tests that keeps every line it receives and can wait for one that matches.
// The bridge may send several lines in one message (separated by '\n'); they are kept one by one,
// each with the arrival time of its message. Like a page of the bridge it sends the Origin of the
// bridge's own pages (the bridge refuses a WebSocket without one unless started with
// --allow-no-origin); `origin: null` sends none, `headers` more.

import WebSocket from 'ws';
import { splitMessage } from '../../shared/protocol.js';

/** The Origin of the pages served by the bridge whose WebSocket is at `url`. */
export function pageOrigin(url) {
  const u = new URL(url);
  return `http://${u.host}`;
}

export async function connectClient(url, { origin = pageOrigin(url), headers = {} } = {}) {
  const socket = new WebSocket(url, origin === null ? { headers } : { origin, headers });
  const messages = []; // lines
  const arrivals = []; // wall-clock ms of each line's message
  let frames = 0;      // WebSocket messages
  const waiters = new Set();
  socket.on('message', (data) => {
    const at = performance.timeOrigin + performance.now();
    frames += 1;
    for (const text of splitMessage(data.toString())) {
      messages.push(text);
      arrivals.push(at);
      for (const w of waiters) if (w.test(text)) { waiters.delete(w); w.resolve(text); }
    }
  });
  await new Promise((resolve, reject) => { socket.once('open', resolve); socket.once('error', reject); });
  return {
    socket,
    messages,
    arrivals,
    get frames() { return frames; },
    /** Resolves with the first message (from now on) matching predicate. */
    next(predicate, ms = 5000, what = String(predicate)) {
      return new Promise((resolve, reject) => {
        const w = { test: predicate, resolve };
        const timer = setTimeout(() => { waiters.delete(w); reject(new Error(`timed out waiting for ${what}`)); }, ms);
        w.resolve = (text) => { clearTimeout(timer); resolve(text); };
        waiters.add(w);
      });
    },
    send(text) { socket.send(text); },
    close() {
      return new Promise((resolve) => {
        if (socket.readyState === WebSocket.CLOSED) { resolve(); return; }
        socket.once('close', resolve);
        socket.close();
      });
    },
  };
}

/** Reads `# bridge: k=v ...` status fields into an object (numbers where numeric). */
export function parseBridgeStatus(text) {
  if (!text.startsWith('# bridge: ')) return null;
  const out = {};
  for (const m of text.slice(10).matchAll(/(\w+)=(\S+)/g)) out[m[1]] = /^\d+$/.test(m[2]) ? Number(m[2]) : m[2];
  return out;
}
