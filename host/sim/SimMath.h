// Double-precision quaternion helpers for the host simulation (scalar first, Hamilton product).
#ifndef VRDUINO_SIM_MATH_H
#define VRDUINO_SIM_MATH_H

#include <cmath>

namespace simmath {

const double kPi = 3.14159265358979323846;
const double kDegToRad = kPi / 180.0;

// r = a ⊗ b (r may not alias a or b).
inline void multiply(const double a[4], const double b[4], double r[4]) {
  r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

inline void conjugate(const double q[4], double r[4]) {
  r[0] = q[0];
  r[1] = -q[1];
  r[2] = -q[2];
  r[3] = -q[3];
}

// Unit quaternion of a rotation by angleRad about the unit axis (x, y, z).
inline void fromAxisAngle(double x, double y, double z, double angleRad, double r[4]) {
  const double s = std::sin(0.5 * angleRad);
  r[0] = std::cos(0.5 * angleRad);
  r[1] = x * s;
  r[2] = y * s;
  r[3] = z * s;
}

// out = q · v · q⁻¹ for a unit quaternion q (out may alias v).
inline void rotate(const double q[4], const double v[3], double out[3]) {
  const double p[4] = {0, v[0], v[1], v[2]};
  double t[4], qc[4], r[4];
  multiply(q, p, t);
  conjugate(q, qc);
  multiply(t, qc, r);
  out[0] = r[1];
  out[1] = r[2];
  out[2] = r[3];
}

// out = q⁻¹ · v · q: a world vector in sensor axes.
inline void rotateInverse(const double q[4], const double v[3], double out[3]) {
  double qc[4];
  conjugate(q, qc);
  rotate(qc, v, out);
}

}  // namespace simmath

#endif
