// Quaternion helpers for the pages and tests: scalar-first arrays [w, x, y, z], Hamilton product,
// a quaternion maps sensor coordinates to the y-up world (same conventions as lib/Quaternion).

export const IDENTITY = Object.freeze([1, 0, 0, 0]);

export function multiply(a, b) {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

export function conjugate(q) {
  return [q[0], -q[1], -q[2], -q[3]];
}

export function normalize(q) {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 0) || !Number.isFinite(n)) return [1, 0, 0, 0];
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/**
 * The unit quaternion of q, or null when q is no rotation: a non-finite component (the board
 * prints nan/inf) or a length below minLength (a zero quaternion). Users keep their last good
 * orientation instead of falling back to the identity.
 */
export function normalizeOrNull(q, minLength = 1e-6) {
  if (!Array.isArray(q) || q.length !== 4 || !q.every(Number.isFinite)) return null;
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n >= minLength) || !Number.isFinite(n)) return null;
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** Rotation by `angleRad` about the unit vector `axis`. */
export function fromAxisAngle(axis, angleRad) {
  const s = Math.sin(angleRad / 2);
  return [Math.cos(angleRad / 2), axis[0] * s, axis[1] * s, axis[2] * s];
}

/** Rotates the 3-vector v by the unit quaternion q (q ⊗ v ⊗ q*). */
export function rotateVector(q, v) {
  const r = multiply(multiply(q, [0, v[0], v[1], v[2]]), conjugate(q));
  return [r[1], r[2], r[3]];
}

/** Angle in radians between two unit quaternions (as rotations, so q and −q are equal). */
export function angleBetween(a, b) {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * Math.acos(Math.min(1, d));
}

/**
 * Heading of the unit quaternion q in radians: the angle about the world vertical (+y) of the
 * direction the rotated −z axis points (the view direction), as in a yaw-pitch-roll (Y-X-Z)
 * decomposition. Looking straight up or down, where that direction has no horizontal part, the
 * rotated +y axis (the top of the head) gives the heading instead.
 */
export function headingRad(q) {
  const [w, x, y, z] = q;
  // −(third column of R(q)): the view direction; its horizontal part (sx, sz) = −(fx, fz).
  const sx = 2 * (x * z + w * y);
  const sz = 1 - 2 * (x * x + y * y);
  if (Math.hypot(sx, sz) > 1e-6) return Math.atan2(sx, sz);
  // Second column of R(q): the head's up axis, pointing forward when looking down, back when up.
  const ux = 2 * (x * y - w * z);
  const uz = 2 * (y * z + w * x);
  const lookingDown = 2 * (y * z - w * x) > 0; // view direction fy = −(third column)_y < 0
  return lookingDown ? Math.atan2(-ux, -uz) : Math.atan2(ux, uz);
}
