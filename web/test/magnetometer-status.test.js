// The status line's magnetometer text from the board's MAG lines, parsed by the pages' own parser
// (the lines as test/test_protocol.cpp expects the firmware to write them).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseLine } from '../shared/protocol.js';
import { magnetometerInfo, magnetometerText } from '../shared/magnetometer-status.js';

const shown = (line) => magnetometerText(magnetometerInfo(parseLine(line)));

test('each MAG state reads as the board means it', () => {
  assert.equal(shown('MAG: none'), 'magnetometer: none (heading from the gyro only)');
  assert.equal(shown('MAG: uncalibrated 74.46 70.69'),
    'magnetometer uncalibrated: 74.46 µT, dip 70.69° (heading from the gyro only; send m to calibrate)');
  assert.equal(shown('MAG: calibrated 49.98 -61.38'), 'magnetometer calibrated: 49.98 µT, dip -61.38°');
});

test('a 6D build is not told to calibrate', () => {
  const text = shown('MAG: unused 49.98 61.38');
  assert.equal(text, 'magnetometer unused: 49.98 µT, dip 61.38° '
    + '(6D build: heading from the gyro only; magnetometer9D in vrduino.ino turns the 9D heading on)');
  assert.doesNotMatch(text, /send m/);
});

test('a state this page does not know is shown without advice', () => {
  assert.equal(shown('MAG: future 1.00 2.00'), 'magnetometer future: 1.00 µT, dip 2.00°');
  // A state named like an Object property (a board's word, any lower-case one) is no advice either.
  assert.equal(shown('MAG: constructor 1.00 2.00'), 'magnetometer constructor: 1.00 µT, dip 2.00°');
});
