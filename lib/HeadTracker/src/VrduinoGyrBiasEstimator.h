// Continuous gyro bias estimation, at rest and in motion.
//
// At rest the gyro reads its bias plus noise: the estimate is a running mean of the block means,
// weighted by how many seconds of rest it already rests on (at most tauBiasRestS, so a slowly
// changing bias is followed); in motion that weight fades with the same time constant, so the
// next rest counts for more the longer the motion lasted.
//
// In motion (only with tauBiasMotionS > 0) a bias error Δb makes the integrated orientation R
// drift away from gravity at the world-frame rate R·Δb, and the tilt corrector rotates it back. Because the corrector works on
// low-pass-filtered gravity, its correction rate is the low-pass-filtered drift, LP(R·Δb) =
// LP(R)·Δb for a constant bias: so the estimator keeps the same low-pass filter of the two
// horizontal rows of R, and moves the estimate along LP(R)ᵀ·(−correction) with time constant
// tauBiasMotionS. Using LP(R) instead of R matters under fast rotation: the correction lags the
// drift, and R would map it onto the wrong sensor axes. Only the bias components perpendicular to
// gravity show up at any instant; as the board turns, they sweep through the sensor axes.
#ifndef VRDUINO_HEAD_TRACKER_GYRO_BIAS_ESTIMATOR_H
#define VRDUINO_HEAD_TRACKER_GYRO_BIAS_ESTIMATOR_H

#include "VrduinoHeadTrackerSettings.h"
#include "VrduinoLowPass.h"
#include "VrduinoQuaternion.h"

namespace headtracker {

class GyrBiasEstimator {
 public:
  explicit GyrBiasEstimator(const HeadTrackerSettings& settings);

  // Bias to the given value (deg/s): a calibration. It is taken as given, however large (up to
  // biasCalibrationLimitDps), and the box the estimate is learnt in from then on reaches from 0
  // to it, widened by biasClipDps on either side (calibration()): a good calibration beyond
  // 5 °/s is refined, and a wrong or stale one replaced at the next rest if the true bias is in
  // that box. measuredAtRest: it was just measured at rest and counts as one (the rest check,
  // restToleranceDps(), starts from it); otherwise there is no rest behind it, and the next rest
  // is not checked against it. A value that is not finite or beyond biasCalibrationLimitDps on
  // some axis is ignored (nothing changes).
  void set(const Scalar biasDps[3], bool measuredAtRest);

  // A block at rest: blockMeanDps the block's mean gyro, lowPassDps the rest detector's low-pass
  // gyro (used when a rest begins), blockS the block's length.
  void updateAtRest(const Scalar blockMeanDps[3], const Scalar lowPassDps[3], Scalar blockS);

  // Every block: feeds the horizontal rows of the orientation (horizontalRows()) into their
  // low-pass filter; gain is the tilt corrector's per-stage gain for a step of the block's length.
  // Without estimation in motion (tauBiasMotionS 0) nothing uses them, and they are not kept.
  void trackOrientation(const Scalar rows[6], Scalar gain);

  // A block in motion (or still, but not yet for restMinS): correctionWorldRad the tilt correction
  // applied over the block, in world coordinates (rad; the y component is 0), blockS its length.
  // The time since the last rest grows by blockS.
  void updateInMotion(const Scalar correctionWorldRad[3], Scalar blockS);

  // A block that is still, but not near the bias (RestDetector::gyrStill() without gyrAtRest()):
  // nothing is learnt and the allowance grows, but the weight of the rest behind the estimate
  // does not fade as in motion (nothing contradicted it), so that when the rest is taken at last
  // it is learnt over tauBiasRestS, not at once: a sway taken then averages out.
  void waitAtRest(Scalar blockS);

  const Scalar* bias() const { return state_.biasDps; }
  // The bias last accepted by set() (0 before). Per axis the estimate stays between 0 and it, or
  // within biasClipDps beyond either, and the rest detector takes the low-pass gyro for a bias
  // only there.
  const Scalar* calibration() const { return state_.calibrationDps; }

  // How far (deg/s, per axis) the low-pass gyro may be from bias() for the board to be taken to
  // be at rest: restBiasToleranceDps plus restBiasDriftDpsPerS per second since the estimate was last
  // learnt at rest. Negative while there is no such check: no rest learnt yet (a value given to
  // set() counts only if measured at rest: a stored calibration may be stale), or the check
  // switched off.
  Scalar restToleranceDps() const {
    return state_.sinceRestS < 0.0f ? -1.0f : toleranceDps_ + driftDpsPerS_ * state_.sinceRestS;
  }

  // Everything that changes from block to block (part of HeadTrackerState).
  struct State {
    Scalar biasDps[3] = {0.0f, 0.0f, 0.0f};
    Scalar calibrationDps[3] = {0.0f, 0.0f, 0.0f};  // the value given to set(), deg/s
    Scalar weightS = 0.0f;  // seconds of rest behind the estimate
    // Second-order low-pass of rows x and z of the rotation matrix (sensor → world).
    LowPass2<6> rows = {};
    bool resting = false;
    // Seconds since the estimate was last learnt at rest; negative before the first rest.
    Scalar sinceRestS = -1.0f;
  };
  const State& state() const { return state_; }
  void setState(const State& state) { state_ = state; }

 private:
  // Keeps the estimate in the box of calibration() on every axis (VrduinoBiasBox.h).
  void clip();
  // The time since the last rest grows by blockS (once there was one).
  void ageSinceRest(Scalar blockS);
  State state_;
  // Coefficients derived from the settings.
  Scalar restTauS_, maxWeightS_, invMaxWeight_, motionGainDegPerRad_, clipDps_;
  Scalar largestDps_;  // biasCalibrationLimitDps: the largest calibration set() takes
  Scalar toleranceDps_, driftDpsPerS_;  // restBiasToleranceDps (0: no check), restBiasDriftDpsPerS
};

}  // namespace headtracker

#endif
