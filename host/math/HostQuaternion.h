// The host's double-precision quaternion (host only; the board's single-precision one is
// lib/Quaternion). One vocabulary for the simulator (host/sim), the BROAD metric (host/metric), the
// benchmark tools (bench/tools) and the tests:
//   - scalar first, Quatd{w, x, y, z}; Hamilton product; a rotation quaternion maps sensor → world;
//   - angles in radians (kRadPerDeg converts); the angle comes first, fromAngleAxis(angleRad, x, y, z),
//     as in the course's setFromAngleAxis;
//   - vectors are double[3] in the caller's frame.
#ifndef VRDUINO_HOST_QUATERNION_H
#define VRDUINO_HOST_QUATERNION_H

#include <cmath>

namespace hostmath {

const double kPi = 3.14159265358979323846;
const double kRadPerDeg = kPi / 180.0;
const double kDegPerRad = 180.0 / kPi;

struct Quatd {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

// a ⊗ b (Hamilton).
inline Quatd multiply(const Quatd& a, const Quatd& b) {
  Quatd r;
  r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
  r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
  r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
  r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
  return r;
}

inline Quatd conjugate(const Quatd& q) { return Quatd{q.w, -q.x, -q.y, -q.z}; }

inline bool isFinite(const Quatd& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// q / |q|; a zero or non-finite q gives the identity.
inline Quatd normalized(const Quatd& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!isFinite(q) || !(n > 0.0)) return Quatd{};
  return Quatd{q.w / n, q.x / n, q.y / n, q.z / n};
}

// The rotation by angleRad about the unit axis (x, y, z) (right-handed).
inline Quatd fromAngleAxis(double angleRad, double x, double y, double z) {
  const double s = std::sin(0.5 * angleRad);
  return Quatd{std::cos(0.5 * angleRad), x * s, y * s, z * s};
}

// out = q ⊗ (0, v) ⊗ q* for a unit q: v turned by q (a sensor vector in the world). out may alias v.
inline void rotate(const Quatd& q, const double v[3], double out[3]) {
  const Quatd r = multiply(multiply(q, Quatd{0.0, v[0], v[1], v[2]}), conjugate(q));
  out[0] = r.x;
  out[1] = r.y;
  out[2] = r.z;
}

// out = q* ⊗ (0, v) ⊗ q: a world vector in sensor axes. out may alias v.
inline void rotateInverse(const Quatd& q, const double v[3], double out[3]) { rotate(conjugate(q), v, out); }

// The tilt of a rotation q in the y-up world, degrees: the angle between R(q)·(0, 1, 0) and
// (0, 1, 0), the angle of q's swing about a horizontal axis. For an error estimate ⊗ truth⁻¹ it is
// the tilt error (the angle between the true and the estimated up seen from the sensor); the
// BROAD metric's inclination is the same in its z-up world.
inline double tiltDeg(const Quatd& q) {
  return 2.0 * std::atan2(std::sqrt(q.x * q.x + q.z * q.z), std::sqrt(q.w * q.w + q.y * q.y)) * kDegPerRad;
}

// The angle of the rotation q, degrees, in [0, 180]: 2·atan2(|(x, y, z)|, |w|), so q and −q give the
// same, q need not be unit, and it stays exact near 0° and 180° (where acos of w loses digits). For
// an error estimate ⊗ truth⁻¹ it is the total error, tilt and heading together.
inline double angleDeg(const Quatd& q) {
  return 2.0 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::fabs(q.w)) * kDegPerRad;
}

// The w, x, y, z array of the recordings' truth columns and of lib/Quaternion's q[4].
inline Quatd fromArray(const double q[4]) { return Quatd{q[0], q[1], q[2], q[3]}; }
inline void toArray(const Quatd& q, double out[4]) {
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}

}  // namespace hostmath

#endif
