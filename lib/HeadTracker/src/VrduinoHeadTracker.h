// The VRduino toolkit's recommended 6D head tracker (gyro + accelerometer, no magnetometer).
//
//  - The orientation is integrated from the bias-corrected gyro by a first-order quaternion step
//    (no trigonometry) and renormalised by one Newton step.
//  - It starts level at once: the first usable accelerometer sample sets the tilt (heading 0).
//  - Tilt follows gravity low-pass-filtered in the world frame (TiltCorrector); samples with an
//    implausible magnitude or a saturated axis are left out.
//  - The gyro bias is estimated (GyrBiasEstimator) while RestDetector says the board is at rest,
//    and optionally, slowly, from the tilt corrections in motion (tauBiasMotionS; off by default).
//  - The gyro's common scale error is learnt in motion (GyrSensitivityEstimator) and, by default,
//    corrects the tilt only (sensitivityHeading).
// All gains are time constants in seconds (HeadTrackerSettings), so the result hardly depends on
// the sample rate. See docs/head-tracker.md.
#ifndef VRDUINO_HEAD_TRACKER_H
#define VRDUINO_HEAD_TRACKER_H

#include "VrduinoGyrBiasEstimator.h"
#include "VrduinoGyrSensitivityEstimator.h"
#include "VrduinoHeadTrackerSettings.h"
#include "VrduinoHeadTrackerState.h"
#include "VrduinoHeadingCorrector.h"
#include "VrduinoQuaternion.h"
#include "VrduinoRestDetector.h"
#include "VrduinoTiltCorrector.h"

class HeadTracker {
 public:
  explicit HeadTracker(const HeadTrackerSettings& settings = HeadTrackerSettings());

  // Forget the orientation (the next sample starts from the accelerometer's tilt, heading 0, and
  // in 9D the next steady field sets the heading again); keeps the gyro bias and sensitivity estimates.
  void reset();

  // Sets the gyro bias estimate (deg/s), e.g. a calibration stored from an earlier session or set
  // by hand. It is not trusted to judge the next rest by (it may be stale): that rest replaces it.
  // Ignored if not finite or beyond settings.biasCalibrationLimitDps on some axis.
  void setGyrBias(const Scalar biasDps[3]);
  // The same for a calibration just measured with the board at rest (the sketch's start-up or 'b'
  // calibration once accepted): it counts as a rest, so the next rest must be near it
  // (restBiasToleranceDps, growing from now) and a steady turn right after is not learnt as bias.
  void setGyrBiasMeasuredAtRest(const Scalar biasDps[3]);

  // One sample: angular rate in deg/s (bias may or may not be removed: the filter estimates what
  // is left), specific force in m/s², time since the previous sample in s.
  // A non-finite or negative deltaT ignores the sample, one beyond vrmath::kMaxTimeStepS (0.1 s,
  // VrduinoTimeStep.h) is integrated as that long; a non-finite gyro skips the rotation, a
  // non-finite, saturated or implausible accelerometer sample skips the tilt correction.
  void update(const Scalar gyrDps[3], const Scalar accMps2[3], Scalar deltaT);

  // 9D (settings.magnetic.enabled): one fresh magnetometer sample, calibrated (hard and soft iron
  // removed), µT, in the same sensor axes as the gyro, called after update() of the same instant,
  // once per settings.magnetic.samplePeriodS (100 Hz on the board). Turns the orientation about the
  // world vertical only (VrduinoHeadingCorrector.h); does nothing when 9D is off or before the
  // first update(). Non-finite or zero input is ignored.
  void updateMagnetometer(const Scalar magMicroTesla[3]);

  // The 9D mode's state: reference field, disturbance (VrduinoMagneticDisturbanceDetector.h).
  const headtracker::HeadingCorrector& magneticHeading() const { return heading_; }

  // The orientation, mapping sensor coordinates to the y-up world (identity before the first
  // usable accelerometer sample), of unit length. (The state itself is brought back to unit
  // length once per block, not per sample: see integrateGyr; the copy returned here is.)
  Quaternion orientation() const;

  // Sets the gyro sensitivity error estimate Ê (row-major, clamped to the settings' limits), e.g.
  // from a previous session or a calibration: true rate = (I + Ê)·measured.
  void setGyrSensitivityError(const Scalar matrix[9]) { sensitivity_.set(matrix); }

  // The current gyro bias estimate, deg/s.
  void gyrBias(Scalar outDps[3]) const;

  // The current gyro sensitivity error estimate Ê, row-major: true rate = (I + Ê)·measured
  // (the learnt common scale error on the diagonal, plus whatever was set).
  const Scalar* gyrSensitivityError() const { return sensitivity_.matrix(); }

  // True while the board is detected at rest.
  bool atRest() const { return rest_.atRest(); }

  // True while the board is not turning, so the gyro bias is being learnt (= atRest(), or also
  // while vibration or taps shake it: HeadTrackerSettings::restAccSmoothingS).
  bool gyrAtRest() const { return rest_.gyrAtRest(); }

  // True once the tilt has been set from the accelerometer.
  bool initialised() const { return initialised_; }

  const HeadTrackerSettings& settings() const { return settings_; }

  // Everything the tracker has learnt and is in the middle of (VrduinoHeadTrackerState.h). A
  // tracker with the same settings given this state continues exactly as this one would.
  HeadTrackerState state() const;
  void setState(const HeadTrackerState& state);

 private:
  void levelFromAccelerometer(const Scalar accMps2[3]);
  void integrateGyr(const Scalar gyrDps[3], Scalar deltaT);
  void renormalise();
  void slowStep();
  void accelerometerBlockMeanWorld(const Scalar* rateRadPerS, Scalar out[3]) const;
  void applySensitivity(const Scalar rateRadPerS[3]);
  Scalar tiltInverseTau() const;

  HeadTrackerSettings settings_;
  headtracker::TiltCorrector tilt_;
  headtracker::RestDetector rest_;
  headtracker::GyrBiasEstimator bias_;
  headtracker::GyrSensitivityEstimator sensitivity_;
  headtracker::HeadingCorrector heading_;
  Quaternion q_;
  bool initialised_;
  // Coefficients derived once from the settings.
  Scalar invTauAcc_, invTauAccRest_, invTauAccRecovery_;
  Scalar accMin2_, accMax2_;
  // vrmath::kMaxTimeStepS, read from the object: on the Teensy 3.2 one instruction per sample
  // cheaper than the constant (bench-target).
  Scalar maxTimeStepS_;
  // Slow-part bookkeeping.
  Scalar blockS_;
  Scalar correctionSumRad_[3];
  Scalar accSensorSum_[3];  // usable accelerometer samples of the block, sensor frame
  int accCount_;
  int blockSamples_;
  Scalar recoveryLeftS_;
  Scalar sinceStartS_;  // time since the first sample, up to tauAccS (start-up ramp)
};

#endif
