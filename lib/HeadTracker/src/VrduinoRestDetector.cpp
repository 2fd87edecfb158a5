#include "VrduinoRestDetector.h"

#include <math.h>

#include "VrduinoBiasBox.h"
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
  s.biasAllowedDps = 0.0f;
}

bool RestDetector::plausibleBias(const Scalar gyrDps[3], const Scalar calibrationDps[3]) const {
  for (int i = 0; i < 3; ++i) {
    const Scalar g = gyrDps[i];
    if (!(g <= biasBoxHigh(calibrationDps[i], clipDps_) && g >= biasBoxLow(calibrationDps[i], clipDps_))) return false;
  }
  return true;
}

void RestDetector::endBlock(Scalar blockS, const Scalar biasDps[3], Scalar toleranceDps,
                            const Scalar calibrationDps[3]) {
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
  // The low-pass gyro must be a plausible bias (in the calibration's box): tested last, so that
  // it costs nothing in motion.
  const bool gyrStill = gyrDeviation < gyrThreshold2_ && isFinite(blockS) && plausibleBias(gyrLp, calibrationDps);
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
  // Against the bias: for the verdict only, not for the stillness timers (right after a turn the
  // low-pass still holds some of it; restMinS = 3·restTauS of stillness leaves at most 5 % of
  // that). The allowance is the largest of the still period: once the board has been taken to be
  // at rest, the estimate's own moves (it starts from the low-pass) and the allowance going back
  // to restBiasToleranceDps do not end that rest, nor does a sway that fitted in the allowance
  // (re-taking part of it again and again would pull the estimate towards that part).
  if (s.gyrStillS <= 0.0f && s.stillS <= 0.0f) s.biasAllowedDps = 0.0f;
  if (!(toleranceDps >= 0.0f)) {
    s.nearBias = true;
  } else {
    if (toleranceDps > s.biasAllowedDps) s.biasAllowedDps = toleranceDps;
    const Scalar a = s.biasAllowedDps;
    s.nearBias = fabsf(gyrLp[0] - biasDps[0]) <= a && fabsf(gyrLp[1] - biasDps[1]) <= a && fabsf(gyrLp[2] - biasDps[2]) <= a;
  }
}

}  // namespace headtracker
