// Prediction by constant-rate extrapolation, and the render page's head pose built on it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { predictOrientation } from '../shared/prediction.js';
import { HeadPose } from '../shared/head-pose.js';
import { MOUNTINGS } from '../shared/board-mounting.js';
import { MinOffsetClock } from '../shared/clock-sync.js';
import { parseLine } from '../shared/protocol.js';
import { fromAxisAngle, multiply, normalize, angleBetween } from '../shared/quaternion.js';

const DEG = Math.PI / 180;

// A constant-rate turn about a body axis: q(t) = q0 ⊗ exp(ω t), ω in sensor axes.
const q0 = normalize([0.9, 0.1, -0.3, 0.2]);
const rateDegS = [20, -150, 60];
const speed = Math.hypot(...rateDegS) * DEG;
const axis = rateDegS.map((r) => (r * DEG) / speed);
const truth = (tS) => normalize(multiply(q0, fromAxisAngle(axis, speed * tS)));

function headLine(tUs, qh, qc, rate) {
  const f4 = (v) => v.toFixed(4);
  return parseLine(`HEAD ${tUs} ${qh.map(f4).join(' ')} ${qc.map(f4).join(' ')} ${rate.map((v) => v.toFixed(2)).join(' ')}`);
}

test('prediction cancels a known delay on a constant-rate turn', () => {
  for (const delayS of [0.005, 0.02, 0.05]) {
    const sampleT = 1.234;
    const late = truth(sampleT);
    const lag = angleBetween(late, truth(sampleT + delayS)) / DEG;
    assert.ok(Math.abs(lag - (speed / DEG) * delayS) < 1e-6, `unpredicted error is rate × delay (${lag}°)`);
    const predicted = predictOrientation(late, rateDegS, delayS);
    assert.ok(angleBetween(predicted, truth(sampleT + delayS)) < 1e-9, `delay ${delayS} s cancelled`);
  }
  // Zero horizon and zero rate change nothing; a wrong rate does not cancel the delay.
  assert.deepEqual(predictOrientation(q0, rateDegS, 0), q0);
  assert.deepEqual(predictOrientation(q0, [0, 0, 0], 0.05), q0);
  assert.ok(angleBetween(predictOrientation(q0, [150, 20, 60], 0.05), truth(0.05)) > 5 * DEG);
});

// Board axes = head axes here, so the head pose is the board's (the mounting has its own tests).
test('the head pose follows QH by default, predicts to frame time, and can switch to QC and off', () => {
  const transportMs = 8;   // known fixed part of the delay (configured as extraHorizonMs)
  const boardStartUs = 4294000000; // the counter wraps during the run
  const pose = new HeadPose({ extraHorizonMs: transportMs, mounting: MOUNTINGS.hand });
  const courseQ = [1, 0, 0, 0];
  let worstPredicted = 0;
  let worstUnpredicted = 0;
  for (let i = 0; i < 300; i++) {
    const tS = i / 100;
    const boardUs = (boardStartUs + Math.round(tS * 1e6)) >>> 0;
    const jitterMs = (i * 7) % 5; // 0..4 ms above the fastest line
    const arrivalMs = 50000 + tS * 1000 + transportMs + jitterMs;
    assert.ok(pose.update(headLine(boardUs, truth(tS), courseQ, rateDegS), arrivalMs));
    const frameMs = arrivalMs + 3; // the frame is drawn 3 ms after the line arrived
    const shown = pose.orientationAt(frameMs);
    // Truth at frame time: sample time + transport + jitter + 3 ms.
    const atFrame = truth(tS + (transportMs + jitterMs + 3) / 1000);
    if (i > 0) worstPredicted = Math.max(worstPredicted, angleBetween(shown, atFrame));
    worstUnpredicted = Math.max(worstUnpredicted, angleBetween(truth(tS), atFrame));
  }
  assert.ok(worstUnpredicted / DEG > 1.5, `without prediction the page lags by ${worstUnpredicted / DEG}°`);
  assert.ok(worstPredicted / DEG < 0.1, `with prediction the error is ${worstPredicted / DEG}°`);

  pose.predict = false;
  const last = truth(2.99);
  assert.ok(angleBetween(pose.orientationAt(1e9), last) < 0.02 * DEG, 'prediction off shows the sample');
  pose.setSource('QC');
  pose.update(headLine(5, truth(1), courseQ, rateDegS), 1);
  assert.ok(angleBetween(pose.orientationAt(2), courseQ) < 1e-9, 'follows QC after the switch');
  assert.equal(pose.update(parseLine('QH 0.000 1.000 0.000 0.000'), 3), false, 'QH ignored while following QC');
  assert.ok(pose.update(parseLine('QC 0.000 1.000 0.000 0.000'), 3), 'QC lines of THREED mode are followed');
});

test('minimum-offset clock: delays above the fastest line, across the counter wrap', () => {
  const clock = new MinOffsetClock();
  const delays = [5, 2, 9, 2, 30, 3];
  const seen = delays.map((d, i) => {
    const boardUs = (4294967000 + i * 1000) >>> 0; // wraps after the first sample
    return clock.observe(boardUs, 1000 + i + d);
  });
  // After the fastest (2 ms) line has been seen, delays are measured above it.
  assert.deepEqual(seen.slice(1), [0, 7, 0, 28, 1]);
  assert.ok(Math.abs(clock.toLocalMs((4294967000 + 5000) >>> 0) - (1000 + 5 + 2)) < 1e-6);
});

test('minimum-offset clock starts over when the board restarts or stays late', () => {
  const clock = new MinOffsetClock({ restartAfterMs: 1000, restartLines: 5 });
  for (let i = 0; i < 10; i++) clock.observe(5e6 + i * 1e4, 100 + i * 10 + 2);
  assert.equal(clock.restarts, 0);
  // Board reset: its counter starts again near 0; the new lines are not seen as 5 s late.
  assert.equal(clock.observe(1000, 300), 0);
  assert.equal(clock.restarts, 1);
  assert.ok(Math.abs(clock.observe(11000, 311) - 1) < 1e-9);
  // A board whose clock fell 3 s behind: after 5 late lines the mapping follows it.
  const late = [];
  for (let i = 0; i < 8; i++) late.push(clock.observe(21000 + i * 1e4, 3400 + i * 10));
  assert.ok(late[0] > 1000, 'first late lines report their lateness');
  assert.equal(clock.restarts, 2);
  assert.ok(late.at(-1) < 1, `then the delay is measured anew (${late.at(-1)})`);
});

test('minimum-offset clock with a window forgets a minimum older than windowMs (a drifting crystal)', () => {
  // A board whose clock runs 1 % slow: its offset (arrival − board time) grows 10 ms per second, and
  // every third line is 8 ms late on the way. The global minimum keeps the first line's offset, so
  // later lines look ever later; a 500 ms window takes the minimum over recent lines: the prompt
  // lines stay near 0 and the late ones near their 8 ms.
  const run = (windowMs) => {
    const clock = new MinOffsetClock({ windowMs, restartAfterMs: 1e9 });
    const delays = [];
    for (let i = 0; i <= 300; i++) delays.push(clock.observe(i * 9900, i * 10 + 1 + (i % 3 === 0 ? 8 : 0)));
    return delays;
  };
  const global = run(0);
  assert.ok(Math.abs(global[299] - 29.8) < 1e-6, `without a window the drift piles up (${global[299]} ms after 3 s)`);
  const windowed = run(500);
  // (When the minimum expires, the line at hand starts the new one: a late line then reads 0 once.)
  const recent = windowed.slice(200);
  assert.ok(recent.every((d) => d >= 0 && d <= 14), `delays within 0..14 ms: ${recent}`);
  const prompt = recent.filter((d, k) => (200 + k) % 3 !== 0);
  const late = recent.filter((d, k) => (200 + k) % 3 === 0);
  assert.ok(prompt.every((d) => d <= 6), `prompt lines near 0: ${prompt}`);
  assert.ok(late.filter((d) => d >= 3).length >= 0.8 * late.length, `late lines near 8 ms: ${late}`);
});
