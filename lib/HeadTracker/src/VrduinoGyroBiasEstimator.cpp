#include "VrduinoGyroBiasEstimator.h"

#include "VrduinoLowPassGain.h"
#include "VrduinoVec3.h"

namespace headtracker {

GyroBiasEstimator::GyroBiasEstimator(const HeadTrackerSettings& s)
    : weightS_(0.0f),
      resting_(false),
      restTauS_(s.restTauS > 0.0f ? s.restTauS : 0.0f),
      maxWeightS_(s.tauBiasRestS > 0.0f ? s.tauBiasRestS : 0.0f),
      invMaxWeight_(inverseTimeConstant(s.tauBiasRestS)),
      motionGainDegPerRad_(s.tauBiasMotionS > 0.0f ? vrmath::kDegPerRad / s.tauBiasMotionS : 0.0f),
      clip_(s.biasClipDps > 0.0f ? s.biasClipDps : 0.0f) {
  set3(bias_, 0.0f, 0.0f, 0.0f);
  for (int i = 0; i < 6; ++i) rows1_[i] = rows2_[i] = 0.0f;
}

void GyroBiasEstimator::trackOrientation(const Scalar rows[6], Scalar gain) {
  for (int i = 0; i < 6; ++i) {
    rows1_[i] += gain * (rows[i] - rows1_[i]);
    rows2_[i] += gain * (rows1_[i] - rows2_[i]);
  }
}

void GyroBiasEstimator::set(const Scalar biasDps[3]) {
  if (allFinite3(biasDps)) copy3(bias_, biasDps);
  weightS_ = 0.0f;
  resting_ = false;
  clip();
}

void GyroBiasEstimator::updateAtRest(const Scalar blockMeanDps[3], const Scalar lowPassDps[3], Scalar blockS) {
  if (!resting_) {
    // A rest begins: the low-pass gyro already averages about restTauS of it.
    resting_ = true;
    const Scalar w = weightS_ + restTauS_;
    if (w > 0.0f) {
      const Scalar k = restTauS_ / w;
      for (int i = 0; i < 3; ++i) bias_[i] += k * (lowPassDps[i] - bias_[i]);
    }
    weightS_ = w;
  }
  weightS_ += blockS;
  if (weightS_ > maxWeightS_) weightS_ = maxWeightS_;
  if (weightS_ > 0.0f) {
    const Scalar k = blockS < weightS_ ? blockS / weightS_ : 1.0f;
    for (int i = 0; i < 3; ++i) bias_[i] += k * (blockMeanDps[i] - bias_[i]);
  } else {
    copy3(bias_, blockMeanDps);
  }
  clip();
}

void GyroBiasEstimator::updateInMotion(const Scalar correctionWorldRad[3], Scalar blockS) {
  resting_ = false;
  weightS_ -= weightS_ * lowPassGain(blockS, invMaxWeight_);
  // −correction = LP(R)·Δb on the world x and z axes: step along LP(R)ᵀ·(−correction).
  const Scalar cx = motionGainDegPerRad_ * correctionWorldRad[0], cz = motionGainDegPerRad_ * correctionWorldRad[2];
  for (int i = 0; i < 3; ++i) bias_[i] -= rows2_[i] * cx + rows2_[3 + i] * cz;
  clip();
}

void GyroBiasEstimator::clip() {
  for (int i = 0; i < 3; ++i) {
    if (bias_[i] > clip_) bias_[i] = clip_;
    if (bias_[i] < -clip_) bias_[i] = -clip_;
  }
}

}  // namespace headtracker
