// Continuous gyro bias estimation, at rest and in motion.
//
// At rest the gyro reads its bias plus noise: the estimate is a running mean of the block means,
// weighted by how many seconds of rest it already rests on (at most tauBiasRestS, so a slowly
// changing bias is followed); in motion that weight fades with the same time constant, so the
// next rest counts for more the longer the motion lasted.
//
// In motion a bias error makes the integrated orientation tilt away from gravity, and the tilt
// corrector rotates it back: the correction, taken into sensor coordinates, is minus the bias error
// times the time. The estimate follows it with time constant tauBiasMotionS (an integral term).
// Only the bias components perpendicular to gravity show up at any instant; as the board turns,
// they sweep through the sensor axes.
#ifndef VRDUINO_HEAD_TRACKER_GYRO_BIAS_ESTIMATOR_H
#define VRDUINO_HEAD_TRACKER_GYRO_BIAS_ESTIMATOR_H

#include "HeadTrackerSettings.h"

namespace headtracker {

class GyroBiasEstimator {
 public:
  explicit GyroBiasEstimator(const HeadTrackerSettings& settings);

  // Bias to the given value (deg/s, clipped), with no rest behind it yet.
  void set(const Scalar biasDps[3]);

  // A block at rest: blockMeanDps the block's mean gyro, lowPassDps the rest detector's low-pass
  // gyro (used when a rest begins), blockS the block's length.
  void updateAtRest(const Scalar blockMeanDps[3], const Scalar lowPassDps[3], Scalar blockS);

  // A block in motion: correctionSensorRad the tilt correction applied over the block, in sensor
  // coordinates (rad), blockS its length.
  void updateInMotion(const Scalar correctionSensorRad[3], Scalar blockS);

  const Scalar* bias() const { return bias_; }

 private:
  void clip();
  Scalar bias_[3];
  Scalar weightS_;  // seconds of rest behind the estimate
  bool resting_;
  Scalar restTauS_, maxWeightS_, invMaxWeight_, motionGainDegPerRad_, clip_;
};

}  // namespace headtracker

#endif
