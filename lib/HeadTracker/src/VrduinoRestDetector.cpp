#include "VrduinoRestDetector.h"

#include <math.h>

#include "VrduinoVec3.h"

namespace headtracker {

RestDetector::RestDetector(const HeadTrackerSettings& s)
    : minS_(s.restMinS),
      invTau_(inverseTimeConstant(s.restTauS)),
      invSmoothingTau_(inverseTimeConstant(s.restAccSmoothingS)),
      gyrThreshold2_(s.restGyrThresholdDps * s.restGyrThresholdDps),
      accThreshold2_(s.restAccThresholdMps2 * s.restAccThresholdMps2),
      clipDps_(s.biasClipDps),
      smoothAcc_(s.restAccSmoothingS > 0.0f) {
  reset();
}

void RestDetector::reset() {
  State& s = state_;
  set3(s.gyrSum, 0.0f, 0.0f, 0.0f);
  set3(s.accSum, 0.0f, 0.0f, 0.0f);
  s.gyrSquares = s.accSquares = 0.0f;
  s.count = s.lastCount = 0;
  s.gyrLp.fill(0.0f);
  s.accLp.fill(0.0f);
  set3(s.gyrMean, 0.0f, 0.0f, 0.0f);
  s.primed = false;
  s.stillS = 0.0f;
  s.accSmooth.fill(0.0f);
  s.smoothPrimed = false;
  s.gyrStillS = 0.0f;
  s.nearBias = true;
}

void RestDetector::endBlock(Scalar blockS, const Scalar biasDps[3], Scalar toleranceDps) {
  State& s = state_;
  s.lastCount = s.count;
  if (s.count == 0) return;
  const Scalar inv = 1.0f / static_cast<Scalar>(s.count);
  Scalar accMean[3];
  for (int i = 0; i < 3; ++i) {
    s.gyrMean[i] = s.gyrSum[i] * inv;
    accMean[i] = s.accSum[i] * inv;
  }
  // Spread inside the block (vibration, taps), never negative despite rounding.
  Scalar gyrSpread = s.gyrSquares * inv - dot3(s.gyrMean, s.gyrMean);
  Scalar accSpread = s.accSquares * inv - dot3(accMean, accMean);
  if (gyrSpread < 0.0f) gyrSpread = 0.0f;
  if (accSpread < 0.0f) accSpread = 0.0f;
  set3(s.gyrSum, 0.0f, 0.0f, 0.0f);
  set3(s.accSum, 0.0f, 0.0f, 0.0f);
  s.gyrSquares = s.accSquares = 0.0f;
  s.count = 0;

  if (!s.primed) {
    s.gyrLp.set(s.gyrMean);
    s.accLp.set(accMean);
    s.primed = true;
  }
  const Scalar k = lowPassGain(blockS, invTau_);
  Scalar gyrDeviation = gyrSpread, accDeviation = accSpread;
  Scalar* gyrLp = s.gyrLp.y;
  Scalar* accLp = s.accLp.y;
  for (int i = 0; i < 3; ++i) {
    // The two filters' steps (LowPass::update) and the deviations in one loop: fewer instructions.
    gyrLp[i] += k * (s.gyrMean[i] - gyrLp[i]);
    accLp[i] += k * (accMean[i] - accLp[i]);
    const Scalar dg = s.gyrMean[i] - gyrLp[i], da = accMean[i] - accLp[i];
    gyrDeviation += dg * dg;
    accDeviation += da * da;
  }
  const bool plausible = fabsf(gyrLp[0]) <= clipDps_ && fabsf(gyrLp[1]) <= clipDps_ && fabsf(gyrLp[2]) <= clipDps_;
  // Checked for the verdict only, not for the stillness timers: right after a turn the low-pass
  // still holds some of it, and restMinS (3·restTauS) of stillness leaves at most 5 % of that.
  s.nearBias = !(toleranceDps >= 0.0f) ||
               (fabsf(gyrLp[0] - biasDps[0]) <= toleranceDps && fabsf(gyrLp[1] - biasDps[1]) <= toleranceDps &&
                fabsf(gyrLp[2] - biasDps[2]) <= toleranceDps);
  const bool gyrStill = plausible && gyrDeviation < gyrThreshold2_ && isFinite(blockS);
  s.stillS = gyrStill && accDeviation < accThreshold2_ ? s.stillS + blockS : 0.0f;
  if (!smoothAcc_) {
    s.gyrStillS = s.stillS;
  } else if (!gyrStill) {
    // Turning: no rest for the bias whatever the accelerometer says, so its smoothing starts
    // afresh with the next still block (the restart delays the verdict by about
    // restAccSmoothingS, small against restMinS) and costs nothing in motion.
    s.gyrStillS = 0.0f;
    s.smoothPrimed = false;
  } else {
    if (!s.smoothPrimed) {
      s.accSmooth.set(accMean);
      s.smoothPrimed = true;
    }
    s.accSmooth.update(accMean, lowPassGain(blockS, invSmoothingTau_));
    Scalar smoothDeviation = 0.0f;
    for (int i = 0; i < 3; ++i) {
      const Scalar d = s.accSmooth.y[i] - accLp[i];
      smoothDeviation += d * d;
    }
    s.gyrStillS = smoothDeviation < accThreshold2_ ? s.gyrStillS + blockS : 0.0f;
  }
}

}  // namespace headtracker
