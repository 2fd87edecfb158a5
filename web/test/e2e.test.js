// End to end in headless Chromium: board on a pty → bridge (web/server.js) → WebSocket → each page.
// The board is the virtual VRduino (build/vrduino-sim, or $VRDUINO_SIM_BIN) when it is built,
// otherwise the fake board of helpers/ on a socat pty; VRDUINO_E2E_BOARD=fake|sim forces one.
// Checks that the pages apply the streamed orientations, that the render page's view follows the
// board and its keys work, and saves screenshots (those of docs/screenshots/ when asked) after pixel checks.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, mkdtempSync, rmSync, statSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startPtyPair } from './helpers/pty-pair.js';
import { FakeBoard } from './helpers/fake-board.js';
import { startServer } from './helpers/server-process.js';
import { launchBrowser, waitInPage } from './helpers/browser.js';
import { connectClient } from './helpers/ws-client.js';
import { angleBetween, multiply, normalize, headingRad } from '../shared/quaternion.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));
// Screenshots go to build/screenshots (not tracked); the README's are refreshed with
// VRDUINO_SCREENSHOT_DIR=docs/screenshots npm test.
const SHOTS = process.env.VRDUINO_SCREENSHOT_DIR
  ? path.resolve(process.env.VRDUINO_SCREENSHOT_DIR) : path.join(REPO, 'build', 'screenshots');
const SIM_BIN = process.env.VRDUINO_SIM_BIN ?? path.join(REPO, 'build', 'vrduino-sim');
const choice = process.env.VRDUINO_E2E_BOARD ?? 'auto';
const useSim = choice === 'sim' || (choice === 'auto' && existsSync(SIM_BIN));
const DEG = Math.PI / 180;

let dir; let pty; let board; let server; let browser; let tap;

before(async () => {
  dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-e2e-'));
  if (useSim) {
    server = await startServer(['--sim', '--sim-bin', SIM_BIN]);
  } else {
    pty = await startPtyPair(dir);
    board = new FakeBoard({ path: pty.boardPath, rateHz: 100, mode: 2 });
    await board.open();
    board.start();
    server = await startServer(['--port', pty.hostPath]);
  }
  tap = await connectClient(server.wsUrl); // sees the same stream as the pages
  browser = await launchBrowser({ width: 960, height: 540 });
  mkdirSync(SHOTS, { recursive: true });
});

after(async () => {
  await tap?.close();
  await browser?.close();
  await server?.stop();
  await board?.stop();
  await pty?.stop();
  rmSync(dir, { recursive: true, force: true });
});

// Polls fn in the page until it returns a truthy value.
const until = (page, fn, arg, what, ms = 20000) =>
  waitInPage(page, fn, arg, what, { ms, describe: () => `server: ${server.stderr.slice(-2000)}` });

// Counts canvas pixels that differ from the background colour (read back from the WebGL canvas).
function countForeground(page, selector, background) {
  return page.evaluate(([sel, bg]) => {
    const src = document.querySelector(sel);
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0; let saturated = 0; const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const diff = Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]);
      if (diff > 30) { n += 1; colours.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4)); }
      // Strongly coloured pixels: the boards and teapots, not the grey background or grid.
      if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) saturated += 1;
    }
    return { foreground: n, saturated, total: c.width * c.height, colours: colours.size };
  }, [selector, background]);
}

// Resolves after the page has drawn two more frames (key effects show in the next frame).
const nextFrames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

const parseQuat = (text) => normalize(text.trim().split(' ').slice(1, 5).map(Number));

test('visualizer: twins follow the streamed quaternions, buttons change the mode, screenshot', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/visualizer.html?preserve=1`);
  await until(page, () => window.vrduinoVisualizer?.twins().QC.updates > 20, null, 'QC lines applied');
  // Atomically: the page's last QC line and its complementary twin.
  const snap = await page.evaluate(() => {
    const s = window.vrduinoVisualizer;
    return { last: s.lastQC, twins: s.twins(), status: document.getElementById('status').textContent };
  });
  assert.ok(snap.last, 'the page saw a QC line');
  assert.ok(tap.messages.includes(snap.last), 'the page\'s last QC line came from the board stream');
  const lineQ = parseQuat(snap.last);
  assert.ok(angleBetween(snap.twins.QC.streamed, lineQ) < 1e-6, `twin QC ${snap.twins.QC.streamed} == line ${lineQ}`);
  // Displayed turned 180° about y: R_y(180°) ⊗ q.
  assert.ok(angleBetween(snap.twins.QC.displayed, multiply([0, 0, 1, 0], lineQ)) < 1e-6, 'shown turned 180° about y');
  for (const k of ['QG', 'EA', 'QH']) assert.ok(snap.twins[k].updates > 5, `${k} twin driven`);
  assert.match(snap.status, /board: connected · \d+ samples\/s \(\d+ lines\/s\) · mode 2 THREED/);
  const rates = await until(page, () => {
    const c = window.vrduinoVisualizer.connection;
    return c.sampleRate > 20 && [c.sampleRate, c.rate];
  }, null, 'a sample rate in the status');
  assert.ok(rates[0] > 20 && rates[1] >= 3 * rates[0], `samples/s ${rates[0]}, lines/s ${rates[1]} (4 lines a sample)`);

  const flatAck = tap.next((m) => m === '# mode: 1 FLAT', 20000, 'FLAT acknowledged');
  await page.click('button[data-cmd="1"]');
  await flatAck.catch((e) => {
    throw new Error(`${e.message}; messages: ${tap.messages.filter((m) => m.startsWith('#') && !m.startsWith('# bridge')).join(' | ')}`);
  });
  await until(page, () => window.vrduinoVisualizer.connection.mode === 1 && window.vrduinoVisualizer.flatSamples() > 20,
    null, 'FLAT lines plotted');
  // INFO: the status line shows the board's magnetometer as its MAG line says (the virtual board
  // has an uncalibrated AK8963, the fake board none).
  const infoAck = tap.next((m) => m === '# mode: 0 INFO', 20000, 'INFO acknowledged');
  await page.click('button[data-cmd="0"]');
  await infoAck;
  const magStatus = await until(page, () => {
    const t = document.getElementById('status').textContent;
    return /magnetometer/.test(t) && t;
  }, null, 'the magnetometer in the status');
  const magLines = tap.messages.filter((m) => m.startsWith('MAG: '));
  assert.ok(magLines.length > 0, 'the board sent MAG lines');
  const shown = magLines.some((m) => {
    const [, state, norm, dip] = m.split(' ');
    return state === 'none' ? magStatus.includes('magnetometer: none')
      : magStatus.includes(`magnetometer ${state}: ${Number(norm).toFixed(2)} µT, dip ${Number(dip).toFixed(2)}°`);
  });
  assert.ok(shown, `status "${magStatus}" shows one of the board's lines ${magLines.slice(-3).join(' | ')}`);
  if (useSim) {
    assert.match(magStatus, /magnetometer uncalibrated: \d+\.\d\d µT, dip -?\d+\.\d\d° \(heading from the gyro only; send m to calibrate\)/);
  } else {
    assert.match(magStatus, /magnetometer: none \(heading from the gyro only\)/);
  }
  const threedAck = tap.next((m) => m === '# mode: 2 THREED', 20000, 'THREED acknowledged');
  await page.click('button[data-cmd="2"]');
  await threedAck;
  await until(page, () => window.vrduinoVisualizer.connection.mode === 2, null, 'back in THREED');
  await page.waitForTimeout(500);

  const pixels = await countForeground(page, '#view canvas', [0x1b, 0x21, 0x29]);
  assert.ok(pixels.foreground > 0.01 * pixels.total, `twins drawn: ${JSON.stringify(pixels)}`);
  assert.ok(pixels.colours > 8, `several colours (boards, axes): ${pixels.colours}`);
  assert.ok(pixels.saturated > 0.01 * pixels.total, `coloured boards: ${JSON.stringify(pixels)}`);
  const file = path.join(SHOTS, 'visualizer.png');
  await page.screenshot({ path: file });
  assert.ok(statSync(file).size < 300 * 1024, 'screenshot below 300 KB');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('render page: view follows the board (QH by default, QC on s), h moves the eyes, lens mode, screenshots', async () => {
  const page = await browser.newPage();
  // The visualizer left the board in THREED, a mode the page does not override; ?mode=7 is the
  // user asking for HEAD (test/e2e-render-mount.test.js checks the page's own rule).
  const headAck = tap.next((m) => m === '# mode: 7 HEAD', 20000, 'the page asked for HEAD lines');
  await page.goto(`${server.base}/render.html?preserve=1&mode=7`);
  await headAck;
  await until(page, () => window.vrduinoRender?.samples > 20 && window.vrduinoRender.frames > 3, null, 'HEAD lines applied');

  // The view matrix changes when the board turns.
  const first = await page.evaluate(() => window.vrduinoRender.views.left.slice());
  const turned = await until(page, (v0) => {
    const v = window.vrduinoRender.views.left;
    // rotation difference from the upper 3×3 blocks: trace of R0ᵀ R
    let tr = 0;
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) tr += v0[c * 4 + r] * v[c * 4 + r];
    const angle = Math.acos(Math.max(-1, Math.min(1, (tr - 1) / 2))) * 180 / Math.PI;
    return angle > 3 ? angle : false;
  }, first, 'the view turned with the board', 30000);
  assert.ok(turned > 3);

  // Without prediction the view shows exactly the last line's QH, then after 's' its QC, as the
  // head of the course's front mount: Ry(180°) ⊗ q ⊗ Ry(180°)⁻¹.
  await page.keyboard.press('p');
  for (const [source, slice] of [['QH', [2, 6]], ['QC', [6, 10]]]) { // after 'HEAD' and t
    if (source === 'QC') await page.keyboard.press('s');
    await nextFrames(page);
    const s = await page.evaluate(() => {
      const r = window.vrduinoRender;
      return { source: r.pose.source, line: r.lastLine, q: r.pose.orientationAt(performance.now()) };
    });
    assert.equal(s.source, source);
    const v = s.line.split(' ').map(Number);
    const head = multiply(multiply([0, 0, 1, 0], normalize(v.slice(...slice))), [0, 0, -1, 0]);
    assert.ok(angleBetween(s.q, head) < 1e-6, `${source} followed: ${s.q} vs ${s.line}: ${angleBetween(s.q, head)} ${JSON.stringify(s)}`);
  }
  await page.keyboard.press('s');
  await page.keyboard.press('p');

  // Without the neck model the eye centre stays at the viewer; with it (h), it swings with the head.
  // The eyes, the angle and the setting are read in one go, at a moment the head is turned by more
  // than 20° (the board keeps moving: a check first and a reading later can see a smaller angle).
  const eyesTurnedBy20 = (neck) => until(page, (wanted) => {
    const r = window.vrduinoRender;
    const angle = 2 * Math.acos(Math.min(1, Math.abs(r.orientation[0]))) * 180 / Math.PI;
    if (r.settings.neck !== wanted || !(angle > 20)) return false;
    const c = [0, 1, 2].map((i) => (r.eyes.left[i] + r.eyes.right[i]) / 2);
    return { centre: c, angle, neck: r.settings.neck };
  }, neck, `the head turned by more than 20° (neck model ${neck ? 'on' : 'off'})`, 60000);
  const plain = await eyesTurnedBy20(false);
  await page.keyboard.press('h');
  await nextFrames(page);
  const neck = await eyesTurnedBy20(true);
  const viewer = [0, 0, 600];
  const dist = (a) => Math.hypot(a[0] - viewer[0], a[1] - viewer[1], a[2] - viewer[2]);
  assert.equal(plain.neck, false);
  assert.equal(neck.neck, true);
  assert.ok(dist(plain.centre) < 1e-6, `no neck model: eye centre at the viewer (${plain.centre})`);
  assert.ok(dist(neck.centre) > 20, `neck model: the eyes moved by ${dist(neck.centre)} mm at ${neck.angle}°`);
  // Bounded by the neck model's reach: |eye − viewer| ≤ 2·|(0, neck, −head)|.
  assert.ok(dist(neck.centre) < 2 * Math.hypot(200, 200) + 1e-6);

  // Re-centre (prediction off, so the shown orientation is the last sample's): the heading is then
  // straight ahead (pitch and roll stay); the board keeps moving, by at most its turn rate times the
  // time since the key. Then freeze the view (f) so the pixel checks and the screenshot see the
  // re-centred view.
  await page.keyboard.press('p');
  const pressedAt = Date.now();
  await page.keyboard.press('r');
  await nextFrames(page);
  const centred = await page.evaluate(() => window.vrduinoRender.orientation);
  const bound = 3 + 200 * (Date.now() - pressedAt) / 1000;
  const offCentre = Math.abs(headingRad(centred)) / DEG;
  assert.ok(offCentre < bound, `re-centred (heading ${offCentre}° < ${bound}°)`);
  await page.keyboard.press('f');
  await page.keyboard.press('r'); // while frozen: the view's heading is exactly straight ahead
  await nextFrames(page);
  const frozen = await page.evaluate(() => window.vrduinoRender.orientation);
  assert.ok(Math.abs(headingRad(frozen)) < 1e-9, `frozen and re-centred: heading ${headingRad(frozen) / DEG}°`);
  await page.waitForTimeout(300);
  assert.deepEqual(await page.evaluate(() => window.vrduinoRender.orientation), frozen, 'f holds the view');
  const bg = [0x15, 0x19, 0x1e];
  const plainPixels = await countForeground(page, '#stage canvas', bg);
  assert.ok(plainPixels.foreground > 0.03 * plainPixels.total, `scene drawn: ${JSON.stringify(plainPixels)}`);
  assert.ok(plainPixels.saturated > 0.02 * plainPixels.total, `teapots in view: ${JSON.stringify(plainPixels)}`);
  await page.screenshot({ path: path.join(SHOTS, 'render.png') });

  await page.keyboard.press('l');
  await page.keyboard.press(']');
  await page.waitForTimeout(400);
  const lens = await page.evaluate(() => window.vrduinoRender.settings);
  assert.equal(lens.lens, true);
  assert.ok(Math.abs(lens.k1 - 0.36) < 1e-9, `K1 raised by ] (${lens.k1})`);
  // Pre-distortion shrinks the image toward each lens centre and blacks out the corners.
  const corners = await page.evaluate(() => {
    const src = document.querySelector('#stage canvas');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const px = (x, y) => Array.from(ctx.getImageData(x, y, 1, 1).data.slice(0, 3));
    return [px(2, 2), px(c.width - 3, c.height - 3), px(c.width / 2 - 3, 2)];
  });
  for (const p of corners) assert.deepEqual(p, [0, 0, 0], 'corner outside the warped image is black');
  const lensPixels = await countForeground(page, '#stage canvas', [0, 0, 0]);
  assert.ok(lensPixels.foreground > 0.2 * lensPixels.total, `warped eyes drawn: ${JSON.stringify(lensPixels)}`);
  assert.ok(lensPixels.saturated > 0.01 * lensPixels.total, `teapots in the warped view: ${JSON.stringify(lensPixels)}`);
  await page.screenshot({ path: path.join(SHOTS, 'render-lens.png') });
  for (const f of ['render.png', 'render-lens.png']) assert.ok(statSync(path.join(SHOTS, f)).size < 300 * 1024, f);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('visualizer: a mode someone chose is left alone when the page is opened again', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/visualizer.html`);
  const flatAck = tap.next((m) => m === '# mode: 1 FLAT', 20000, 'FLAT acknowledged');
  await until(page, () => window.vrduinoVisualizer?.connection.board === 'connected', null, 'board connected');
  await page.click('button[data-cmd="1"]');
  await flatAck;
  await page.reload();
  await until(page, () => window.vrduinoVisualizer?.flatSamples() > 20, null, 'FLAT lines plotted after the reload');
  // Longer than the rule's 2 s wait: the page must not have asked for THREED.
  await page.waitForTimeout(3000);
  const seen = await page.evaluate(() => ({
    mode: window.vrduinoVisualizer.connection.mode, requests: window.vrduinoVisualizer.modeRequest.requests,
  }));
  assert.equal(seen.requests, 0, 'no mode request over a chosen FLAT');
  assert.equal(seen.mode, 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});
