#include "MadgwickImu.h"

#include <math.h>

MadgwickImu::MadgwickImu(Scalar beta) : beta_(beta) {}

void MadgwickImu::update(const Scalar gyrDps[3], const Scalar acc[3], Scalar dt) {
  const Scalar w = q_.q[0], x = q_.q[1], y = q_.q[2], z = q_.q[3];
  const Scalar gx = gyrDps[0] * vrmath::kRadPerDeg, gy = gyrDps[1] * vrmath::kRadPerDeg,
               gz = gyrDps[2] * vrmath::kRadPerDeg;
  // Rate of change from the gyro: ½ q ⊗ (0, ω).
  Scalar dw = 0.5f * (-x * gx - y * gy - z * gz);
  Scalar dx = 0.5f * (w * gx + y * gz - z * gy);
  Scalar dy = 0.5f * (w * gy - x * gz + z * gx);
  Scalar dz = 0.5f * (w * gz + x * gy - y * gx);

  const Scalar a2 = acc[0] * acc[0] + acc[1] * acc[1] + acc[2] * acc[2];
  if (a2 > 0.0f) {
    const Scalar inv = 1.0f / sqrtf(a2);
    const Scalar ax = acc[0] * inv, ay = acc[1] * inv, az = acc[2] * inv;
    // f = Rᵀ(q)·(0, 0, 1) − â: the predicted minus the measured direction of gravity in sensor axes.
    const Scalar f1 = 2.0f * (x * z - w * y) - ax;
    const Scalar f2 = 2.0f * (w * x + y * z) - ay;
    const Scalar f3 = 1.0f - 2.0f * (x * x + y * y) - az;
    // ∇f = Jᵀ f with the Jacobian J of f with respect to (w, x, y, z).
    Scalar sw = -2.0f * y * f1 + 2.0f * x * f2;
    Scalar sx = 2.0f * z * f1 + 2.0f * w * f2 - 4.0f * x * f3;
    Scalar sy = -2.0f * w * f1 + 2.0f * z * f2 - 4.0f * y * f3;
    Scalar sz = 2.0f * x * f1 + 2.0f * y * f2;
    const Scalar s2 = sw * sw + sx * sx + sy * sy + sz * sz;
    if (s2 > 0.0f) {
      const Scalar k = beta_ / sqrtf(s2);
      dw -= k * sw;
      dx -= k * sx;
      dy -= k * sy;
      dz -= k * sz;
    }
  }
  q_.q[0] = w + dw * dt;
  q_.q[1] = x + dx * dt;
  q_.q[2] = y + dy * dt;
  q_.q[3] = z + dz * dt;
  const Scalar n2 = q_.dot(q_);
  if (!(n2 - n2 == 0.0f)) {
    // Overflowed (a rate near the float limit, e.g. 3e38 deg/s): normalising would give a zero or
    // nan quaternion, so the sample is skipped.
    q_ = Quaternion(w, x, y, z);
  } else if (n2 > 0.0f) {
    const Scalar inv = 1.0f / sqrtf(n2);
    for (Scalar& c : q_.q) c *= inv;
  } else {
    q_ = Quaternion();
  }
}

Quaternion MadgwickImu::orientation() const {
  // c = rotation by −90° about x: maps z-up world axes to y-up ones (z → y, y → −z).
  const Scalar h = 0.70710678118654752f;
  return Quaternion::multiply(Quaternion(h, -h, 0.0f, 0.0f), q_);
}
