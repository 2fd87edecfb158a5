// Rest calibration as an incremental state machine: feed it one sample per loop() and the sketch
// keeps serving commands and streaming while it runs (about 1 s at 1 kHz).
//
//   cal.start();
//   loop: if (imu gave sample s && cal.running() && cal.add(s)) {   // true on the last sample
//           if (cal.state() == RestCalibration::Accepted) use cal.values(); else keep the old ones
//         }
//
// It measures the per-axis mean and unbiased variance of kSamples consecutive samples and then
// checks that the board really was at rest. Limits (RestCalibrationSettings), from the MPU-9250's
// noise densities (gyro 0.01 °/s/√Hz, accelerometer 300 µg/√Hz) over the driver's 184 Hz gyro and
// 99 Hz accelerometer low-pass bands (noise bandwidth ≈ π/2 × the −3 dB bandwidth):
//   gyro noise ≈ 0.01 · √(1.57 · 184) ≈ 0.17 °/s rms, accelerometer ≈ 0.3 mg · √(1.57 · 99) ≈ 3.7 mg
//   ≈ 0.04 m/s² rms (the ±8/±16 g quantisation step, 2.4/4.8 mm/s², adds little).
// - gyro std on any axis above 1 °/s (about 6× the noise): the board was turned or held in a hand
//   (hand tremor alone gives several °/s), so the mean is not the bias. A 1000-sample noise std
//   estimate scatters by only ±2 %, so still boards are never rejected.
// - accelerometer std on any axis above 0.2 m/s² (about 5× the noise, 20 mg): shaken, tapped or
//   carried. This also catches a slow steady turn, which the gyro variance cannot see: gravity
//   moves across the axes.
// - magnitude of the mean accelerometer vector outside 8.0 .. 11.6 m/s² (1 g ± 18 %, far beyond the
//   ±80 mg zero-g offsets): no gravity, i.e. a dead or disconnected accelerometer reading zeros.
// - any gyro bias (mean) beyond ±50 °/s: the MPU-9250's zero-rate offset is at most ±30 °/s over
//   temperature (±5 °/s at 25 °C), so this is a stuck or saturated axis, or a steady turn.
// - non-finite means or variances (samples so large their sums overflow): not a working sensor.
// Non-finite samples are skipped (not counted). VrduinoCalibrationCheck.h applies the same limits to a
// record read back from EEPROM.
#ifndef VRDUINO_REST_CALIBRATION_H
#define VRDUINO_REST_CALIBRATION_H

#include <stdint.h>

#include "VrduinoCalibrationValues.h"
#include "VrduinoImuSource.h"
#include "VrduinoImuStatistics.h"

struct RestCalibrationSettings {
  uint32_t samples = 1000;          // samples averaged
  Scalar maxGyrStdDps = 1.0f;       // largest accepted gyro standard deviation per axis, deg/s
  Scalar maxAccStdMps2 = 0.2f;      // largest accepted accelerometer standard deviation per axis, m/s²
  Scalar minGravityMps2 = 8.0f;     // accepted range of |mean accelerometer|, m/s²
  Scalar maxGravityMps2 = 11.6f;
  Scalar maxGyrBiasDps = 50.0f;     // largest accepted |gyro bias| per axis, deg/s (datasheet ±30 over temperature)
};

class RestCalibration {
 public:
  enum State : uint8_t {
    Idle,              // never started, or aborted
    Running,
    Accepted,          // values() hold the new calibration
    RejectedGyrMotion, // gyro std too high: the board turned
    RejectedAccMotion, // accelerometer std too high: the board was shaken or moved
    RejectedGravity,   // |mean acc| not about 1 g: accelerometer not working
    RejectedGyrBias,   // |gyro mean| beyond maxGyrBiasDps: stuck axis or a steady turn
    RejectedValues,    // a mean or variance is not finite: the sensor gives absurd values
  };

  explicit RestCalibration(const RestCalibrationSettings& settings = RestCalibrationSettings());

  // Starts (or restarts) a measurement from zero samples.
  void start();
  // Stops a running measurement without a result (state Idle).
  void abort();

  bool running() const { return state_ == Running; }
  State state() const { return state_; }
  bool accepted() const { return state_ == Accepted; }

  // Adds one raw sample (deg/s before bias removal, m/s²) while running; returns true when it was
  // the last one and the calibration has finished (state() says how). Does nothing otherwise.
  bool add(const ImuSample& s);

  uint32_t count() const { return stats_.count(); }
  const RestCalibrationSettings& settings() const { return settings_; }

  // After finishing: the measured values (also when rejected, to report them), the largest
  // per-axis standard deviations (deg/s, m/s²) and |mean acc| (m/s²).
  const CalibrationValues& values() const { return values_; }
  Scalar gyrStdMax() const { return gyrStdMax_; }
  Scalar accStdMax() const { return accStdMax_; }
  Scalar gravity() const { return gravity_; }
  // After RejectedGyrBias: the axis (0..2) and its mean, deg/s.
  uint8_t gyrBiasAxis() const { return gyrBiasAxis_; }

 private:
  void finish();

  RestCalibrationSettings settings_;
  State state_ = Idle;
  ImuStatistics stats_;
  CalibrationValues values_;
  Scalar gyrStdMax_ = 0.0f;
  Scalar accStdMax_ = 0.0f;
  Scalar gravity_ = 0.0f;
  uint8_t gyrBiasAxis_ = 0;
};

#endif
