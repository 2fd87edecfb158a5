#include "Quaternion.h"

#include <math.h>

namespace {
bool isFinite(Scalar v) { return v - v == 0.0f; }  // false for NaN and ±inf; cheap without libm
}  // namespace

Quaternion::Quaternion() : q{1.0f, 0.0f, 0.0f, 0.0f} {}

Quaternion::Quaternion(Scalar w, Scalar x, Scalar y, Scalar z) : q{w, x, y, z} {}

Quaternion& Quaternion::setFromAngleAxis(Scalar angleDeg, Scalar vx, Scalar vy, Scalar vz) {
  const Scalar n2 = vx * vx + vy * vy + vz * vz;
  if (!(n2 > 1e-30f) || !isFinite(n2) || !isFinite(angleDeg)) {
    *this = Quaternion();
    return *this;
  }
  if (fabsf(n2 - 1.0f) > 1e-4f) {
    const Scalar inv = 1.0f / sqrtf(n2);
    vx *= inv;
    vy *= inv;
    vz *= inv;
  }
  const Scalar half = 0.5f * angleDeg * vrmath::kRadPerDeg;
  const Scalar s = sinf(half);
  q[0] = cosf(half);
  q[1] = vx * s;
  q[2] = vy * s;
  q[3] = vz * s;
  return *this;
}

Scalar Quaternion::length() const { return sqrtf(dot(*this)); }

Quaternion& Quaternion::normalize() {
  const Scalar n2 = dot(*this);
  if (!(n2 > 1e-30f) || !isFinite(n2)) {
    *this = Quaternion();
    return *this;
  }
  const Scalar inv = 1.0f / sqrtf(n2);
  for (Scalar& c : q) c *= inv;
  return *this;
}

Quaternion& Quaternion::inverse() {
  const Scalar n2 = dot(*this);
  if (!(n2 > 1e-30f) || !isFinite(n2)) {
    *this = Quaternion();
    return *this;
  }
  const Scalar inv = 1.0f / n2;
  q[0] *= inv;
  q[1] *= -inv;
  q[2] *= -inv;
  q[3] *= -inv;
  return *this;
}

Quaternion Quaternion::multiply(const Quaternion& a, const Quaternion& b) {
  const Scalar aw = a.q[0], ax = a.q[1], ay = a.q[2], az = a.q[3];
  const Scalar bw = b.q[0], bx = b.q[1], by = b.q[2], bz = b.q[3];
  return Quaternion(aw * bw - ax * bx - ay * by - az * bz,
                    aw * bx + ax * bw + ay * bz - az * by,
                    aw * by - ax * bz + ay * bw + az * bx,
                    aw * bz + ax * by - ay * bx + az * bw);
}

Quaternion Quaternion::rotate(const Quaternion& r) const {
  Quaternion rInv = r;
  rInv.inverse();
  return multiply(multiply(r, *this), rInv);
}

Quaternion Quaternion::conjugate() const { return Quaternion(q[0], -q[1], -q[2], -q[3]); }

Scalar Quaternion::dot(const Quaternion& o) const {
  return q[0] * o.q[0] + q[1] * o.q[1] + q[2] * o.q[2] + q[3] * o.q[3];
}

void Quaternion::toRotationMatrix(Scalar m[9]) const {
  const Scalar w = q[0], x = q[1], y = q[2], z = q[3];
  m[0] = 1.0f - 2.0f * (y * y + z * z);
  m[1] = 2.0f * (x * y - w * z);
  m[2] = 2.0f * (x * z + w * y);
  m[3] = 2.0f * (x * y + w * z);
  m[4] = 1.0f - 2.0f * (x * x + z * z);
  m[5] = 2.0f * (y * z - w * x);
  m[6] = 2.0f * (x * z - w * y);
  m[7] = 2.0f * (y * z + w * x);
  m[8] = 1.0f - 2.0f * (x * x + y * y);
}

void Quaternion::toEulerYXZ(Scalar& pitchDeg, Scalar& yawDeg, Scalar& rollDeg) const {
  // For R = Ry(yaw)·Rx(pitch)·Rz(roll): m[5] = −sin(pitch), m[2]/m[8] = tan(yaw), m[3]/m[4] = tan(roll).
  Scalar m[9];
  toRotationMatrix(m);
  Scalar s = -m[5];
  if (s > 1.0f) s = 1.0f;
  if (s < -1.0f) s = -1.0f;
  pitchDeg = asinf(s) * vrmath::kDegPerRad;
  if (fabsf(m[5]) < 0.9999999f) {
    yawDeg = atan2f(m[2], m[8]) * vrmath::kDegPerRad;
    rollDeg = atan2f(m[3], m[4]) * vrmath::kDegPerRad;
  } else {
    yawDeg = atan2f(-m[6], m[0]) * vrmath::kDegPerRad;
    rollDeg = 0.0f;
  }
}
