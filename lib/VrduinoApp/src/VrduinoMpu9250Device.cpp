#include "VrduinoMpu9250Device.h"

#include "VrduinoLineWriter.h"

bool Mpu9250Device::begin() { return imu_.begin() == Mpu9250::kOk; }

const char* Mpu9250Device::errorText() const {
  LineWriter w(text_, sizeof text_);
  switch (imu_.error()) {
    case Mpu9250::kWrongId:
      w.text("MPU-9250 not found at 0x").hexByte(imu_.settings().address).text(" (WHO_AM_I read 0x");
      w.hexByte(imu_.whoAmI()).text(", expected 0x71 or 0x73)");
      break;
    case Mpu9250::kBusError:
    case Mpu9250::kNotStarted:
      w.text("MPU-9250 not found at 0x").hexByte(imu_.settings().address);
      w.text(" (WHO_AM_I read failed: ").text(imu_.lastError()).text(")");
      break;
    default:
      w.text("MPU-9250: ").text(imu_.lastError());
      break;
  }
  if (w.overflowed()) return imu_.lastError();
  return text_;
}
