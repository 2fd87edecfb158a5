// View matrices of the render page against independent references: plain geometry and three.js'
// own Matrix4.compose / makeRotationFromQuaternion.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Matrix4, Quaternion, Vector3 } from 'three';
import {
  computeViewTransformFromQuaternion, computeViewTransformFromQuaternionWithHeadNeckModel,
  eyeOffset, eyePositionFromView, computeEyeFrustum, perspectiveFromFrustum,
} from '../shared/view-transform.js';
import { displayParameters as P, magnification, virtualImageDistanceMm } from '../shared/display-parameters.js';
import { fromAxisAngle, normalize } from '../shared/quaternion.js';
import { transformPoint } from '../shared/mat4.js';

const viewer = [0, 0, 800];
const Y = [0, 1, 0];
const X = [1, 0, 0];
const DEG = Math.PI / 180;

function near(a, b, tol, what) {
  assert.equal(a.length, b.length, what);
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${what}[${i}]: ${v} vs ${b[i]}`));
}

// three.js reference: the eye camera's world transform composed by three, inverted.
function threeView(q, eyePositionWorld) {
  const tq = new Quaternion(q[1], q[2], q[3], q[0]);
  const world = new Matrix4().compose(new Vector3(...eyePositionWorld), tq, new Vector3(1, 1, 1));
  return world.invert().elements;
}

test('identity quaternion gives the plain eye translation', () => {
  for (const eye of ['left', 'right']) {
    const off = eyeOffset(eye, P);
    const v = computeViewTransformFromQuaternion([1, 0, 0, 0], off, viewer);
    const expected = new Matrix4().makeTranslation(-viewer[0] - off[0], -viewer[1], -viewer[2]).elements;
    near(v, expected, 1e-9, `${eye} view`);
  }
  near(eyeOffset('left', P), [-32, 0, 0], 0, 'left offset');
});

test('a viewer off the axes: the eye centre is the viewer position in every coordinate', () => {
  // The page's viewer sits at (0, 0, 600): x and y are 0 there, so a mix-up of coordinates would not show.
  const at = [70, -40, 350];
  const q = fromAxisAngle(normalize([1, 2, 3]), 40 * DEG);
  near(eyePositionFromView(computeViewTransformFromQuaternion(q, [0, 0, 0], at)), at, 1e-9, 'without the neck model');
  near(transformPoint(computeViewTransformFromQuaternion([1, 0, 0, 0], [0, 0, 0], at), at), [0, 0, 0], 1e-9, 'viewer at the view origin');
});

test('a pure yaw rotates the view about the vertical axis through the eye centre', () => {
  const yaw = 30 * DEG;
  const q = fromAxisAngle(Y, yaw);
  const v = computeViewTransformFromQuaternion(q, [0, 0, 0], viewer);
  // A point straight ahead of the turned head (yawed left by 30°) lands on the view's −z axis.
  const ahead = [viewer[0] - 1000 * Math.sin(yaw), viewer[1], viewer[2] - 1000 * Math.cos(yaw)];
  near(transformPoint(v, ahead), [0, 0, -1000], 1e-9, 'ahead of the turned head');
  near(eyePositionFromView(v), viewer, 1e-9, 'eye centre stays put without the neck model');
  // A point straight ahead of the unturned head now appears to the right.
  const p = transformPoint(v, [0, 0, -200]);
  assert.ok(p[0] > 0, `appears to the right: ${p}`);
});

test('view matrices agree with three.js Matrix4.compose / makeRotationFromQuaternion', () => {
  const qs = [
    [1, 0, 0, 0], fromAxisAngle(Y, 0.7), fromAxisAngle(X, -0.4),
    normalize([0.8, 0.3, -0.4, 0.2]), normalize([-0.1, 0.9, 0.2, -0.35]),
  ];
  for (const q of qs) {
    for (const eye of ['left', 'right']) {
      const off = eyeOffset(eye, P);
      const tq = new Quaternion(q[1], q[2], q[3], q[0]);
      // Without the neck model: the eye sits at viewer + R·offset.
      const eyeWorld = new Vector3(...off).applyQuaternion(tq).add(new Vector3(...viewer));
      near(computeViewTransformFromQuaternion(q, off, viewer), threeView(q, eyeWorld.toArray()), 1e-9, 'plain');
      // With it: pivot = viewer − (0, neck, −head); eye = pivot + R·((0, neck, −head) + offset).
      const neckToEyes = new Vector3(0, P.neckLengthMm, -P.headLengthMm);
      const pivot = new Vector3(...viewer).sub(neckToEyes);
      const eyeNeck = neckToEyes.clone().add(new Vector3(...off)).applyQuaternion(tq).add(pivot);
      const v = computeViewTransformFromQuaternionWithHeadNeckModel(q, off, viewer, P.neckLengthMm, P.headLengthMm);
      near(v, threeView(q, eyeNeck.toArray()), 1e-9, 'neck model');
      // The rotation part is the transpose of three's makeRotationFromQuaternion.
      const r = new Matrix4().makeRotationFromQuaternion(tq).transpose().elements;
      for (const i of [0, 1, 2, 4, 5, 6, 8, 9, 10]) assert.ok(Math.abs(v[i] - r[i]) < 1e-12, `rotation ${i}`);
    }
  }
});

test('neck model: a pure yaw moves the eye centre on a circle of radius headLength', () => {
  const centre = [viewer[0], viewer[1], viewer[2] + P.headLengthMm]; // above the pivot, at eye height
  for (let deg = -180; deg <= 180; deg += 15) {
    const v = computeViewTransformFromQuaternionWithHeadNeckModel(
      fromAxisAngle(Y, deg * DEG), [0, 0, 0], viewer, P.neckLengthMm, P.headLengthMm);
    const e = eyePositionFromView(v);
    assert.ok(Math.abs(e[1] - viewer[1]) < 1e-9, 'height unchanged');
    const r = Math.hypot(e[0] - centre[0], e[2] - centre[2]);
    assert.ok(Math.abs(r - P.headLengthMm) < 1e-9, `radius ${r} at ${deg}°`);
    // Turning left (positive yaw about +y) swings the eyes to the left (−x) when facing −z.
    if (deg > 0 && deg < 180) assert.ok(e[0] < viewer[0], `left at ${deg}°`);
  }
  // A different head length gives a different circle.
  const e90 = eyePositionFromView(computeViewTransformFromQuaternionWithHeadNeckModel(
    fromAxisAngle(Y, 90 * DEG), [0, 0, 0], viewer, 150, 80));
  near(e90, [viewer[0] - 80, viewer[1], viewer[2] + 80], 1e-9, 'yaw 90° with head length 80');
});

test('neck model: a pitch moves the eye centre as the model predicts', () => {
  const n = P.neckLengthMm;
  const h = P.headLengthMm;
  const pivot = [viewer[0], viewer[1] - n, viewer[2] + h];
  for (const deg of [-60, -20, 10, 45]) {
    const a = deg * DEG;
    const v = computeViewTransformFromQuaternionWithHeadNeckModel(fromAxisAngle(X, a), [0, 0, 0], viewer, n, h);
    // (0, n, −h) rotated by a about x: y' = n cos a + h sin a, z' = n sin a − h cos a.
    const expected = [pivot[0], pivot[1] + n * Math.cos(a) + h * Math.sin(a), pivot[2] + n * Math.sin(a) - h * Math.cos(a)];
    near(eyePositionFromView(v), expected, 1e-9, `pitch ${deg}°`);
  }
  // Looking down (negative pitch about +x) lowers the eyes and brings them forward.
  const down = eyePositionFromView(computeViewTransformFromQuaternionWithHeadNeckModel(
    fromAxisAngle(X, -30 * DEG), [0, 0, 0], viewer, n, h));
  assert.ok(down[1] < viewer[1] && down[2] < viewer[2], `down: ${down}`);
});

test('per-eye frusta follow the display parameters and mirror each other', () => {
  assert.ok(Math.abs(magnification(P) - 40) < 1e-12);
  assert.ok(Math.abs(virtualImageDistanceMm(P) - 1578) < 1e-9);
  const l = computeEyeFrustum('left', P);
  const r = computeEyeFrustum('right', P);
  const k = (P.nearMm * 40) / 2 / 1578;
  assert.ok(Math.abs(l.top - k * 74.5) < 1e-9 && l.bottom === -l.top);
  assert.ok(Math.abs(l.left + k * (132.5 - 64)) < 1e-9 && Math.abs(l.right - k * 64) < 1e-9);
  assert.ok(Math.abs(r.left + l.right) < 1e-12 && Math.abs(r.right + l.left) < 1e-12);
  const ours = perspectiveFromFrustum(l);
  const theirs = new Matrix4().makePerspective(l.left, l.right, l.top, l.bottom, l.near, l.far).elements;
  near(ours, theirs, 1e-9, 'projection');
});
