// Visualizer page: digital twins driven by QG (gyro only), EA (accelerometer only, Euler 'YXZ'),
// QC (course complementary filter) and QH (recommended head tracker, also from HEAD lines), a live
// flatland plot of the FLAT angles, a status line and buttons for the board's commands, and the
// magnetometer calibration's progress (magcal-panel.js).

import * as THREE from 'three';
import { BridgeConnection } from './connection.js';
import { createTwin, setTwinQuaternion, setTwinEuler } from './twin.js';
import { FlatPlot } from './flat-plot.js';
import { HeadModeRequest, VISUALIZER_WAIT_MS } from '/shared/head-mode-request.js';
import { UrlOptions } from '/shared/url-options.js';
import { MagCalPanel } from './magcal-panel.js';

// A URL value the page cannot use is said on the status line (options.errors), not dropped.
const options = new UrlOptions(location.search);
const view = document.getElementById('view');
const statusEl = document.getElementById('status');

// ?preserve=1 keeps the drawing buffer readable (pixel checks in tests); ?aa=0 turns antialiasing off.
const renderer = new THREE.WebGLRenderer({
  antialias: options.flag('aa', true), preserveDrawingBuffer: options.flag('preserve', false),
});
renderer.setPixelRatio(devicePixelRatio);
view.prepend(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1b2129);
const camera = new THREE.PerspectiveCamera(70, 1, 1, 1000);
camera.position.set(0, 0, 120);
scene.add(new THREE.AmbientLight(0xffffff, 0.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(40, 80, 120);
scene.add(sun);

// Course layout: gyro, accelerometer, complementary at x = −50, 0, 50; the head tracker below.
const twins = {
  QG: createTwin({ scale: 4.5, color: 0x8e5a2b }),
  EA: createTwin({ scale: 4.5, color: 0x6a3d9a }),
  QC: createTwin({ scale: 4.5, color: 0x2e7d32 }),
  QH: createTwin({ scale: 4.5, color: 0x1565c0 }),
};
const layout = { QG: [-50, 16, 0], EA: [0, 16, 0], QC: [50, 16, 0], QH: [0, -36, 0] };
const names = {
  QG: 'gyro · QG', EA: 'accel · EA', QC: 'comp · QC', QH: 'head tracker · QH',
};
const labels = {};
// When each twin's line last came (performance.now() ms): a twin whose lines stopped (HEAD carries
// no QG or EA; FLAT, INFO carry no orientation) is labelled as not streamed rather than shown as
// if its frozen pose were current.
const lastUpdateMs = { QG: -Infinity, EA: -Infinity, QC: -Infinity, QH: -Infinity };
const STALE_TWIN_MS = 1000;
for (const [key, twin] of Object.entries(twins)) {
  twin.position.set(...layout[key]);
  scene.add(twin);
  const span = document.createElement('span');
  span.textContent = names[key];
  document.getElementById('labels').append(span);
  labels[key] = span;
}

const plot = new FlatPlot(document.getElementById('plot'));
const magcalPanel = new MagCalPanel(document.getElementById('magcal'));

// ?mode=N sends mode N whenever the page connects; ?mode=none sends nothing. By default the page asks
// for THREED only while the board is still in its start-up mode, never over a mode someone chose
// (the render page's rule, web/shared/head-mode-request.js).
const { explicit: explicitMode, automatic: automaticMode } = options.streamMode();
const modeRequest = new HeadModeRequest({ enabled: automaticMode, command: '2', waitMs: VISUALIZER_WAIT_MS });

const connection = new BridgeConnection({
  onOpen: () => {
    if (explicitMode !== null) connection.send(explicitMode);
  },
  onLine: (line, arrivalMs) => {
    modeRequest.observe(line);
    const v = line.values;
    switch (line.kind) {
      case 'QG': case 'QC': case 'QH': setTwinQuaternion(twins[line.kind], v); lastUpdateMs[line.kind] = arrivalMs; break;
      case 'EA': if (v.every(Number.isFinite)) setTwinEuler(twins.EA, v[0], v[1], v[2]); lastUpdateMs.EA = arrivalMs; break;
      case 'HEAD':
        setTwinQuaternion(twins.QH, v.slice(1, 5));
        setTwinQuaternion(twins.QC, v.slice(5, 9));
        lastUpdateMs.QH = lastUpdateMs.QC = arrivalMs;
        break;
      case 'FLAT': plot.add(arrivalMs, v); break;
      case 'MESSAGE': if (line.magcal) magcalPanel.update(line.magcal); break;
      default: break;
    }
    if (line.kind !== 'MESSAGE') state.lastLine = line.line;
    if (line.kind === 'QC') state.lastQC = line.line;
  },
});

// The buttons, and their keys as the labels say (0-7, r, b, m), as on the render page.
const commandButtons = new Map();
for (const button of document.querySelectorAll('button[data-cmd]')) {
  button.addEventListener('click', () => connection.send(button.dataset.cmd));
  commandButtons.set(button.dataset.cmd, button);
}
window.addEventListener('keydown', (e) => {
  if (e.ctrlKey || e.metaKey || e.altKey || !commandButtons.has(e.key)) return;
  connection.send(e.key);
  e.preventDefault();
});

// State for people (status line) and for the end-to-end test.
const state = {
  lastLine: null,
  lastQC: null,
  frames: 0,
  flatSamples: () => plot.samples.length,
  magcal: () => ({ state: magcalPanel.state, hidden: magcalPanel.element.hidden, text: magcalPanel.text.textContent,
    time: magcalPanel.timeBar.style.width, coverage: magcalPanel.coverageBar.style.width }),
  twins: () => Object.fromEntries(Object.entries(twins).map(([k, t]) => [k, {
    streamed: t.userData.streamed, displayed: [t.quaternion.w, t.quaternion.x, t.quaternion.y, t.quaternion.z],
    updates: t.userData.updates, label: labels[k].textContent,
  }])),
  connection,
  modeRequest,
};
window.vrduinoVisualizer = state;

function resize() {
  const w = view.clientWidth;
  const h = view.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

const projected = new THREE.Vector3();
function frame() {
  requestAnimationFrame(frame);
  renderer.render(scene, camera);
  const nowMs = performance.now();
  for (const [key, twin] of Object.entries(twins)) {
    const stale = nowMs - lastUpdateMs[key] > STALE_TWIN_MS;
    const text = stale ? `${names[key]} (not streamed now)` : names[key];
    if (labels[key].textContent !== text) labels[key].textContent = text;
    labels[key].classList.toggle('stale', stale);
    projected.copy(twin.position).add(new THREE.Vector3(0, -16, 0)).project(camera);
    labels[key].style.left = `${((projected.x + 1) / 2) * view.clientWidth}px`;
    labels[key].style.top = `${((1 - projected.y) / 2) * view.clientHeight}px`;
  }
  plot.draw(performance.now());
  const command = modeRequest.poll(performance.now(), connection.open && connection.board === 'connected');
  if (command !== null) connection.send(command);
  const hint = modeRequest.hint(performance.now());
  statusEl.textContent = connection.statusText() + (hint && connection.board === 'connected' ? ` · ${hint}` : '')
    + options.errors.map((e) => ` · ${e}`).join('');
  statusEl.classList.toggle('offline', !connection.open || connection.board !== 'connected');
  for (const b of document.querySelectorAll('button[data-cmd]')) {
    b.classList.toggle('on', /^\d$/.test(b.dataset.cmd) && Number(b.dataset.cmd) === connection.mode);
  }
  state.frames += 1;
}
frame();
