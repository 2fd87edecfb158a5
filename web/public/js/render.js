// Render page: the stereo teapot scene seen from the tracked head. The view matrices come from
// whatever quaternion the board streams (shared/head-pose.js): HEAD lines → the chosen filter (QH,
// the recommended tracker, by default; QC on s), predicted to the frame time from the line's angular
// rate; QH/QC lines of THREED or QC mode → that line, without prediction. The board's orientation is
// turned into the head's by the board mounting (shared/board-mounting.js; default the course's front
// mount). With the head-and-neck model the eyes rotate about a neck pivot. Plain side-by-side stereo
// or lens pre-distortion per eye. The page asks for HEAD lines only while the board shows its
// start-up mode (shared/head-mode-request.js); it never switches a mode someone chose.
//
// Keys: r re-centre the heading · h neck model · l lens distortion · [ ] K1 −/+ · ; ' K2 −/+ ·
//       s source QH/QC · p prediction · - = extra prediction horizon −/+ 5 ms · f freeze the view ·
//       u hide the toolbar · 0-7 stream mode of the board (7 HEAD, 5 QC)
// URL:  ?mount=front|hand (board on the HMD's front facing forward, the default; or board axes =
//       head axes) ?source=QC ?predict=0 ?horizon=MS (extra, added to the sample's age) ?neck=1
//       ?lens=1 ?k1=K ?k2=K ?mode=none (never send a mode) ?mode=N (send mode N on connect)
//       ?ui=0 ?probe=N (benchmark) ?aa=0 (no antialiasing) ?preserve=1 (keep the drawing buffer)

import { BridgeConnection } from './connection.js';
import { createTeapotScene, VIEWER_POSITION_MM } from './teapot-scene.js';
import { StereoView } from './stereo-view.js';
import { displayParameters as P } from '/shared/display-parameters.js';
import {
  computeViewTransformFromQuaternion, computeViewTransformFromQuaternionWithHeadNeckModel,
  computeEyeFrustum, perspectiveFromFrustum, eyeOffset, eyePositionFromView,
} from '/shared/view-transform.js';
import { HeadPose, withoutHeading } from '/shared/head-pose.js';
import { HeadModeRequest } from '/shared/head-mode-request.js';
import { DEFAULT_MOUNTING, mountingByName, mountingNames } from '/shared/board-mounting.js';
import { UrlOptions } from '/shared/url-options.js';

// A URL value the page cannot use is said on the HUD (options.errors), not dropped.
const options = new UrlOptions(location.search);
const MAX_HORIZON_MS = 100; // HeadPose's limit, also where the = key stops

const settings = {
  neck: options.flag('neck', false),
  lens: options.flag('lens', false),
  k1: options.number('k1', P.distortionK1),
  k2: options.number('k2', P.distortionK2),
  frozen: false, // hold the current view (inspect it, take a screenshot) while the board moves on
};
const mountName = options.params.get('mount');
const mounting = mountName === null ? DEFAULT_MOUNTING : mountingByName(mountName) ?? DEFAULT_MOUNTING;
const mountError = mountName !== null && !mountingByName(mountName)
  ? `unknown ?mount=${mountName} (use ${mountingNames().join(', ')}); using ${DEFAULT_MOUNTING.name}` : null;
const pose = new HeadPose({
  mounting,
  source: options.choice('source', ['QH', 'QC'], 'QH'),
  predict: options.flag('predict', true),
  extraHorizonMs: options.number('horizon', 0, { min: 0, max: MAX_HORIZON_MS, unit: 'ms' }),
  maxHorizonMs: MAX_HORIZON_MS,
});

const scene = createTeapotScene();
const stereo = new StereoView(document.getElementById('stage'), P, {
  antialias: options.flag('aa', true),
  preserveDrawingBuffer: options.flag('preserve', false),
});
const projections = { left: perspectiveFromFrustum(computeEyeFrustum('left', P)), right: perspectiveFromFrustum(computeEyeFrustum('right', P)) };

// ?mode=N is the user's choice, sent on connect; without it the page asks for HEAD only while the
// board shows its start-up mode; ?mode=none never sends a mode.
const { explicit: explicitMode, automatic: automaticMode } = options.streamMode();
const modeRequest = new HeadModeRequest({ enabled: automaticMode });
const connection = new BridgeConnection({
  onOpen: () => {
    if (explicitMode !== null) connection.send(explicitMode);
  },
  onLine: (line, arrivalMs) => {
    modeRequest.observe(line);
    if (pose.update(line, arrivalMs)) {
      state.lastLine = line.line;
      state.samples += 1;
    }
  },
});

// State for the HUD and for the end-to-end test / benchmark.
const state = {
  settings, pose, connection, mounting, modeRequest, lastLine: null, samples: 0, frames: 0,
  views: { left: null, right: null }, eyes: { left: null, right: null }, orientation: null,
  appliedAgeMs: [], // per frame: age of the shown sample (frame time − sample time), with ?probe
};
window.vrduinoRender = state;

const actions = {
  recenter: () => {
    pose.recenter();
    // A frozen view shows the new centre: its own heading removed.
    if (settings.frozen && state.orientation) state.orientation = withoutHeading(state.orientation);
  },
  neck: () => { settings.neck = !settings.neck; },
  lens: () => { settings.lens = !settings.lens; },
  source: () => pose.setSource(pose.source === 'QH' ? 'QC' : 'QH'),
  predict: () => { pose.predict = !pose.predict; },
};
const keys = {
  r: actions.recenter, h: actions.neck, l: actions.lens, s: actions.source, p: actions.predict,
  '[': () => { settings.k1 = round2(settings.k1 - 0.02); }, ']': () => { settings.k1 = round2(settings.k1 + 0.02); },
  ';': () => { settings.k2 = round2(settings.k2 - 0.02); }, "'": () => { settings.k2 = round2(settings.k2 + 0.02); },
  '-': () => { pose.extraHorizonMs = Math.max(0, pose.extraHorizonMs - 5); },
  '=': () => { pose.extraHorizonMs = Math.min(pose.maxHorizonMs, pose.extraHorizonMs + 5); },
  f: () => { settings.frozen = !settings.frozen; },
  ...Object.fromEntries(['0', '1', '2', '3', '4', '5', '6', '7'].map((m) => [m, () => connection.send(m)])),
  u: () => document.getElementById('toolbar').classList.toggle('hidden'),
};
function round2(v) { return Math.round(v * 100) / 100; }
window.addEventListener('keydown', (e) => {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const action = keys[e.key];
  if (action) { action(); e.preventDefault(); }
});
for (const id of Object.keys(actions)) document.getElementById(id).addEventListener('click', actions[id]);
for (const b of document.querySelectorAll('button[data-cmd]')) b.addEventListener('click', () => connection.send(b.dataset.cmd));
if (!options.flag('ui', true)) document.getElementById('toolbar').classList.add('hidden');

setInterval(() => {
  const command = modeRequest.poll(performance.now(), connection.open && connection.board === 'connected');
  if (command !== null) connection.send(command);
}, 100);

function resize() { stereo.setSize(window.innerWidth, window.innerHeight); }
window.addEventListener('resize', resize);
resize();

const hud = document.getElementById('hud');
const statusEl = document.getElementById('status');
const probe = connection.probe;

function frame() {
  requestAnimationFrame(frame);
  const now = performance.now();
  const q = settings.frozen && state.orientation ? state.orientation : pose.orientationAt(now);
  state.orientation = q;
  for (const eye of ['left', 'right']) {
    const offset = eyeOffset(eye, P);
    const view = settings.neck
      ? computeViewTransformFromQuaternionWithHeadNeckModel(q, offset, VIEWER_POSITION_MM, P.neckLengthMm, P.headLengthMm)
      : computeViewTransformFromQuaternion(q, offset, VIEWER_POSITION_MM);
    stereo.setEye(eye, view, projections[eye]);
    state.views[eye] = view;
    state.eyes[eye] = eyePositionFromView(view);
  }
  stereo.render(scene, settings);
  state.frames += 1;
  if (probe && pose.sample && pose.sample.boardUs !== null) {
    state.appliedAgeMs.push(now - pose.clock.toLocalMs(pose.sample.boardUs));
    if (state.appliedAgeMs.length > probe.capacity) state.appliedAgeMs.shift();
  }
  statusEl.textContent = connection.statusText();
  statusEl.classList.toggle('offline', !connection.open || connection.board !== 'connected');
  document.getElementById('neck').classList.toggle('on', settings.neck);
  document.getElementById('lens').classList.toggle('on', settings.lens);
  document.getElementById('predict').classList.toggle('on', pose.predict);
  document.getElementById('source').textContent = `source: ${pose.source} (s)`;
  const horizon = pose.horizonS(now) * 1000;
  const hint = modeRequest.hint(now);
  hud.textContent = `${settings.frozen ? 'FROZEN (f) · ' : ''}${pose.describe(now)}`
    + (pose.predictingAt(now) ? ` ${horizon.toFixed(1)} ms (+${pose.extraHorizonMs} ms extra)` : '')
    + ` · ${connection.rate} lines/s\n`
    + `mount: ${mounting.description}${mountName === null ? ' (?mount=hand for board axes = head axes)' : ''}\n`
    + `neck model ${settings.neck ? 'on' : 'off'}`
    + ` · ${settings.lens ? `lens distortion K1 ${settings.k1.toFixed(2)} K2 ${settings.k2.toFixed(2)}` : 'plain stereo'}`
    + ' · r re-centres the heading'
    + (hint ? `\n${hint}` : '') + [mountError, ...options.errors].filter(Boolean).map((e) => `\n${e}`).join('');
}
frame();
