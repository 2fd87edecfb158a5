// When the render page asks for HEAD lines: only while the board shows its start-up mode (INFO)
// and nobody chose a mode; never over a stream the user chose (QC, THREED, FLAT, ...).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HeadModeRequest, RENDER_WAIT_MS, VISUALIZER_WAIT_MS } from '../shared/head-mode-request.js';
import { parseLine } from '../shared/protocol.js';

// Feeds `lines` every 100 ms from `fromMs` to `toMs`, polling like the page; returns the commands sent.
function run(request, lines, fromMs, toMs, connected = true) {
  const sent = [];
  for (let t = fromMs; t <= toMs; t += 100) {
    for (const l of lines) request.observe(parseLine(l));
    const c = request.poll(t, connected);
    if (c !== null) sent.push([t, c]);
  }
  return sent;
}

test('start-up INFO mode: HEAD is asked for once, 2 s after the board is connected', () => {
  const r = new HeadModeRequest({ waitMs: 2000 });
  const info = ['nReads/sec: 998', 'GYR_BIAS: 0.1 0.2 0.3'];
  assert.deepEqual(run(r, info, 0, 1000, false), [], 'nothing while the board is not connected');
  assert.match(r.hint(1000), /waiting for the board/);
  assert.deepEqual(run(r, info, 1100, 6000), [[3100, '7']], 'once, 2 s after connecting');
  assert.match(r.hint(6000), /asked the board for HEAD \(7\)/);
  // The board is replugged (restarts in INFO): asked again once.
  run(r, [], 6100, 6500, false);
  assert.deepEqual(run(r, info, 6600, 9000), [[8600, '7']]);
  assert.equal(r.requests, 2);
});

test('a board already streaming an orientation, or in a mode someone chose, is left alone', () => {
  const streams = {
    'QC mode (the handout)': ['QC 1.0000 0.0000 0.0000 0.0000'],
    THREED: ['QG 1 0 0 0', 'EA 0 0 0', 'QC 1 0 0 0', 'QH 1 0 0 0'],
    HEAD: ['HEAD 1 1 0 0 0 1 0 0 0 0 0 0'],
    FLAT: ['FLAT gyr:1.000 acc:2.000 comp:1.500'],
    RAW: ['RAW 100 0.1 0.2 0.3 0.0 9.8 0.0'],
    'GYR mode': ['GYR: 1 2 3'],
    'INFO chosen with 0 (acknowledged)': ['# mode 0 INFO', 'nReads/sec: 1000'],
  };
  for (const [name, lines] of Object.entries(streams)) {
    const r = new HeadModeRequest({ waitMs: 2000 });
    assert.deepEqual(run(r, lines, 0, 10000), [], name);
  }
  const flat = new HeadModeRequest();
  run(flat, ['FLAT gyr:1.000 acc:2.000 comp:1.500'], 0, 3000);
  assert.match(flat.hint(3000), /mode 1 FLAT, which has no orientation: press 7 for HEAD \(recommended\) or 5 for QC/);
  const qc = new HeadModeRequest();
  run(qc, ['QC 1.0000 0.0000 0.0000 0.0000'], 0, 3000);
  assert.equal(qc.hint(3000), '');
});

test('the visualizer asks for THREED (2) by the same rule', () => {
  const r = new HeadModeRequest({ waitMs: 2000, command: '2' });
  assert.deepEqual(run(r, ['nReads/sec: 998'], 0, 5000), [[2000, '2']]);
  assert.match(r.hint(5000), /asked the board for THREED \(2\)/);
  const flat = new HeadModeRequest({ command: '2' });
  assert.deepEqual(run(flat, ['FLAT gyr:1.000 acc:2.000 comp:1.500'], 0, 5000), [], 'FLAT chosen: left alone');
  assert.match(flat.hint(5000), /mode 1 FLAT, which has no orientation: press 2 for THREED/);
  assert.throws(() => new HeadModeRequest({ command: '9' }), /mode digit/);
  // The command comes from the page's URL (?mode=N): only one mode digit 0-7 is a mode the board has.
  for (const bad of ['8', '12', '07', 'x7', '7 ', '', 'r']) assert.throws(() => new HeadModeRequest({ command: bad }), /mode digit/, JSON.stringify(bad));
  for (const good of ['0', '7']) assert.equal(new HeadModeRequest({ command: good }).command, good);
});

test('a mode chosen during the wait wins; disabled (?mode=none) never asks', () => {
  const r = new HeadModeRequest({ waitMs: 2000 });
  run(r, ['nReads/sec: 1000'], 0, 1500);
  r.observe(parseLine('# mode 5 QC'));
  assert.deepEqual(run(r, [], 1600, 5000), []);
  const off = new HeadModeRequest({ enabled: false });
  assert.deepEqual(run(off, ['nReads/sec: 1000'], 0, 10000), []);
  assert.match(off.hint(10000), /\?mode=none/);
});

test('the HUD hint follows the stream: none while an orientation streams, a key hint after a switch to FLAT', () => {
  const r = new HeadModeRequest();
  run(r, ['QG 1 0 0 0', 'EA 0 0 0', 'QC 1 0 0 0', 'QH 1 0 0 0'], 0, 3000);
  r.observe(parseLine('QG 1 0 0 0')); // a batch of lines may end in the middle of a THREED sample
  assert.equal(r.hint(3000), '');
  r.observe(parseLine('# mode 1 FLAT'));
  r.observe(parseLine('FLAT gyr:1.000 acc:2.000 comp:1.500'));
  assert.match(r.hint(3100), /the board streams mode 1 FLAT, which has no orientation/);
  assert.equal(r.poll(9000, true), null, 'still not switched');
});

test('render page and visualizer open together: the render page asks first, the visualizer then leaves HEAD alone', () => {
  // Both see the same lines; the board acknowledges a switch within a few tens of ms (the bridge
  // and the sketch), here 100 ms after the request: the next tick of run's 100 ms loop.
  const render = new HeadModeRequest({ waitMs: RENDER_WAIT_MS });
  const visualizer = new HeadModeRequest({ waitMs: VISUALIZER_WAIT_MS, command: '2' });
  const sent = [];
  let ack = null;
  for (let t = 0; t <= 10000; t += 100) {
    const lines = ['nReads/sec: 998'];
    if (ack !== null) lines.push(ack);
    for (const page of [render, visualizer]) {
      for (const l of lines) page.observe(parseLine(l));
      const c = page.poll(t, true);
      if (c !== null) {
        sent.push([t, c]);
        ack = `# mode: ${c} ${c === '7' ? 'HEAD' : 'THREED'}`;
      }
    }
  }
  assert.deepEqual(sent, [[RENDER_WAIT_MS, '7']], 'one request, HEAD');
  assert.ok(VISUALIZER_WAIT_MS - RENDER_WAIT_MS >= 1000, 'a second for the acknowledgement to arrive');
  // Alone, the visualizer still asks for THREED.
  const alone = new HeadModeRequest({ waitMs: VISUALIZER_WAIT_MS, command: '2' });
  assert.deepEqual(run(alone, ['nReads/sec: 998'], 0, 6000), [[VISUALIZER_WAIT_MS, '2']]);
});
