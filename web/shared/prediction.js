// Head-orientation prediction by constant-rate extrapolation: the head keeps turning at the last
// measured angular rate for the prediction horizon. The rate is in sensor (body) axes, so the
// increment multiplies on the right: q(t + Δt) = q(t) ⊗ exp(ω Δt / 2).

import { multiply, normalize } from './quaternion.js';

const DEG = Math.PI / 180;

/**
 * Predicts the orientation `horizonS` seconds after the one given.
 * @param q          [w, x, y, z], sensor → world
 * @param rateDegS   [wx, wy, wz] angular rate in sensor axes, deg/s
 * @param horizonS   seconds ahead (0 returns q unchanged; negative goes back)
 */
export function predictOrientation(q, rateDegS, horizonS) {
  const wx = rateDegS[0] * DEG;
  const wy = rateDegS[1] * DEG;
  const wz = rateDegS[2] * DEG;
  const speed = Math.hypot(wx, wy, wz);
  const angle = speed * horizonS;
  if (!(speed > 1e-9) || !Number.isFinite(angle) || angle === 0) return q.slice();
  const s = Math.sin(angle / 2) / speed;
  const step = [Math.cos(angle / 2), wx * s, wy * s, wz * s];
  return normalize(multiply(q, step));
}
