#include "VrduinoFastOrientationSteps.h"

#include "VrduinoFloatBits.h"

namespace faststeps {

bool gyrIncrement(const Scalar gyrDps[3], Scalar deltaT, Scalar u[3]) {
  const Scalar k = halfAngleRadPerDps(deltaT);
  const Scalar hx = gyrDps[0] * k, hy = gyrDps[1] * k, hz = gyrDps[2] * k;  // h·ω̂, rad
  const Scalar h2 = hx * hx + hy * hy + hz * hz;
  if (!floatbits::nonNegativeLessThan(h2, floatbits::kBits2PowMinus8)) return false;
  const Scalar tanOverH = 1.0f + h2 * (1.0f / 3.0f);
  u[0] = hx * tanOverH;
  u[1] = hy * tanOverH;
  u[2] = hz * tanOverH;
  return true;
}

bool tiltIncrement(const Quaternion& q, const Scalar acc[3], Scalar accWeight, Scalar v[3]) {
  // max|a_i| > 1.1e-6 guarantees |a|² > 1e-12, the exact path's free-fall limit.
  if (floatbits::maxAbsBits3(acc) <= floatbits::kBits1p1em6) return false;
  const Scalar w = q.q[0], x = q.q[1], y = q.q[2], z = q.q[3];
  // g = |q|²·Rᵀ(q)·ŷ, the middle row of the (homogeneous) rotation matrix.
  const Scalar gx = 2.0f * (x * y + w * z);
  const Scalar gy = (w * w + y * y) - (x * x + z * z);
  const Scalar gz = 2.0f * (y * z - w * x);
  const Scalar d = acc[0] * gx + acc[1] * gy + acc[2] * gz;
  // d must be positive and finite (negative values have the sign bit set: large patterns). A
  // subnormal d makes 1/d infinite, τ then infinite or NaN, and the test on τ below fails.
  const uint32_t dBits = floatbits::bits(d);
  if (dBits == 0u || dBits >= floatbits::kBitsInfinity) return false;
  const Scalar mx = acc[1] * gz - acc[2] * gy;
  const Scalar my = acc[2] * gx - acc[0] * gz;
  const Scalar mz = acc[0] * gy - acc[1] * gx;
  const Scalar invD = 1.0f / d;
  const Scalar tau = (mx * mx + my * my + mz * mz) * invD * invD;  // tan²φ
  if (!floatbits::nonNegativeLessThan(tau, floatbits::kBits2PowMinus5)) return false;
  const Scalar k = tiltSeriesRatio(tau, accWeight) * invD;
  v[0] = mx * k;
  v[1] = my * k;
  v[2] = mz * k;
  return true;
}

}  // namespace faststeps
