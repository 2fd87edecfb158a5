// Plausibility of calibration values, for a fresh rest calibration and for a record read back from
// EEPROM (whose checksum only proves that the bytes are the ones written, not that they make sense).
//
// Values are plausible when a still MPU-9250 in working order can have produced them with the
// rest calibration's limits (RestCalibrationSettings):
// - every value finite and every variance ≥ 0;
// - gyro variance per axis ≤ maxGyrStdDps², accelerometer variance ≤ maxAccStdMps2²;
// - |mean accelerometer| within minGravityMps2 .. maxGravityMps2 (gravity is there);
// - |gyro bias| per axis ≤ maxGyrBiasDps. The MPU-9250's zero-rate offset is up to ±5 °/s at 25 °C
//   and ±30 °/s over its temperature range (datasheet); the default limit of 50 °/s leaves margin
//   above that. A larger "bias" is a stuck or saturated axis, or a steady turn (e.g. a turntable)
//   mistaken for rest; subtracting it would make the board report the turn forever.
#ifndef VRDUINO_CALIBRATION_CHECK_H
#define VRDUINO_CALIBRATION_CHECK_H

#include <stdint.h>

#include "VrduinoCalibrationValues.h"
#include "VrduinoRestCalibration.h"

struct CalibrationCheck {
  enum Fault : uint8_t {
    Plausible,
    NonFinite,         // a value is NaN or infinite
    NegativeVariance,
    GyrVariance,       // value = the largest gyro variance, (deg/s)²; limit = its limit
    AccVariance,       // (m/s²)²
    Gravity,           // value = |mean acc|, m/s²; limit = the bound it crossed
    GyrBias,           // value = the gyro bias on `axis`, deg/s; limit = maxGyrBiasDps
  };
  Fault fault = Plausible;
  uint8_t axis = 0;    // 0..2 = x..y..z where one axis is at fault
  Scalar value = 0.0f;
  Scalar limit = 0.0f;

  bool plausible() const { return fault == Plausible; }
};

// The first problem found, in the order of the enum.
CalibrationCheck checkCalibration(const CalibrationValues& values,
                                  const RestCalibrationSettings& limits = RestCalibrationSettings());

// A short phrase for people, e.g. "gyro bias beyond the limit".
const char* calibrationFaultText(CalibrationCheck::Fault fault);

#endif
