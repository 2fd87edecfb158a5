// An IMU the sketch can start, watch and restart: the MPU-9250 driver (Mpu9250Device) or any
// always-ready ImuSource such as the simulated IMU (ImuSourceDevice).
#ifndef VRDUINO_IMU_DEVICE_H
#define VRDUINO_IMU_DEVICE_H

#include "VrduinoImuSource.h"

class ImuDevice : public ImuSource {
 public:
  // Starts (or restarts) the IMU. True when it is ready to deliver samples. May take a while
  // (the MPU-9250 needs about 110 ms) but never hangs.
  virtual bool begin() = 0;

  // True when the IMU stopped working (missing, silent, frozen) and begin() must be called again.
  virtual bool failed() const = 0;

  // One sentence for people about the latest failure, without "# ERROR: " or a newline.
  virtual const char* errorText() const = 0;

  // A message for people about a change that is not an IMU failure (e.g. the magnetometer went
  // missing: the IMU works on), without "# " or a newline, handed out once; nullptr when none.
  virtual const char* notice() { return nullptr; }

  // True while a magnetometer delivers samples (ImuSample::mag / magFresh are meaningful).
  virtual bool magnetometerRunning() const { return false; }

  // Full-scale ranges as configured (a reading at or near them is clipped): accelerometer m/s²
  // per axis, gyro deg/s per axis; 0 when unknown.
  virtual Scalar accRangeMps2() const { return 0.0f; }
  virtual Scalar gyrRangeDps() const { return 0.0f; }

 protected:
  ~ImuDevice() = default;
};

// Any ImuSource as an ImuDevice that is always ready (the simulated IMU, test fakes), with the
// source's ranges when given (m/s², deg/s; 0 = unknown).
class ImuSourceDevice : public ImuDevice {
 public:
  explicit ImuSourceDevice(ImuSource& source, Scalar accRangeMps2 = 0.0f, Scalar gyrRangeDps = 0.0f)
      : source_(source), accRangeMps2_(accRangeMps2), gyrRangeDps_(gyrRangeDps) {}
  bool begin() override { return true; }
  bool failed() const override { return false; }
  const char* errorText() const override { return "IMU gives no samples"; }
  bool read(ImuSample& s) override { return source_.read(s); }
  Scalar accRangeMps2() const override { return accRangeMps2_; }
  Scalar gyrRangeDps() const override { return gyrRangeDps_; }

 private:
  ImuSource& source_;
  Scalar accRangeMps2_, gyrRangeDps_;
};

#endif
