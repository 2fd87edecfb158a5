// Heading from the magnetometer (the HeadTracker's 9D mode).
//
// Each calibrated field sample (sensor axes, µT) is rotated into the tilt-corrected y-up world with
// the tracker's orientation. Its horizontal part (x, z) gives the heading error: the angle about
// the world vertical from where the field points to where the reference says north is. The
// correction turns the orientation about the world vertical only — by gain·error per sample, gain
// 1 − exp(−T/tauHeadingS) — so the magnetometer never changes the inclination: the vertical axis of
// the world in sensor coordinates (the tilt) is the same before and after.
//
// MagneticDisturbanceDetector decides whether a sample is used (norm and dip against the learnt
// reference) and when a new field is accepted; at the start the first steady field sets the
// heading at once ("instant north": the reference direction is world −z).
//
// The correction from each field sample is cut to maxCorrectionRateDps (a limit on how fast
// anything that passes the disturbance tests can turn the view). Not limited: the start's instant
// north, and the learnt bias below, which is taken off on top (it learns from the cut correction,
// so a gyro bias larger than the limit is still learnt).
//
// The corrections also teach a gyro bias
// (tauGyrBiasS, sensor axes, only its component along the vertical is seen at any time): the bias
// b turns the heading at the rate up·b (up: the world vertical in sensor axes), which is taken off
// at every magnetometer sample, also while the field is disturbed (a PI loop on the heading). It is
// separate from the tracker's gyro bias, which is learnt at rest: while the tracker is at rest that
// estimate has the whole bias, so this part is cleared (it would count the same bias twice).
//
// No trigonometry per sample: two square roots and three divisions; the error angle is taken as its
// sine below 90° and as 2 − sine beyond (monotonic, exact to first order, only slower for large errors).
#ifndef VRDUINO_HEADING_CORRECTOR_H
#define VRDUINO_HEADING_CORRECTOR_H

#include "VrduinoMagneticDisturbanceDetector.h"
#include "VrduinoMagneticHeadingSettings.h"
#include "VrduinoQuaternion.h"

namespace headtracker {

class HeadingCorrector {
 public:
  explicit HeadingCorrector(const MagneticHeadingSettings& settings);

  bool enabled() const { return enabled_; }

  // Forgets the reference and the heading: the next steady field sets both again (keeps the bias).
  void reset();

  // One field sample (sensor axes, µT, calibrated); q the tracker's orientation (sensor → y-up
  // world, unit length up to 10⁻³). Returns true when q must be turned about the world vertical:
  // then rot holds (cos, sin) of half the angle, q ← (rot[0], 0, rot[1], 0) ⊗ q.
  // atRest: the tracker is at rest (its own bias estimate then holds the whole bias).
  bool update(const Quaternion& q, const Scalar magUt[3], bool atRest, Scalar rot[2]);

  const MagneticDisturbanceDetector& detector() const { return detector_; }
  // The heading error of the last sample used (rad, positive: the world must turn by +angle about
  // +y); 0 before the first.
  Scalar lastErrorRad() const { return state_.lastErrorRad; }
  // The gyro bias learnt from the heading corrections (deg/s, sensor axes; what is taken off the
  // heading is its component along the vertical).
  void gyrBias(Scalar outDps[3]) const;

  // Everything that changes from sample to sample (part of HeadTrackerState).
  struct State {
    MagneticDisturbanceDetector::State detector;
    Scalar lastErrorRad;     // the heading error of the last sample used, rad
    Scalar biasRadPerS[3];   // gyro bias learnt from the corrections, rad/s, sensor axes
  };
  State state() const {
    State s = state_;
    s.detector = detector_.state();
    return s;
  }
  void setState(const State& s) {
    state_ = s;
    detector_.setState(s.detector);
  }
 private:
  MagneticDisturbanceDetector detector_;
  bool enabled_;
  Scalar gain_, period_, biasGain_, biasClipRadPerS_, maxTurnRad_;
  State state_;
};

}  // namespace headtracker

#endif
