#include "VrduinoGyrBiasEstimator.h"

#include <math.h>

#include "VrduinoBiasBox.h"
#include "VrduinoVec3.h"

namespace headtracker {

GyrBiasEstimator::GyrBiasEstimator(const HeadTrackerSettings& s)
    : restTauS_(s.restTauS > 0.0f ? s.restTauS : 0.0f),
      maxWeightS_(s.tauBiasRestS > 0.0f ? s.tauBiasRestS : 0.0f),
      invMaxWeight_(inverseTimeConstant(s.tauBiasRestS)),
      motionGainDegPerRad_(s.tauBiasMotionS > 0.0f ? vrmath::kDegPerRad / s.tauBiasMotionS : 0.0f),
      clipDps_(s.biasClipDps > 0.0f ? s.biasClipDps : 0.0f),
      largestDps_(s.biasCalibrationLimitDps),
      toleranceDps_(s.restBiasToleranceDps > 0.0f ? s.restBiasToleranceDps : 0.0f),
      driftDpsPerS_(s.restBiasDriftDpsPerS > 0.0f ? s.restBiasDriftDpsPerS : 0.0f) {}

void GyrBiasEstimator::trackOrientation(const Scalar rows[6], Scalar gain) {
  if (motionGainDegPerRad_ > 0.0f) state_.rows.update(rows, gain);  // else nothing reads them
}

void GyrBiasEstimator::set(const Scalar biasDps[3], bool measuredAtRest) {
  // !(≤) also refuses NaN.
  for (int i = 0; i < 3; ++i)
    if (!(fabsf(biasDps[i]) <= largestDps_)) return;
  copy3(state_.biasDps, biasDps);
  copy3(state_.calibrationDps, biasDps);
  state_.weightS = 0.0f;
  state_.resting = false;
  state_.sinceRestS = measuredAtRest && toleranceDps_ > 0.0f ? 0.0f : -1.0f;
}

void GyrBiasEstimator::updateAtRest(const Scalar blockMeanDps[3], const Scalar lowPassDps[3], Scalar blockS) {
  if (!state_.resting) {
    // A rest begins: the low-pass gyro already averages about restTauS of it.
    state_.resting = true;
    const Scalar w = state_.weightS + restTauS_;
    if (w > 0.0f) {
      const Scalar k = restTauS_ / w;
      for (int i = 0; i < 3; ++i) state_.biasDps[i] += k * (lowPassDps[i] - state_.biasDps[i]);
    }
    state_.weightS = w;
  }
  if (toleranceDps_ > 0.0f) state_.sinceRestS = 0.0f;  // else the check stays off
  state_.weightS += blockS;
  if (state_.weightS > maxWeightS_) state_.weightS = maxWeightS_;
  if (state_.weightS > 0.0f) {
    const Scalar k = blockS < state_.weightS ? blockS / state_.weightS : 1.0f;
    for (int i = 0; i < 3; ++i) state_.biasDps[i] += k * (blockMeanDps[i] - state_.biasDps[i]);
  } else {
    copy3(state_.biasDps, blockMeanDps);
  }
  clip();
}

void GyrBiasEstimator::ageSinceRest(Scalar blockS) {
  // Up to an hour: the tolerance is then far beyond any bias, and the float still counts blocks.
  if (state_.sinceRestS >= 0.0f && state_.sinceRestS < 3600.0f) state_.sinceRestS += blockS;
}

void GyrBiasEstimator::waitAtRest(Scalar blockS) {
  state_.resting = false;
  ageSinceRest(blockS);
}

void GyrBiasEstimator::updateInMotion(const Scalar correctionWorldRad[3], Scalar blockS) {
  state_.resting = false;
  ageSinceRest(blockS);
  state_.weightS -= state_.weightS * lowPassGain(blockS, invMaxWeight_);
  if (!(motionGainDegPerRad_ > 0.0f)) return;  // no estimation in motion (tauBiasMotionS 0)
  // −correction = LP(R)·Δb on the world x and z axes: step along LP(R)ᵀ·(−correction).
  const Scalar cx = motionGainDegPerRad_ * correctionWorldRad[0], cz = motionGainDegPerRad_ * correctionWorldRad[2];
  const Scalar* rowsLp = state_.rows.output();
  for (int i = 0; i < 3; ++i) state_.biasDps[i] -= rowsLp[i] * cx + rowsLp[3 + i] * cz;
  clip();
}

void GyrBiasEstimator::clip() {
  for (int i = 0; i < 3; ++i) {
    const Scalar high = biasBoxHigh(state_.calibrationDps[i], clipDps_);
    const Scalar low = biasBoxLow(state_.calibrationDps[i], clipDps_);
    if (state_.biasDps[i] > high) state_.biasDps[i] = high;
    if (state_.biasDps[i] < low) state_.biasDps[i] = low;
  }
}

}  // namespace headtracker
