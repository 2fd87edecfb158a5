// Parameters of the HeadTracker, with units. The defaults are the recommended values (see
// docs/head-tracker.md for what each one does and how they were chosen). tauAccS,
// tauSensitivityS, sensitivityHeading and tauBiasMotionS were chosen by vrduino-eval
// --cross-validate (its declared grid, the rule for data-adaptive components, then the search on
// all trials); the others are physical or carried over from the first version.
//
// Every gain is a time constant in seconds, so the filter behaves the same at any sample rate.
#ifndef VRDUINO_HEAD_TRACKER_SETTINGS_H
#define VRDUINO_HEAD_TRACKER_SETTINGS_H

#include "VrduinoMagneticHeadingSettings.h"
#include "VrduinoScalar.h"

struct HeadTrackerSettings {
  // --- tilt correction -----------------------------------------------------------------------
  // Time constant of the low-pass filter on the world-frame accelerometer, in motion (s). The tilt
  // follows gravity with this time constant; linear acceleration shorter than it is averaged out.
  Scalar tauAccS = 2.0f;
  // The same while the board is at rest (s): no linear acceleration, so gravity can be trusted more.
  Scalar tauAccRestS = 1.5f;
  // Expected magnitude of gravity (m/s²) and the largest deviation of |acc| from it that a sample
  // may have to be used for tilt (m/s²); samples further off are not used for tilt. Wide on
  // purpose: the world-frame average cancels linear acceleration only if it sees all of it (on
  // BROAD a tolerance of 2.5 m/s² made the fast translation trial's inclination 22.9° instead of
  // 0.5°), so at 100 it only drops impacts beyond about 11 g, whose values are not trustworthy.
  // Narrow it for a sensor whose large readings are known to be wrong.
  Scalar gravityMps2 = 9.81f;
  Scalar accMagnitudeToleranceMps2 = 100.0f;
  // An accelerometer axis at or beyond this magnitude is saturated: the sample is not used for tilt
  // (m/s²; the default is for ±16 g, where the MPU-9250 saturates at 157 m/s²). The sketch sets it
  // from the IMU's configured range (ImuDevice::accRangeMps2; the driver's ±8 g gives 78.06).
  Scalar accSaturationMps2 = 156.0f;
  // A gyro axis at or beyond this magnitude is saturated (deg/s; ±2000 °/s range): the rotation of
  // that sample is unknown, so the tilt is then re-learnt with tauAccRecoveryS for recoveryS.
  Scalar gyrSaturationDps = 1990.0f;
  Scalar tauAccRecoveryS = 0.3f;
  Scalar recoveryS = 1.0f;

  // --- rest detection ------------------------------------------------------------------------
  // The board is at rest after gyro and accelerometer stayed within the thresholds for restMinS.
  Scalar restMinS = 1.5f;
  // Time constant of the low-pass filters the rest detector compares the samples with (s).
  Scalar restTauS = 0.5f;
  // Largest RMS deviation of the gyro (deg/s) and accelerometer (m/s²) from their low-pass
  // values that still counts as rest.
  Scalar restGyrThresholdDps = 2.0f;
  Scalar restAccThresholdMps2 = 0.5f;
  // The accelerometer is smoothed with this time constant (s) before it is compared: what moves
  // the gyro bias estimate is rotation, which the gyro test sees, and slow motion, which the
  // smoothed accelerometer still shows (a first-order low-pass passes 1.6 Hz at 0.1 s), but not
  // vibration (40 Hz is divided by 25). 0 compares the raw block values and their spread, as VQF's
  // rest detector does: a board on a vibrating desk is then never at rest and its bias never learnt.
  Scalar restAccSmoothingS = 0.1f;
  // Once a bias has been learnt at rest, a later rest also needs the low-pass gyro within
  // restBiasToleranceDps of that bias on every axis (deg/s), plus restBiasDriftDpsPerS for every
  // second since the bias was last learnt (deg/s per s), so that a bias which changes while the
  // board moves is still learnt at the next rest. Without it a slow, steady turn (a swivel chair, a
  // turntable: below biasClipDps, no change to see) passes every stillness test and is learnt as
  // bias: of 90° turned at 3 °/s, 86° were lost (test ASlowSteadyTurnIsNotLearntAsBias).
  // The fastest bias change assumed is 0.01 °/s per s: a board warming by 1.2 °C a minute at the
  // datasheet's worst zero-rate change (±30 °/s over −40…85 °C, about 0.5 °/s per °C). The
  // allowance grows at twice that, because the estimate stands still while a rest waits: it
  // outgrows the gap to a bias that changes up to 0.02 °/s per s (one changing faster is not
  // followed until it slows; the check off follows it). 0.1 °/s is about how far the running mean
  // at rest (memory tauBiasRestS, 10 s) lags behind a bias changing at 0.01 °/s per s, and 14 times
  // the RMS noise of the 0.5 s low-pass gyro at rest (MPU-9250: 0.01 °/s/√Hz over 0.5 Hz); it is
  // also about how far a slow sway (a seated head) can pull the estimate (test
  // ASlowSwayLeavesTheBiasAlone: within 0.03 °/s). A tolerance of 0 switches the check off (a rest
  // is then any plausible bias, biasClipDps); restBiasDriftDpsPerS 0 keeps the allowance from
  // growing, so a bias that changed by more than the tolerance is never learnt at rest again.
  Scalar restBiasToleranceDps = 0.1f;
  Scalar restBiasDriftDpsPerS = 0.02f;

  // --- gyro bias -----------------------------------------------------------------------------
  // At rest the bias is the running mean of the gyro over the rest, with this much memory at most (s).
  Scalar tauBiasRestS = 10.0f;
  // In motion the bias follows what the tilt correction says with this time constant (s); only the
  // components perpendicular to gravity are seen at any instant, the rest as the board turns.
  // 0 disables the estimation in motion: the default, because on BROAD (whose bias does not
  // change) it fails the cross-validation's rule (docs/head-tracker.md). It stays for boards whose
  // bias drifts while they move (warming up, long sessions without rest: e.g. 300 s), and
  // vrduino-eval --cross-validate searches it.
  Scalar tauBiasMotionS = 0.0f;
  // Largest bias the estimator learns (deg/s per axis) beyond 0 or beyond the calibration given
  // to HeadTracker::setGyrBias: per axis the estimate stays between 0 and the calibration, or
  // within this beyond either, and rest is not detected while the low-pass gyro is outside that
  // box on some axis. Without a calibration the first rest cannot tell a steady turn about the
  // vertical from a bias: this bounds what it may take. 5 °/s is the MPU-9250's initial
  // zero-rate tolerance at 25 °C; over its temperature range the offset may reach ±30 °/s, so the
  // calibration itself is taken as given (the sketch's RestCalibration accepts up to ±50 °/s): a
  // calibrated board whose offset is beyond 5 °/s rests and learns like any other, and a wrong
  // or stale calibration is still replaced at the next rest, because the box keeps 0 in it.
  Scalar biasClipDps = 5.0f;
  // Largest calibration HeadTracker::setGyrBias takes (deg/s per axis; beyond it, or not finite,
  // it is ignored): the MPU-9250's zero-rate offset reaches ±30 °/s over temperature, and 50 is
  // the sketch's own limit for a calibration at rest (RestCalibrationSettings::maxGyrBiasDps).
  Scalar biasCalibrationLimitDps = 50.0f;

  // --- gyro sensitivity (common scale error), GyrSensitivityEstimator -----------------------
  // Time constant of the online estimation of the gyro's common scale error in motion (s), at
  // typical excitation; 0 disables it (a matrix set with setGyrSensitivityError still applies).
  Scalar tauSensitivityS = 10.0f;
  // Excitation below which the learning step shrinks with the regressor power (deg/s): slow or
  // no motion teaches little, below half of it nothing is learnt, and at rest nothing.
  Scalar sensitivityMinRateDps = 30.0f;
  // Largest scale error accepted, learnt or set (fraction; MPU-9250: ±3 %).
  Scalar sensitivityScaleClip = 0.03f;
  // 1: the sensitivity correction (learnt or set) turns the orientation in full; 0: only its
  // horizontal world components are applied (the tilt part), and the heading is the gyro's alone.
  // The learning sees only the horizontal drift either way. 0 by the cross-validation's rule: 1
  // is much better on BROAD's mean heading but worse on two trials (docs/head-tracker.md). Set 1
  // with a sensitivity matrix from a real calibration (setGyrSensitivityError), which is right
  // for the heading too; vrduino-eval --cross-validate searches it.
  Scalar sensitivityHeading = 0.0f;
  // Largest cross-axis term accepted (fraction; MPU-9250: ±2 %). The learning changes only the
  // diagonal, so this limits a matrix given to setGyrSensitivityError.
  Scalar sensitivityCrossClip = 0.02f;

  // --- bookkeeping ---------------------------------------------------------------------------
  // The slow parts (gravity low-pass and tilt correction, rest detection, bias) run once per this
  // period (s), on block averages; at time constants of seconds that changes nothing.
  Scalar slowPeriodS = 0.01f;
  // --- 9D: heading from the magnetometer (updateMagnetometer), off by default ------------------
  MagneticHeadingSettings magnetic;
};

#endif
