// The render page's head pose: what it follows (HEAD → chosen filter, predicted; QC/THREED lines →
// that line, not predicted) and re-centring of the heading only, with numbers worked by hand.
// cos 15° = 0.9659258, sin 15° = 0.2588190; cos 20° = 0.9396926, sin 20° = 0.3420201.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HeadPose, withoutHeading } from '../shared/head-pose.js';
import { MOUNTINGS } from '../shared/board-mounting.js';
import { parseLine } from '../shared/protocol.js';
import { rotateVector, headingRad } from '../shared/quaternion.js';
import { computeViewTransformFromQuaternion } from '../shared/view-transform.js';

const DEG = Math.PI / 180;

function near(a, b, tol, what) {
  assert.equal(a.length, b.length, what);
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${what}[${i}]: ${v} vs ${b[i]}\n${a}\n${b}`));
}
const sameRotation = (a, b, tol, what) => near(a[0] < 0 ? a.map((v) => -v) : a, b[0] < 0 ? b.map((v) => -v) : b, tol, what);
const line = (text) => parseLine(text);

test('HEAD lines: the chosen filter, predicted; QC lines: followed without prediction', () => {
  const pose = new HeadPose({ mounting: MOUNTINGS.hand });
  // HEAD t qh(4) qc(4) rate(3): QH = 90° about y, QC = identity, turning 10 °/s about y.
  assert.ok(pose.update(line('HEAD 1000 0.7071 0.0000 0.7071 0.0000 1.0000 0.0000 0.0000 0.0000 0.00 10.00 0.00'), 0));
  assert.equal(pose.sample.filter, 'QH');
  assert.ok(pose.predicting());
  assert.match(pose.describe(), /following QH of HEAD lines · prediction on/);
  // The user switches the board to QC mode (the handout's `5`): QC lines only. The page follows them.
  assert.ok(pose.update(line('QC 0.9659 0.2588 0.0000 0.0000'), 1000));
  near(pose.orientationAt(1500), [0.9659258, 0.2588190, 0, 0], 1e-4, 'QC line followed, not extrapolated');
  assert.equal(pose.horizonS(1500), 0);
  assert.equal(pose.predicting(), false);
  assert.match(pose.describe(), /following QC lines \(QH chosen but not streamed\) · prediction off: QC lines carry no time or rate \(HEAD lines, mode 7, do\)/);
  pose.predict = false;
  pose.update(line('HEAD 2000 0.7071 0.0000 0.7071 0.0000 1.0000 0.0000 0.0000 0.0000 0.00 10.00 0.00'), 1600);
  assert.match(pose.describe(1600), /following QH of HEAD lines · prediction off \(p\)/);
  // The board switched to a mode without orientation: the view holds the last sample and says so.
  assert.match(pose.describe(4100), /holding the last of the QH of HEAD lines as measured: none for 2\.5 s/);
  // With prediction on, the held sample is shown as measured, not pushed on by its rate (it was
  // extrapolated to the 100 ms limit, 1° at 10 °/s, for as long as the board stayed silent).
  pose.predict = true;
  assert.ok(pose.predictingAt(1700), 'a current sample is predicted');
  assert.ok(pose.horizonS(1700) > 0);
  assert.equal(pose.predictingAt(4100), false);
  assert.equal(pose.horizonS(4100), 0);
  near(pose.orientationAt(4100), [0.7071068, 0, 0.7071068, 0], 1e-4, 'the held QH as measured');
});

test('THREED lines: the chosen filter\'s line is followed, the other one ignored', () => {
  const threed = ['QG 1.0000 0.0000 0.0000 0.0000', 'EA 0.000 0.000 0.000',
    'QC 0.9659 0.2588 0.0000 0.0000', 'QH 0.9397 0.0000 0.3420 0.0000'];
  const qh = new HeadPose({ mounting: MOUNTINGS.hand });
  const qc = new HeadPose({ mounting: MOUNTINGS.hand, source: 'QC' });
  for (let i = 0; i < 3; i++) {
    for (const l of threed) { qh.update(line(l), i * 10); qc.update(line(l), i * 10); }
  }
  near(qh.orientationAt(30), [0.9396926, 0, 0.3420201, 0], 1e-4, 'QH');
  near(qc.orientationAt(30), [0.9659258, 0.2588190, 0, 0], 1e-4, 'QC');
  assert.equal(qh.update(line(threed[2]), 40), false, 'QC ignored while QH streams');
  assert.equal(qc.update(line(threed[3]), 40), false, 'QH ignored while QC streams');
  assert.equal(qh.update(line(threed[0]), 40), false, 'QG is not followed');
  assert.equal(qh.update(line('QH nan 0.0000 0.0000 0.0000'), 40), false, 'a non-finite line is not followed');
  near(qh.orientationAt(40), [0.9396926, 0, 0.3420201, 0], 1e-4, 'the last good QH stays');
  assert.match(qh.describe(), /following QH lines · prediction off: QH lines carry no time or rate/);
});

test('re-centre while looking down 30° and yawed 40°: pitch stays 30° down, yaw 0, no roll', () => {
  // Head = Ry(40°)⊗Rx(−30°). With the front mount the board then is Ry(40°)⊗Rx(+30°):
  // (cos 20°, 0, sin 20°, 0)⊗(cos 15°, sin 15°, 0, 0) = (0.9076734, 0.2432103, 0.3303661, −0.0885213).
  const pose = new HeadPose({ predict: false });
  pose.update(line('QC 0.9076734 0.2432103 0.3303661 -0.0885213'), 0);
  // Before: the view direction R·(0, 0, −1) = (−sin 40° cos 30°, −sin 30°, −cos 40° cos 30°).
  near(rotateVector(pose.orientationAt(0), [0, 0, -1]), [-0.5566704, -0.5, -0.6634139], 1e-6, 'before');
  pose.recenter();
  const q = pose.orientationAt(0);
  // After: Rx(−30°) = (cos 15°, −sin 15°, 0, 0): looking 30° down straight ahead, the right axis level.
  sameRotation(q, [0.9659258, -0.2588190, 0, 0], 1e-6, 're-centred');
  near(rotateVector(q, [0, 0, -1]), [0, -0.5, -0.8660254], 1e-6, 'view direction');
  near(rotateVector(q, [1, 0, 0]), [1, 0, 0], 1e-6, 'no roll: the right axis stays horizontal');
  // Its view matrix from c = (0, 0, 600): Rᵀ = Rx(30°), translation Rx(30°)·(0, 0, −600) = (0, 300, −519.615242).
  near(computeViewTransformFromQuaternion(q, [0, 0, 0], [0, 0, 600]),
    [1, 0, 0, 0, 0, 0.8660254, 0.5, 0, 0, -0.5, 0.8660254, 0, 0, 300, -519.615242, 1], 1e-3, 'view');

  // Later turns are relative to the new centre: the board turned a further 10° about the vertical
  // (Ry(50°)⊗Rx(30°) = (0.8754261, 0.2345697, 0.4082179, −0.1093816)) shows a heading of 10°.
  pose.update(line('QC 0.8754261 0.2345697 0.4082179 -0.1093816'), 10);
  assert.ok(Math.abs(headingRad(pose.orientationAt(10)) / DEG - 10) < 1e-4);
  near(rotateVector(pose.orientationAt(10), [0, 0, -1]), [-0.1503837, -0.5, -0.8528685], 1e-6, 'after a further 10°');
});

test('re-centring keeps roll too, and works looking straight down', () => {
  // Head Ry(40°)⊗Rx(−30°)⊗Rz(15°) → Rx(−30°)⊗Rz(15°): (cos 15°, −sin 15°, 0, 0)⊗(cos 7.5°, 0, 0, sin 7.5°)
  // = (0.9576622, −0.2566048, 0.0337827, 0.1260791).
  const yawed = [0.9396926, 0, 0.3420201, 0];
  const mult = (a, b) => [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]];
  const rest = [0.9576622, -0.2566048, 0.0337827, 0.1260791];
  sameRotation(withoutHeading(mult(yawed, rest)), rest, 1e-6, 'roll kept');
  // Looking straight down after a 40° turn: Ry(40°)⊗Rx(−90°) → Rx(−90°) = (0.7071068, −0.7071068, 0, 0).
  const down = mult(yawed, [0.7071068, -0.7071068, 0, 0]);
  sameRotation(withoutHeading(down), [0.7071068, -0.7071068, 0, 0], 1e-6, 'straight down');
  const up = mult(yawed, [0.7071068, 0.7071068, 0, 0]);
  sameRotation(withoutHeading(up), [0.7071068, 0.7071068, 0, 0], 1e-6, 'straight up');
});
