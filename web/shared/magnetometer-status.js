// INFO's magnetometer (the MAG line, docs/protocol.md) as the pages' status line shows it, e.g.
// `magnetometer calibrated: 49.98 µT, dip 61.38°`. `info` is what connection.js keeps of the MAG
// line: {state, norm µT, dip °} (magnetometerInfo below); norm and dip are absent for `none`. A 6D
// build (magnetometer9D false in vrduino.ino) says `unused`: its heading never uses the field, so
// no advice to calibrate is given.

const ADVICE = {
  none: 'heading from the gyro only',
  uncalibrated: 'heading from the gyro only; send m to calibrate',
  unused: '6D build: heading from the gyro only; magnetometer9D in vrduino.ino turns the 9D heading on',
};

/** {state, norm, dip} of a MAG line parsed by shared/protocol.js. */
export function magnetometerInfo(parsed) {
  return { state: parsed.state, ...parsed.fields };
}

export function magnetometerText(info) {
  if (info.state === 'none') return `magnetometer: none (${ADVICE.none})`;
  const advice = Object.hasOwn(ADVICE, info.state) ? ` (${ADVICE[info.state]})` : '';
  return `magnetometer ${info.state}: ${info.norm.toFixed(2)} µT, dip ${info.dip.toFixed(2)}°${advice}`;
}
