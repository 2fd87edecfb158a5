// The board mounting of the render page, with numbers worked by hand (not computed by the code
// under test). Viewer at c = (0, 0, 600) mm (the page's), eyes ∓32 mm on x, neck 200, head 200.
// cos 20° = 0.9396926, sin 20° = 0.3420201; cos 10° = 0.9848078, sin 10° = 0.1736482.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  MOUNTINGS, DEFAULT_MOUNTING, mountingByName, headFromBoard,
} from '../shared/board-mounting.js';
import {
  computeViewTransformFromQuaternion, computeViewTransformFromQuaternionWithHeadNeckModel,
  eyeOffset, eyePositionFromView,
} from '../shared/view-transform.js';
import { HeadPose } from '../shared/head-pose.js';
import { parseLine } from '../shared/protocol.js';
import { displayParameters as P } from '../shared/display-parameters.js';
import { transformPoint } from '../shared/mat4.js';

const C20 = 0.9396926;
const S20 = 0.3420201;
const viewer = [0, 0, 600];

function near(a, b, tol, what) {
  assert.equal(a.length, b.length, what);
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${what}[${i}]: ${v} vs ${b[i]}\n${a}\n${b}`));
}

// The board turned by +20° about its own x axis: q = (cos 10°, sin 10°, 0, 0). On the front of the
// HMD board x points to the wearer's left, so this is the wearer looking 20° DOWN.
const boardPitched = [0.9848078, 0.1736482, 0, 0];
// The QC line the board prints for it (4 decimals, as the firmware does).
const qcLine = 'QC 0.9848 0.1736 0.0000 0.0000';

test('the default mounting is the course\'s front mount; names and aliases', () => {
  assert.equal(DEFAULT_MOUNTING, MOUNTINGS.front);
  assert.deepEqual([...MOUNTINGS.front.boardToHead], [0, 0, 1, 0]);
  assert.equal(mountingByName('front'), MOUNTINGS.front);
  assert.equal(mountingByName('course'), MOUNTINGS.front);
  assert.equal(mountingByName('hand'), MOUNTINGS.hand);
  assert.equal(mountingByName('identity'), MOUNTINGS.hand);
  assert.equal(mountingByName('sideways'), null);
  assert.equal(mountingByName('__proto__'), null);
});

test('front mount: Ry(180°)·q·Ry(180°)⁻¹ turns +20° about board x into −20° about head x', () => {
  // (0,0,1,0)⊗(a,b,0,0) = (0,0,a,−b); ⊗(0,0,−1,0) = (a,−b,0,0).
  near(headFromBoard(boardPitched), [0.9848078, -0.1736482, 0, 0], 1e-7, 'pitch');
  // Yaw about y is the same for board and head; roll about z changes sign.
  near(headFromBoard([C20, 0, S20, 0]), [C20, 0, S20, 0], 1e-7, 'yaw 40°');
  near(headFromBoard([C20, 0, 0, S20]), [C20, 0, 0, -S20], 1e-7, 'roll 40°');
  near(headFromBoard(boardPitched, MOUNTINGS.hand), boardPitched, 1e-7, 'hand: unchanged');
});

test('front mount, no neck model: the board pitched +20° about x → the view looks 20° down', () => {
  const q = headFromBoard(boardPitched);
  // R(q_head) = Rx(−20°) = [1 0 0; 0 c s; 0 −s c]; V = T(−e)·Rᵀ·T(−c), Rᵀ·(0, 0, −600) = (0, 600 s, −600 c).
  const left = computeViewTransformFromQuaternion(q, eyeOffset('left', P), viewer);
  const right = computeViewTransformFromQuaternion(q, eyeOffset('right', P), viewer);
  // Column-major, as three.js' Matrix4.elements.
  near(left, [1, 0, 0, 0, 0, C20, S20, 0, 0, -S20, C20, 0, 32, 205.212086, -563.815572, 1], 1e-4, 'left eye');
  near(right, [1, 0, 0, 0, 0, C20, S20, 0, 0, -S20, C20, 0, -32, 205.212086, -563.815572, 1], 1e-4, 'right eye');
  // What the eyes look at: 1000 mm along (0, −sin 20°, −cos 20°) from the viewer, i.e. 20° below
  // the horizon, lands on each eye's view axis.
  const target = [0, -342.0201, 600 - 939.6926];
  near(transformPoint(left, target), [32, 0, -1000], 1e-3, 'left eye looks 20° down');
  near(transformPoint(right, target), [-32, 0, -1000], 1e-3, 'right eye looks 20° down');

  // The same board with board axes = head axes looks 20° UP: Rᵀ = Rx(−20°), translation (0, −600 s, −600 c).
  const hand = computeViewTransformFromQuaternion(headFromBoard(boardPitched, MOUNTINGS.hand), [0, 0, 0], viewer);
  near(hand, [1, 0, 0, 0, 0, C20, -S20, 0, 0, S20, C20, 0, 0, -205.212086, -563.815572, 1], 1e-4, 'hand mount');
});

test('front mount with the head-and-neck model: the eyes swing down and forward about the neck', () => {
  const q = headFromBoard(boardPitched);
  const n = [0, P.neckLengthMm, -P.headLengthMm];
  assert.deepEqual(n, [0, 200, -200]);
  // V = T(−e)·T(−n)·Rᵀ·T(n)·T(−c): T(n)·T(−c) = T(0, 200, −800);
  // Rᵀ·(0, 200, −800) = (0, 200c + 800s, 200s − 800c) = (0, 461.554639, −683.350068); then + (0, −200, 200).
  const left = computeViewTransformFromQuaternionWithHeadNeckModel(q, eyeOffset('left', P), viewer, 200, 200);
  near(left, [1, 0, 0, 0, 0, C20, S20, 0, 0, -S20, C20, 0, 32, 261.554639, -483.350068, 1], 1e-4, 'left eye');
  // Eye centre: pivot (0, −200, 800) + Rx(−20°)·(0, 200, −200) = (0, 200c − 200s − 200, 800 − 200s − 200c).
  const centre = computeViewTransformFromQuaternionWithHeadNeckModel(q, [0, 0, 0], viewer, 200, 200);
  near(eyePositionFromView(centre), [0, -80.465505, 543.657447], 1e-4, 'eye centre');
});

test('the head pose applies the mounting to QC lines (default: front mount)', () => {
  const pose = new HeadPose();
  assert.ok(pose.update(parseLine(qcLine), 0));
  near(pose.orientationAt(0), [0.9848078, -0.1736482, 0, 0], 1e-4, 'front');
  const hand = new HeadPose({ mounting: MOUNTINGS.hand });
  hand.update(parseLine(qcLine), 0);
  near(hand.orientationAt(0), boardPitched, 1e-4, 'hand');
});
