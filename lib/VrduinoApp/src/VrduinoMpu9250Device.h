// The MPU-9250 driver as an ImuDevice, with the sketch's wording of its errors, e.g.
//   "MPU-9250 not found at 0x68 (WHO_AM_I read 0x12)".
//
// With an Ak8963 it also fills ImuSample::mag / magFresh: after each gyro/accelerometer sample the
// magnetometer is read when due (every 10 ms), so mag holds the latest field (µT, sensor axes,
// ASA applied) and magFresh is true on the samples that carry a new one (about every 10th at
// 1 kHz). A magnetometer that is missing or fails leaves the 6D path untouched: the device says so
// once (notice(), e.g. "magnetometer: AK8963 ... ; heading from the gyro only (6D)"), retries
// every magRetrySamples IMU samples without further messages, and says so again when it is back.
// Without a magnetometer (or while it is not working, or before its first sample) mag is 0 and
// magFresh false.
#ifndef VRDUINO_MPU9250_DEVICE_H
#define VRDUINO_MPU9250_DEVICE_H

#include "VrduinoAk8963.h"
#include "VrduinoImuDevice.h"
#include "VrduinoMpu9250.h"

class Mpu9250Device : public ImuDevice {
 public:
  // mag: the board's AK8963 on the same bus, or nullptr for a 6D-only device. magRetrySamples:
  // IMU samples between retries of a missing or failed magnetometer (5000 = 5 s at 1 kHz).
  explicit Mpu9250Device(Mpu9250& imu, Ak8963* mag = nullptr, uint32_t magRetrySamples = 5000)
      : imu_(imu), mag_(mag), magRetrySamples_(magRetrySamples) {
    text_[0] = '\0';
    notice_[0] = '\0';
  }

  bool begin() override;
  bool failed() const override { return imu_.failed(); }
  const char* errorText() const override;
  bool read(ImuSample& s) override;
  const char* notice() override;
  // The driver's configured ranges (±8 g = 78.45 m/s² and ±2000 °/s by default).
  Scalar accRangeMps2() const override {
    return mpu9250::accelRangeG(imu_.settings().accelRange) * mpu9250::kStandardGravity;
  }
  Scalar gyrRangeDps() const override { return mpu9250::gyrRangeDps(imu_.settings().gyrRange); }

  Mpu9250& driver() { return imu_; }
  // The magnetometer driver (nullptr when none was given) and whether it is delivering samples.
  Ak8963* magnetometer() { return mag_; }
  // (True from its first sample on, so mag is never a made-up zero while it is "running".)
  bool magnetometerRunning() const override { return magRunning_ && magHaveSample_; }

 private:
  void startMagnetometer();
  void magnetometerFailed();

  Mpu9250& imu_;
  Ak8963* mag_;
  uint32_t magRetrySamples_;
  bool magRunning_ = false;
  bool magHaveSample_ = false;
  bool magEverRan_ = false;
  bool magFailureTold_ = false;
  uint32_t samplesSinceMagAttempt_ = 0;
  Scalar field_[3] = {0.0f, 0.0f, 0.0f};
  mutable char text_[160];
  char notice_[200];
  bool haveNotice_ = false;
};

#endif
