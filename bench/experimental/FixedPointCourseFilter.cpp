#include "FixedPointCourseFilter.h"

#include <stdint.h>

#include "FloatBits.h"
#include "OrientationMath.h"

namespace {

const int kFrac = 30;  // Q30: 1.0 = 2³⁰, range (−2, 2)
const int64_t kOne = int64_t(1) << kFrac;

// x·2^frac rounded, when it fits an int32 (|x|·2^frac < 2³¹); zero for zero and subnormal x.
bool toFixed(Scalar x, int frac, int32_t& out) {
  const uint32_t b = floatbits::bits(x);
  const int e = static_cast<int>((b >> 23) & 0xFFu);
  if (e == 0) {
    out = 0;
    return true;
  }
  if (e == 0xFF) return false;
  const int32_t m = static_cast<int32_t>((b & 0x7FFFFFu) | 0x800000u);  // x = m·2^(e−150)
  const int shift = e - 150 + frac;
  if (shift >= 7) return false;
  int32_t v;
  if (shift >= 0) {
    v = m << shift;
  } else if (shift > -25) {
    v = ((m >> (-shift - 1)) + 1) >> 1;
  } else {
    v = 0;
  }
  out = (b >> 31) ? -v : v;
  return true;
}

// v·2^−frac as the nearest float (v ≥ 0 or < 0, any magnitude that fits).
Scalar fromFixed(int64_t v, int frac) {
  if (v == 0) return 0.0f;
  uint32_t sign = 0;
  uint64_t a = static_cast<uint64_t>(v);
  if (v < 0) {
    sign = 0x80000000u;
    a = static_cast<uint64_t>(-v);
  }
  int p = 63 - __builtin_clzll(a);  // leading bit
  // 24 significant bits, rounded to nearest.
  uint64_t mant;
  if (p > 23) {
    mant = (a + (uint64_t(1) << (p - 24))) >> (p - 23);
    if (mant >> 24) {
      mant >>= 1;
      ++p;
    }
  } else {
    mant = a << (23 - p);
  }
  const int e = p - frac + 127;
  const uint32_t b = sign | (static_cast<uint32_t>(e) << 23) | (static_cast<uint32_t>(mant) & 0x7FFFFFu);
  Scalar out;
  memcpy(&out, &b, sizeof out);
  return out;
}

inline int64_t mul(int32_t a, int32_t b) { return static_cast<int64_t>(a) * b; }

// q ← q + q ⊗ (0, v), all Q30.
void addIncrement(int32_t q[4], const int32_t v[3]) {
  const int32_t w = q[0], x = q[1], y = q[2], z = q[3];
  q[0] = w - static_cast<int32_t>((mul(x, v[0]) + mul(y, v[1]) + mul(z, v[2])) >> kFrac);
  q[1] = x + static_cast<int32_t>((mul(w, v[0]) + mul(y, v[2]) - mul(z, v[1])) >> kFrac);
  q[2] = y + static_cast<int32_t>((mul(w, v[1]) - mul(x, v[2]) + mul(z, v[0])) >> kFrac);
  q[3] = z + static_cast<int32_t>((mul(w, v[2]) + mul(x, v[1]) - mul(y, v[0])) >> kFrac);
}

bool fixedPointUpdate(Quaternion& out, const Scalar gyr[3], const Scalar acc[3], Scalar deltaT, Scalar t) {
  int32_t q[4];
  for (int i = 0; i < 4; ++i)
    if (!toFixed(out.q[i], kFrac, q[i])) return false;
  const int64_t n0 = mul(q[0], q[0]) + mul(q[1], q[1]) + mul(q[2], q[2]) + mul(q[3], q[3]);  // Q60
  if (n0 < (kOne * kOne) / 16 * 15 || n0 > (kOne * kOne) / 16 * 17) return false;

  // Gyro: h = ω·Δt/2 (rad), u = h·(1 + |h|²/3).
  const Scalar k = deltaT * (0.5f * vrmath::kRadPerDeg);
  int32_t h[3];
  for (int i = 0; i < 3; ++i)
    if (!toFixed(gyr[i] * k, kFrac, h[i])) return false;
  const int64_t h2 = (mul(h[0], h[0]) + mul(h[1], h[1]) + mul(h[2], h[2])) >> kFrac;  // Q30
  if (h2 >= (kOne >> 8)) return false;  // h² ≥ 2⁻⁸
  const int32_t factor = static_cast<int32_t>(kOne + h2 / 3);
  int32_t u[3];
  for (int i = 0; i < 3; ++i) u[i] = static_cast<int32_t>(mul(h[i], factor) >> kFrac);
  addIncrement(q, u);

  // Tilt: g = |q|²·Rᵀ(q)·ŷ; acc scaled by a power of two so that its largest component is in [½, 1).
  const int32_t w = q[0], x = q[1], y = q[2], z = q[3];
  const int32_t g[3] = {static_cast<int32_t>((mul(x, y) + mul(w, z)) >> (kFrac - 1)),
                        static_cast<int32_t>((mul(w, w) + mul(y, y) - mul(x, x) - mul(z, z)) >> kFrac),
                        static_cast<int32_t>((mul(y, z) - mul(w, x)) >> (kFrac - 1))};
  const uint32_t largest = floatbits::maxAbsBits3(acc);
  if (largest <= floatbits::kBits1p1em6 || largest >= floatbits::kBitsInfinity) return false;
  const int frac = kFrac - (static_cast<int>(largest >> 23) - 126);
  int32_t a[3];
  for (int i = 0; i < 3; ++i)
    if (!toFixed(acc[i], frac, a[i])) return false;
  const int64_t d = mul(a[0], g[0]) + mul(a[1], g[1]) + mul(a[2], g[2]);  // Q60, |d| < 2⁶¹
  if (d <= 0) return false;
  const int32_t m[3] = {static_cast<int32_t>((mul(a[1], g[2]) - mul(a[2], g[1])) >> kFrac),
                        static_cast<int32_t>((mul(a[2], g[0]) - mul(a[0], g[2])) >> kFrac),
                        static_cast<int32_t>((mul(a[0], g[1]) - mul(a[1], g[0])) >> kFrac)};
  const int64_t m2 = mul(m[0], m[0]) + mul(m[1], m[1]) + mul(m[2], m[2]);  // Q60
  // τ = |m|²/d² and the series in float (d is about 1 here: no range trouble).
  const Scalar df = fromFixed(d, 2 * kFrac);
  const Scalar invD = 1.0f / df;
  const Scalar tau = fromFixed(m2, 2 * kFrac) * invD * invD;
  if (!floatbits::nonNegativeLessThan(tau, floatbits::kBits2PowMinus5)) return false;
  Scalar rOverT = 0.5f;
  if (!floatbits::nonNegativeLessThan(tau, floatbits::kBits2PowMinus13)) {
    const Scalar s = t * t;
    const Scalar p1 = s * (1.0f / 24.0f) - (1.0f / 6.0f);
    if (floatbits::nonNegativeLessThan(tau, floatbits::kBits2PowMinus7)) {
      rOverT += tau * p1;
    } else {
      rOverT += tau * (p1 + tau * (s * (s * (1.0f / 240.0f) - (1.0f / 24.0f)) + 0.1f));
    }
  }
  int32_t kv;
  if (!toFixed(t * rOverT * invD, kFrac, kv)) return false;
  int32_t v[3];
  for (int i = 0; i < 3; ++i) v[i] = static_cast<int32_t>(mul(m[i], kv) >> kFrac);
  addIncrement(q, v);

  // Normalise: one Newton step when |q|² is within 2⁻¹³ of 1, else in float.
  const int64_t n2 = (mul(q[0], q[0]) + mul(q[1], q[1]) + mul(q[2], q[2]) + mul(q[3], q[3])) >> kFrac;  // Q30
  if (n2 > kOne - (kOne >> 13) && n2 < kOne + (kOne >> 13)) {
    const int32_t inv = static_cast<int32_t>((3 * kOne - n2) >> 1);
    for (int i = 0; i < 4; ++i) out.q[i] = fromFixed(mul(q[i], inv), 2 * kFrac);
  } else {
    for (int i = 0; i < 4; ++i) out.q[i] = fromFixed(q[i], kFrac);
    out.normalize();
  }
  return true;
}

}  // namespace

void updateQuaternionCompFixedPoint(Quaternion& q, const Scalar gyrDps[3], const Scalar acc[3], Scalar deltaT,
                                    Scalar alpha) {
  const bool wellFormed = floatbits::isFinite(gyrDps[0]) && floatbits::isFinite(gyrDps[1]) &&
                          floatbits::isFinite(gyrDps[2]) && floatbits::isFiniteNonNegative(deltaT) &&
                          floatbits::isFinite(alpha) && floatbits::isFinite(acc[0]) && floatbits::isFinite(acc[1]) &&
                          floatbits::isFinite(acc[2]);
  if (wellFormed) {
    Scalar t = alpha;
    if (floatbits::bits(t) & 0x80000000u) t = 0.0f;
    if (floatbits::bits(t) > floatbits::kBitsOne) t = 1.0f;
    t = 1.0f - t;
    Quaternion result = q;
    if (fixedPointUpdate(result, gyrDps, acc, deltaT, t)) {
      q = result;
      return;
    }
  }
  updateQuaternionComp(q, gyrDps, acc, deltaT, alpha);
}
