// The guided magnetometer calibration as an incremental state machine: the user turns the board
// through all orientations for settings.durationS while every IMU sample is fed in; the fresh
// magnetometer readings go to the ellipsoid fit (VrduinoEllipsoidFit.h) and the coverage
// (VrduinoMagCoverage.h). Every progressIntervalS of sample time add() returns Progress (the
// caller prints secondsLeft() and coverage()); at the end Finished, with the result accepted or
// rejected with a reason (VrduinoMagCalibrationCheck.h).
//
//   cal.start(t);
//   every IMU sample s at time t: switch (cal.add(s, t)) { case Progress: ...; case Finished: ... }
//
// Memory: the fit's 220 bytes, the coverage's 300, a few counters. Cost: about 70 float operations
// per magnetometer sample (100 Hz), a re-centring of the fit at each progress tick, and the solve
// (a 9×9 Cholesky and a 3×3 eigen-decomposition) once at the end.
#ifndef VRDUINO_MAG_CALIBRATOR_H
#define VRDUINO_MAG_CALIBRATOR_H

#include <stdint.h>

#include "VrduinoEllipsoidFit.h"
#include "VrduinoImuSource.h"
#include "VrduinoMagCalibration.h"
#include "VrduinoMagCalibrationCheck.h"
#include "VrduinoMagCoverage.h"

struct MagCalibratorSettings {
  Scalar durationS = 20.0f;          // how long the user turns the board, s
  Scalar progressIntervalS = 0.5f;   // one progress report per this much sample time, s
  uint32_t minSamples = 200;         // fewest magnetometer readings for a fit (2 s at 100 Hz)
  Scalar noMagnetometerS = 2.0f;     // no reading at all for this long after the start: give up, s
  MagCalibrationLimits limits;
};

class MagCalibrator {
 public:
  enum State : uint8_t { Idle, Running, Accepted, Rejected };
  enum Event : uint8_t { NoEvent, Progress, Finished };

  explicit MagCalibrator(const MagCalibratorSettings& settings = MagCalibratorSettings()) : settings_(settings) {}

  void start(uint32_t nowUs);
  void abort();  // back to Idle without a result
  bool running() const { return state_ == Running; }
  State state() const { return state_; }

  // Every IMU sample while running (t: its sample time, µs, wrap-safe); readings with
  // s.magFresh and finite values are used.
  Event add(const ImuSample& s, uint32_t tUs);

  Scalar secondsLeft() const;
  int binsSeen() const { return coverage_.binsSeen(); }
  // Whether the readings so far have a centre (the best sphere through them) that their directions
  // are counted about; until then binsSeen() is 0 however the board was turned.
  bool centreKnown() const { return coverage_.hasCentre(); }
  Scalar coverage() const { return coverage_.coverage(); }
  uint32_t magSamples() const { return fit_.count(); }

  // After Finished: the calibration (also when rejected, for the message), the semi-axes of the
  // fitted ellipsoid (µT), W's axis ratio, and why it was rejected (fault Plausible when accepted).
  const MagCalibration& result() const { return result_; }
  const Scalar* axesMicroTesla() const { return axes_; }
  Scalar axisRatio() const { return axisRatio_; }
  const MagCalibrationCheck& verdict() const { return verdict_; }
  const MagCalibratorSettings& settings() const { return settings_; }

 private:
  void finish();
  void updateCentre();  // the coverage's centre from the fit's best sphere

  MagCalibratorSettings settings_;
  State state_ = Idle;
  EllipsoidFit fit_;
  MagCoverage coverage_;
  uint32_t startUs_ = 0;
  uint32_t elapsedUs_ = 0;
  uint32_t nextProgressUs_ = 0;
  MagCalibration result_;
  Scalar axes_[3] = {0.0f, 0.0f, 0.0f};
  Scalar axisRatio_ = 0.0f;
  MagCalibrationCheck verdict_;
};

#endif
