// Parameters of the HeadTracker's 9D mode (heading from the magnetometer), with units. Off by
// default: with enabled = 0 the tracker is exactly the 6D tracker. See docs/head-tracker.md, "9D".
//
// Tolerances and times marked "VQF" are the values of VQF 2.1's magnetic disturbance rejection
// (Laidig & Seel 2022), carried over as facts; the others are argued in the docs.
#ifndef VRDUINO_MAGNETIC_HEADING_SETTINGS_H
#define VRDUINO_MAGNETIC_HEADING_SETTINGS_H

#include "VrduinoScalar.h"

struct MagneticHeadingSettings {
  // 1: updateMagnetometer() corrects the heading (9D); 0: it does nothing (6D).
  Scalar enabled = 0.0f;
  // Time between two magnetometer samples (s): the AK8963's continuous mode 2 is 100 Hz. The gains
  // are computed once from it (no division per sample); feed one sample per period.
  Scalar samplePeriodS = 0.01f;
  // Time constant of the heading correction (s): the heading follows the field's horizontal
  // direction with it. Long enough to average the field's noise and the heading error that a tilt
  // error makes (the vertical field, tan(dip) ≈ 2.5 times larger, leaks into the horizontal), short
  // enough that a gyro heading drift of a few °/min stays below a degree (drift · tau).
  // Default 5 s: chosen by vrduino-eval --cross-validate over {5, 10, 20} s (VQF's 10 s and a
  // factor 2 each way) in every fold, with the 9D objective that counts the drift and the rate
  // limit below (docs/head-tracker.md, "9D").
  Scalar tauHeadingS = 5.0f;
  // Fastest the magnetometer may turn the heading (deg/s; 0: no limit): a correction larger than
  // this rate allows is cut to it (a robust, Huber-like correction). Why: a magnet whose field at
  // the board is mostly horizontal and across the Earth's turns the measured field by tens of
  // degrees while norm and dip stay within their tolerances (one that turns the horizontal part by
  // 17° changes the norm by about 1 % and the dip by about 1° at a dip of 60°), and every such
  // sample pulls the heading; with the limit it moves the
  // view by at most this rate times the time it passes the tests. An honest heading error (after a
  // long disturbance) is still removed, linearly instead of exponentially. 0.3 °/s: the fastest of
  // 0.5, 0.4 and 0.3 that keeps the synthetic magnet brought to 5 cm below 2° of heading error at
  // every time constant of the grid (IgnoresAMagnetCarriedTowardsTheBoard asserts it for 0.3; the
  // others were tried by changing this default), and 1.8 times the fastest
  // heading drift a 6D tracker shows on BROAD (10.2 °/min = 0.17 °/s, trial 08), so the
  // magnetometer still outruns the gyro. At tauHeadingS 5 s it leaves errors below 1.5° untouched.
  // The price: a gyro bias error above the limit is not held (the heading runs away at the
  // difference) unless tauGyrBiasS learns it; the rest detector re-learns the bias at the next rest
  // (one far from the bias learnt before once its allowance has grown, restBiasToleranceDps).
  // Not a blind value: limits on the error were tried on BROAD first (docs/head-tracker.md, "9D").
  Scalar maxCorrectionRateDps = 0.3f;
  // Time constant of the gyro bias learnt from the heading corrections (s; 0: off): the part of the
  // gyro bias that turns the heading (its component along the vertical, in sensor axes) is learnt
  // from the corrections while the field is good and keeps compensating the heading while the field
  // is disturbed. A PI loop on the heading; tauGyrBiasS ≥ 4·tauHeadingS keeps it well damped.
  // Off by default: on the BROAD trials (whose heading drift comes from the gyro's scale, not its
  // bias) it failed the rule for data-adaptive parts (tried at 40 s); it is there for boards whose
  // bias changes in motion (the warming board of the tests).
  Scalar tauGyrBiasS = 0.0f;
  // Largest bias it learns, per axis (deg/s; the MPU-9250's zero-rate offset: ±5 °/s).
  Scalar gyrBiasClipDps = 5.0f;
  // A sample is used only while its norm and dip match the reference: |norm − ref| ≤ fraction · ref
  // and |dip − ref dip| ≤ degrees (VQF: 10 %, 10°).
  Scalar normToleranceFraction = 0.1f;
  Scalar dipToleranceDeg = 10.0f;
  // Time constant of the low-pass of norm and dip that is compared with the reference (s; VQF 0.05 s).
  Scalar tauCurrentS = 0.05f;
  // Time constant with which the reference norm and dip follow a matching field (s; VQF 20 s).
  Scalar tauReferenceS = 20.0f;
  // After a disturbance the field must match the reference this long before it is used again (s; VQF 0.5 s).
  Scalar minUndisturbedS = 0.5f;
  // At the start: the first field steady (norm, dip and direction within the tolerances) for this
  // long sets the reference and the heading at once (s), "instant north".
  Scalar startSteadyS = 1.0f;
  // A new field (one that does not match the reference) replaces it only after it has been steady —
  // norm, dip and its horizontal direction in the gyro-propagated world within the tolerances — for
  // newFieldS (s; VQF: 20 s) while the board turned by at least newFieldMinTurnDeg relative to it
  // (degrees swept by the field's direction in sensor axes). The turn is what tells a field fixed
  // in the world (a new place, a steel desk) from one that turns with the board (a magnet on it).
  // 20°: a turn about the vertical moves the Earth's field in sensor axes by at most 2·(90° − dip)
  // (40° at a dip of 70°, half a turn), so much more would need the head to pitch or roll far.
  // Its reference direction is the one it has in the gyro-propagated world: no jump of the view.
  Scalar newFieldS = 20.0f;
  Scalar newFieldMinTurnDeg = 20.0f;
  Scalar newFieldDirectionToleranceDeg = 10.0f;
};

#endif
