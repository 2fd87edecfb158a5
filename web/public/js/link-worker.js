// The pages' WebSocket lives in this worker, off the main thread: a page that renders slowly (a
// software renderer draws a frame in 50–100 ms) would otherwise take the bridge's 100–1000 messages
// a second late, one task each, and let a queue grow. The worker stamps every message (the lines of
// one serial read, see joinLines in shared/protocol.js) with its arrival time and hands over
// everything received since the last request, once per request (the page asks once per frame and
// splits the messages), so the main thread handles one message per frame whatever the line rate.
// Messages from the page: {type: 'connect', url, retryMs}, {type: 'pull'}, {type: 'send', byte}.
// To the page: {type: 'open'}, {type: 'close'}, {type: 'lines', lines: [[message, arrivalEpochMs], ...], dropped}.

const MAX_PENDING = 20000; // messages kept between two requests (a hidden page does not ask)

let socket = null;
let url = null;
let retryMs = 1000;
let pending = [];
let dropped = 0;

function connect() {
  socket = new WebSocket(url);
  socket.onopen = () => postMessage({ type: 'open' });
  socket.onclose = () => {
    postMessage({ type: 'close' });
    setTimeout(connect, retryMs);
  };
  socket.onerror = () => {};
  socket.onmessage = (event) => {
    pending.push([event.data, performance.timeOrigin + performance.now()]);
    if (pending.length > MAX_PENDING) {
      dropped += pending.length - MAX_PENDING;
      pending.splice(0, pending.length - MAX_PENDING);
    }
  };
}

onmessage = (event) => {
  const m = event.data;
  if (m.type === 'connect' && socket === null) {
    url = m.url;
    retryMs = m.retryMs ?? retryMs;
    connect();
  } else if (m.type === 'pull') {
    postMessage({ type: 'lines', lines: pending, dropped });
    pending = [];
  } else if (m.type === 'send' && socket && socket.readyState === WebSocket.OPEN) {
    socket.send(m.byte);
  }
};
