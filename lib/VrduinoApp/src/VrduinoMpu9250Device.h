// The MPU-9250 driver as an ImuDevice, with the sketch's wording of its errors, e.g.
//   "MPU-9250 not found at 0x68 (WHO_AM_I read 0x12)".
#ifndef VRDUINO_MPU9250_DEVICE_H
#define VRDUINO_MPU9250_DEVICE_H

#include "VrduinoImuDevice.h"
#include "VrduinoMpu9250.h"

class Mpu9250Device : public ImuDevice {
 public:
  explicit Mpu9250Device(Mpu9250& imu) : imu_(imu) { text_[0] = '\0'; }

  bool begin() override;
  bool failed() const override { return imu_.failed(); }
  const char* errorText() const override;
  bool read(ImuSample& s) override { return imu_.read(s); }

  Mpu9250& driver() { return imu_; }

 private:
  Mpu9250& imu_;
  mutable char text_[160];
};

#endif
