// The render page's orientation (shared/head-pose.js, which render.js feeds with every parsed line)
// keeps the last good orientation when the board streams a nan or zero quaternion, or a nan rate,
// instead of jumping to straight ahead or showing nan.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HeadPose } from '../shared/head-pose.js';
import { normalizeOrNull, angleBetween } from '../shared/quaternion.js';
import { parseLine } from '../shared/protocol.js';

const GOOD = 'HEAD 1000000 0.9239 0.0000 0.3827 0.0000 0.9239 0.0000 0.3827 0.0000 0.00 10.00 0.00'; // 45° yaw
const BAD_HEADS = [
  'HEAD 1001000 nan nan nan nan nan nan nan nan 0.00 0.00 0.00',
  'HEAD 1002000 0.0000 0.0000 0.0000 0.0000 0.0000 0.0000 0.0000 0.0000 0.00 0.00 0.00',
  'HEAD 1003000 inf 0.0000 0.0000 0.0000 inf 0.0000 0.0000 0.0000 0.00 0.00 0.00',
];

test('normalizeOrNull refuses non-finite and zero quaternions', () => {
  assert.deepEqual(normalizeOrNull([2, 0, 0, 0]), [1, 0, 0, 0]);
  for (const q of [[NaN, 0, 0, 0], [0, 0, 0, 0], [1e-9, 0, 0, 0], [Infinity, 0, 0, 0], [1, 0, 0], 'x']) {
    assert.equal(normalizeOrNull(q), null, JSON.stringify(q));
  }
});

for (const source of ['QH', 'QC']) {
  test(`HEAD lines, source ${source}: a nan, zero or inf quaternion keeps the last good orientation`, () => {
    const pose = new HeadPose({ source, predict: false });
    assert.equal(pose.update(parseLine(GOOD), 0), true);
    const good = pose.orientationAt(0);
    assert.ok(angleBetween(good, [1, 0, 0, 0]) > 0.7, 'the good sample is 45° from straight ahead');
    for (const line of BAD_HEADS) {
      const parsed = parseLine(line);
      assert.ok(parsed, `a protocol line: ${line}`);
      assert.equal(pose.update(parsed, 10), false, line);
      const q = pose.orientationAt(10);
      assert.ok(q.every(Number.isFinite));
      assert.ok(angleBetween(q, good) < 1e-9, `unchanged after ${line}`);
    }
  });
}

test('THREED lines (QH/QC) with nan or zero quaternions are ignored', () => {
  const pose = new HeadPose({ source: 'QH' });
  pose.update(parseLine('QH 0.924 0.000 0.383 0.000'), 0);
  const good = pose.orientationAt(0);
  for (const line of ['QH nan nan nan nan', 'QH 0.000 0.000 0.000 0.000']) assert.equal(pose.update(parseLine(line), 1), false);
  // A garbage line parses to null; the pages hand every parsed line over: it changes nothing, and does not throw.
  assert.equal(pose.update(parseLine('QH 0.924 garbage'), 1), false);
  assert.ok(angleBetween(pose.orientationAt(1), good) < 1e-9);
});

test('a HEAD line with a good quaternion but a nan rate is followed without prediction', () => {
  const pose = new HeadPose({ source: 'QH', predict: true });
  assert.equal(pose.update(parseLine('HEAD 1000000 0.9239 0.0000 0.3827 0.0000 1.0000 0.0000 0.0000 0.0000 nan 0.00 inf'), 0), true);
  const q = pose.orientationAt(50);
  assert.ok(q.every(Number.isFinite));
  assert.ok(angleBetween(q, [0.9239, 0, 0.3827, 0]) < 1e-3);
});
