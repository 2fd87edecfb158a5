// The box a gyro bias is taken in, per axis: from 0 to the calibration (the value given to
// HeadTracker::setGyrBias, 0 without one), widened by biasClipDps on either side. The bias
// estimator keeps its estimate in it, and the rest detector takes a low-pass gyro for a bias only
// inside it: a good calibration beyond biasClipDps is refined, and a wrong or stale one is
// replaced at the next rest, because 0 stays in the box.
#ifndef VRDUINO_HEAD_TRACKER_BIAS_BOX_H
#define VRDUINO_HEAD_TRACKER_BIAS_BOX_H

#include "VrduinoScalar.h"

namespace headtracker {

// The box's edges on one axis, deg/s: calibrationDps the calibration on it, clipDps biasClipDps.
inline Scalar biasBoxHigh(Scalar calibrationDps, Scalar clipDps) {
  return (calibrationDps > 0.0f ? calibrationDps : 0.0f) + clipDps;
}
inline Scalar biasBoxLow(Scalar calibrationDps, Scalar clipDps) {
  return (calibrationDps < 0.0f ? calibrationDps : 0.0f) - clipDps;
}

}  // namespace headtracker

#endif
