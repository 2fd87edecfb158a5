// End to end in headless Chromium, fake board of helpers/ on a socat pty → bridge (web/server.js) →
// pages: what the pages' URL options, keys and status line promise (web/README.md) and that the
// tests of e2e.test.js do not reach:
// - ?mode=none and an unknown ?mode= never send a mode, even to a board in its start-up mode (the
//   unknown one is told on the HUD); ?mode=N is sent when the page connects;
// - the render page's ?neck ?lens ?k1 ?k2 ?source ?predict ?horizon ?ui, its K1/K2/horizon keys and
//   its toolbar buttons;
// - the status line: mode, dropped lines, the board's last message, the magnetometer forgotten when
//   the board goes, 'not connected' while the bridge is down, and the page's own reconnection to a
//   restarted bridge (link-worker.js) without a reload;
// - the flatland plot draws each angle where its value is, on the page's real canvas.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { waitInPage } from './helpers/browser.js';
import { startFakeBoardRig } from './helpers/fake-board-rig.js';
import { displayParameters } from '../shared/display-parameters.js';

let rig; let dir; let pty; let board; let server; let browser; let tap;

before(async () => {
  // INFO, the sketch's start-up mode: a page without ?mode would ask this board for its mode.
  rig = await startFakeBoardRig({
    prefix: 'vrduino-e2e-options-', board: { rateHz: 100, mode: 0 }, viewport: { width: 640, height: 360 }, tap: true,
  });
  ({ dir, pty, board, server, tap, browser } = rig);
});

// A test restarts the board and the bridge: the rig stops the ones running at the end.
after(async () => {
  if (rig) Object.assign(rig, { pty, board, server });
  await rig?.stop();
});

const until = (page, fn, arg, what, ms = 20000) => waitInPage(page, fn, arg, what, {
  ms,
  describe: async () => `status: ${await page.evaluate(() => document.getElementById('status').textContent).catch(() => '?')}\n`
    + `server: ${server.stderr.slice(-1500)}`,
});
const modesReceived = () => board.received.filter((c) => /^[0-7]$/.test(c));
const statusText = (page) => page.evaluate(() => document.getElementById('status').textContent);
const untilStatus = (page, re, what) => until(page, ([src, flags]) => {
  const t = document.getElementById('status').textContent;
  return new RegExp(src, flags).test(t) && t;
}, [re.source, re.flags], what);

test('?mode=none and an unknown ?mode= send no mode to a board in its start-up mode; ?mode=N is sent on connect', async () => {
  const pages = {};
  for (const url of ['render.html?mode=none', 'render.html?mode=x', 'visualizer.html?mode=none']) {
    const page = await browser.newPage();
    await page.goto(`${server.base}/${url}`);
    const name = url.startsWith('render') ? 'vrduinoRender' : 'vrduinoVisualizer';
    await until(page, (n) => window[n]?.connection.board === 'connected' && window[n].connection.mode === 0, name, `${url}: connected, INFO`);
    pages[url] = { page, name };
  }
  await pages['render.html?mode=none'].page.waitForTimeout(3000); // longer than the pages' 2 s wait
  assert.deepEqual(modesReceived(), [], 'no page sent a mode');
  for (const { page, name } of Object.values(pages)) {
    assert.equal(await page.evaluate((n) => window[n].modeRequest.requests, name), 0);
  }
  const hud = await pages['render.html?mode=x'].page.evaluate(() => document.getElementById('hud').textContent);
  assert.match(hud, /\nunknown \?mode=x \(use 0-7 or none\); no mode sent$/);
  assert.doesNotMatch(await pages['render.html?mode=none'].page.evaluate(() => document.getElementById('hud').textContent), /unknown/);
  // Without the other options: their defaults (the display's K1 and K2, QH predicted, no extra horizon).
  const defaults = await pages['render.html?mode=none'].page.evaluate(() => {
    const r = window.vrduinoRender;
    return { neck: r.settings.neck, lens: r.settings.lens, k1: r.settings.k1, k2: r.settings.k2,
      source: r.pose.source, predict: r.pose.predict, extra: r.pose.extraHorizonMs,
      toolbarHidden: document.getElementById('toolbar').classList.contains('hidden') };
  });
  assert.deepEqual(defaults, { neck: false, lens: false, k1: displayParameters.distortionK1, k2: displayParameters.distortionK2,
    source: 'QH', predict: true, extra: 0, toolbarHidden: false });
  // The visualizer's status: INFO with the board's magnetometer, and INFO's button lit, no other.
  const vis = pages['visualizer.html?mode=none'].page;
  await untilStatus(vis, /^board: connected · \d+ samples\/s \(\d+ lines\/s\) · mode 0 INFO · board filters 1000 samples\/s · magnetometer: none/, 'INFO status');
  const lit = await vis.evaluate(() => [...document.querySelectorAll('button.on')].map((b) => b.dataset.cmd));
  assert.deepEqual(lit, ['0']);
  for (const { page } of Object.values(pages)) {
    assert.deepEqual(page.errors, []);
    await page.close();
  }

  const gyrAck = tap.next((m) => m === '# mode: 3 GYR', 10000, 'the render page sent ?mode=3');
  const render = await browser.newPage();
  await render.goto(`${server.base}/render.html?mode=3`);
  await gyrAck;
  // The fake board streams nothing in GYR: the status takes the mode from the acknowledgement.
  await until(render, () => window.vrduinoRender.connection.mode === 3
    && / · mode 3 GYR · “mode: 3 GYR”$/.test(document.getElementById('status').textContent), null, 'mode 3 from its acknowledgement');
  const flatAck = tap.next((m) => m === '# mode: 1 FLAT', 10000, 'the visualizer sent ?mode=1');
  const visualizer = await browser.newPage();
  await visualizer.goto(`${server.base}/visualizer.html?mode=1`);
  await flatAck;
  await until(visualizer, () => window.vrduinoVisualizer.flatSamples() > 20, null, 'FLAT lines plotted');
  await until(visualizer, () => [...document.querySelectorAll('button.on')].map((b) => b.dataset.cmd).join() === '1', null, 'the FLAT button lit');
  assert.deepEqual(modesReceived(), ['3', '1']);
  await render.close();
  await visualizer.close();
});

test('URL values a page cannot use are said on the page (render HUD, visualizer status), not dropped', async () => {
  const render = await browser.newPage();
  await render.goto(`${server.base}/render.html?mode=none&horizon=-50&neck=true`);
  await until(render, () => window.vrduinoRender?.connection.board === 'connected', null, 'render page connected');
  const got = await render.evaluate(() => ({
    hud: document.getElementById('hud').textContent,
    extra: window.vrduinoRender.pose.extraHorizonMs,
    neck: window.vrduinoRender.settings.neck,
  }));
  assert.equal(got.extra, 0, 'a negative horizon is clamped to 0');
  assert.equal(got.neck, false);
  assert.match(got.hud, /\n\?horizon=-50 is outside 0 to 100 ms; using 0 ms/);
  assert.match(got.hud, /\n\?neck=true: use 1 or 0; using 0/);
  const vis = await browser.newPage();
  await vis.goto(`${server.base}/visualizer.html?mode=9`);
  await untilStatus(vis, /unknown \?mode=9 \(use 0-7 or none\); no mode sent/, 'the visualizer says ?mode=9 is unknown');
  await render.close();
  await vis.close();
});

test('render page: ?neck ?lens ?k1 ?k2 ?source ?predict ?horizon ?ui are applied; K1/K2/horizon keys and toolbar buttons', async () => {
  const ack = tap.next((m) => m === '# mode: 2 THREED', 10000, 'THREED');
  tap.send('2');
  await ack;
  const page = await browser.newPage();
  await page.goto(`${server.base}/render.html?neck=1&lens=1&k1=0.5&k2=0.1&source=QC&predict=0&horizon=20&ui=0&mode=none`);
  await until(page, () => window.vrduinoRender?.samples > 20, null, 'THREED lines followed');
  const got = await page.evaluate(() => {
    const r = window.vrduinoRender;
    return {
      neck: r.settings.neck, lens: r.settings.lens, k1: r.settings.k1, k2: r.settings.k2,
      source: r.pose.source, predict: r.pose.predict, extra: r.pose.extraHorizonMs, line: r.lastLine,
      toolbarHidden: document.getElementById('toolbar').classList.contains('hidden'),
      hud: document.getElementById('hud').textContent,
    };
  });
  assert.deepEqual({ ...got, line: undefined, hud: undefined },
    { neck: true, lens: true, k1: 0.5, k2: 0.1, source: 'QC', predict: false, extra: 20, line: undefined, toolbarHidden: true, hud: undefined });
  assert.match(got.line, /^QC /, 'the QC lines of THREED are followed');
  assert.match(got.hud, /neck model on · lens distortion K1 0\.50 K2 0\.10 · /);

  const settingsAfter = async (keys) => {
    for (const k of keys) await page.keyboard.press(k);
    return page.evaluate(() => {
      const r = window.vrduinoRender;
      return [r.settings.k1, r.settings.k2, r.pose.extraHorizonMs];
    });
  };
  assert.deepEqual(await settingsAfter(['[']), [0.48, 0.1, 20]);
  assert.deepEqual(await settingsAfter(["'"]), [0.48, 0.12, 20]);
  assert.deepEqual(await settingsAfter([';', ';']), [0.48, 0.08, 20]);
  assert.deepEqual(await settingsAfter(['-']), [0.48, 0.08, 15]);
  assert.deepEqual(await settingsAfter(['=', '=']), [0.48, 0.08, 25]);
  assert.deepEqual(await settingsAfter(['-', '-', '-', '-', '-', '-']), [0.48, 0.08, 0], 'the extra horizon stops at 0');
  await page.keyboard.press('u'); // the toolbar back
  assert.equal(await page.evaluate(() => document.getElementById('toolbar').classList.contains('hidden')), false);
  for (const id of ['neck', 'lens', 'predict', 'source']) await page.click(`#${id}`);
  const toggled = await page.evaluate(() => {
    const r = window.vrduinoRender;
    return { neck: r.settings.neck, lens: r.settings.lens, predict: r.pose.predict, source: r.pose.source };
  });
  assert.deepEqual(toggled, { neck: false, lens: false, predict: true, source: 'QH' });
  await page.waitForTimeout(200);
  assert.match(await page.evaluate(() => document.getElementById('hud').textContent), /neck model off · plain stereo · /);
  // The toolbar's board buttons send their command.
  const qcAck = tap.next((m) => m === '# mode: 5 QC', 10000, 'the QC button sent 5');
  await page.click('button[data-cmd="5"]');
  await qcAck;
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the flatland plot draws each angle at its value on the page\'s canvas, the range grows to fit', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/probe.html`);
  const colours = await page.evaluate(async () => {
    const { FlatPlot } = await import('/js/flat-plot.js');
    const canvas = document.createElement('canvas');
    canvas.style.cssText = 'position:fixed;left:0;top:0;width:400px;height:216px';
    document.body.append(canvas);
    const plot = new FlatPlot(canvas, { windowS: 10 });
    const px = (x, y) => Array.from(canvas.getContext('2d').getImageData(x * devicePixelRatio, y * devicePixelRatio, 1, 1).data.slice(0, 3));
    // h = 216: y(v) = 108 − v / range · 100.
    for (let t = 0; t <= 10000; t += 100) plot.add(t, [45, 0, -45]);
    plot.add(10000, [Number.NaN, 0, 0]); // not finite: not plotted
    plot.draw(10000);
    const first = { gyr: px(200, 58), acc: px(200, 108), comp: px(200, 158), samples: plot.samples.length };
    // A sample of −180°: the range is 180, so 45° is drawn at 108 − 25.
    plot.add(10050, [45, 0, -180]);
    plot.draw(10050);
    const grown = { gyr: px(200, 83), old: px(200, 58), samples: plot.samples.length };
    plot.add(30000, [0, 0, 0]); // the window (10 s) moved on: only this sample is left
    return { first, grown, samples: plot.samples.length };
  });
  const near = (c, rgb, what) => assert.ok(c.every((v, i) => Math.abs(v - rgb[i]) < 40), `${what}: ${c} ≈ ${rgb}`);
  near(colours.first.gyr, [0xe5, 0x39, 0x35], 'gyr at 45°');
  near(colours.first.acc, [0x43, 0xa0, 0x47], 'acc at 0°');
  near(colours.first.comp, [0x1e, 0x88, 0xe5], 'comp at −45°');
  assert.equal(colours.first.samples, 101, 'the NaN sample is not kept; the window holds 10 s');
  near(colours.grown.gyr, [0xe5, 0x39, 0x35], 'gyr at 45° of ±180°');
  assert.ok(!colours.grown.old.every((v, i) => Math.abs(v - [0xe5, 0x39, 0x35][i]) < 40), 'nothing left where 45° of ±90° was');
  assert.equal(colours.grown.samples, 101, 'the oldest sample left the window');
  assert.equal(colours.samples, 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('status line: mode, dropped lines, last message; the board unplugged, the bridge restarted: the page reconnects by itself', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/visualizer.html?mode=none`);
  await until(page, () => window.vrduinoVisualizer?.connection.board === 'connected', null, 'board connected');
  const ack = tap.next((m) => m === '# mode: 5 QC', 10000, 'QC');
  tap.send('5');
  await ack;
  await untilStatus(page, /^board: connected · \d+ samples\/s \(\d+ lines\/s\) · mode 5 QC · “mode: 5 QC”$/, 'mode 5 and its acknowledgement');
  board.writeRaw('not a protocol line\n# note: hello\n');
  await untilStatus(page, / · mode 5 QC · dropped 1 · “note: hello”$/, 'a dropped line and the message');
  // INFO: the magnetometer shows; the board unplugged: it is forgotten, the page is offline.
  const infoAck = tap.next((m) => m === '# mode: 0 INFO', 10000, 'INFO');
  tap.send('0');
  await infoAck;
  await untilStatus(page, / · mode 0 INFO · board filters 1000 samples\/s · magnetometer: none/, 'INFO status');
  await board.stop();
  await pty.stop();
  const gone = await untilStatus(page, /^board: disconnected /, 'board disconnected');
  assert.doesNotMatch(gone, /magnetometer|board filters/, 'what INFO said of the unplugged board is forgotten');
  assert.match(gone, / · mode \? /, 'and its mode: a board that comes back starts in its start-up mode');
  assert.equal(await page.evaluate(() => document.querySelector('button[data-cmd="0"]').classList.contains('on')), false,
    'no mode button lit for a board that is gone');
  assert.ok(await page.evaluate(() => document.getElementById('status').classList.contains('offline')));

  const { port } = server;
  await server.stop();
  await untilStatus(page, /^bridge: not connected \(retrying\)$/, 'bridge down');
  pty = await startPtyPair(dir, { boardName: 'board2', hostName: 'host2' });
  board = new FakeBoard({ path: pty.boardPath, rateHz: 100, mode: 5 });
  await board.open();
  board.start();
  server = await startServer(['--http-port', String(port), '--port', pty.hostPath]);
  await untilStatus(page, /^board: connected · \d+ samples\/s \(\d+ lines\/s\) · mode 5 QC/, 'reconnected to the restarted bridge');
  const updates = await page.evaluate(() => window.vrduinoVisualizer.twins().QC.updates);
  await until(page, (n) => window.vrduinoVisualizer.twins().QC.updates > n + 20, updates, 'QC lines after the restart');
  assert.ok(!(await statusText(page)).includes('dropped'), 'the new bridge dropped nothing');
  assert.deepEqual(page.errors.filter((e) => !/WebSocket|ERR_CONNECTION_REFUSED/.test(e)), []);
  await page.close();
});

test('visualizer: the keys its buttons name (0-7, r, b, m) reach the board; other keys do not', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/visualizer.html?mode=none`);
  await until(page, () => window.vrduinoVisualizer?.connection.board === 'connected', null, 'board connected');
  const before = board.received.length;
  for (const key of ['r', 'x', '1', 'b', 'q']) await page.keyboard.press(key);
  const deadline = Date.now() + 5000;
  while (board.received.length - before < 3 && Date.now() < deadline) await page.waitForTimeout(50);
  assert.deepEqual(board.received.slice(before), ['r', '1', 'b']);
  await page.close();
});

test('visualizer on HEAD lines: the head tracker twin shows their QH, the complementary twin their QC', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/visualizer.html?mode=7`);
  await until(page, () => window.vrduinoVisualizer?.connection.mode === 7 && window.vrduinoVisualizer.twins().QH.updates > 20, null, 'HEAD lines applied');
  const snap = await page.evaluate(() => ({ line: window.vrduinoVisualizer.lastLine, twins: window.vrduinoVisualizer.twins() }));
  assert.match(snap.line, /^HEAD /);
  const v = snap.line.split(' ').slice(1).map(Number);
  const unit = (q) => { const n = Math.hypot(...q); return q.map((x) => x / n); };
  const close = (a, b, what) => assert.ok(a.every((x, i) => Math.abs(x - b[i]) < 1e-6), `${what}: ${a} vs ${b}`);
  close(snap.twins.QH.streamed, unit(v.slice(1, 5)), 'QH twin = the line\'s head tracker');
  close(snap.twins.QC.streamed, unit(v.slice(5, 9)), 'QC twin = the line\'s complementary filter');
  // HEAD lines carry no QG and no EA: those twins say so instead of showing a frozen pose as current.
  await until(page, () => window.vrduinoVisualizer.twins().QG.label.endsWith('(not streamed now)'), null, 'QG labelled not streamed');
  const labels = await page.evaluate(() => Object.fromEntries(Object.entries(window.vrduinoVisualizer.twins()).map(([k, t]) => [k, t.label])));
  assert.deepEqual(labels, { QG: 'gyro · QG (not streamed now)', EA: 'accel · EA (not streamed now)', QC: 'comp · QC', QH: 'head tracker · QH' });
  assert.deepEqual(page.errors, []);
  await page.close();
});
