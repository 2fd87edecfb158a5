// Gain of a first-order low-pass filter y += k (x − y) with time constant tau, for a step dt:
// k = 1 − exp(−dt/tau), so the filter is the same at every sample rate. Computed without exp.
#ifndef VRDUINO_HEAD_TRACKER_LOW_PASS_GAIN_H
#define VRDUINO_HEAD_TRACKER_LOW_PASS_GAIN_H

#include "VrduinoScalar.h"

namespace headtracker {

// 1/tau for a time constant in seconds; tau ≤ 0 (or NaN) means "no filtering" (gain 1).
inline Scalar inverseTimeConstant(Scalar tauS) { return tauS > 0.0f ? 1.0f / tauS : 1e30f; }

// 1 − exp(−x) for x = dt/tau ≥ 0: the cubic Taylor polynomial up to x = 1 (relative error below
// 2 % there, below 0.01 % for x < 0.1, the normal case), 1 − 1/(1 + x + x²/2 + x³/6) beyond.
inline Scalar lowPassGain(Scalar dtS, Scalar inverseTauPerS) {
  const Scalar x = dtS * inverseTauPerS;
  if (!(x > 0.0f)) return 0.0f;
  if (x <= 1.0f) return x * (1.0f - x * (0.5f - x * (1.0f / 6.0f)));
  const Scalar e = 1.0f + x * (1.0f + x * (0.5f + x * (1.0f / 6.0f)));
  return 1.0f - 1.0f / e;  // e may be +inf: gain 1
}

}  // namespace headtracker

#endif
