#include "PlaceholderImu.h"

#include <Wire.h>

namespace {
const uint8_t kAddress = 0x68;
const Scalar kGyrDpsPerLsb = 1.0f / 16.4f;           // ±2000 °/s
const Scalar kAccMps2PerLsb = 9.80665f / 2048.0f;    // ±16 g
int16_t word(const uint8_t* p) { return static_cast<int16_t>((p[0] << 8) | p[1]); }
}  // namespace

bool PlaceholderImu::writeRegister(uint8_t reg, uint8_t value) {
  Wire.beginTransmission(kAddress);
  Wire.write(reg);
  Wire.write(value);
  return Wire.endTransmission() == 0;
}

bool PlaceholderImu::readRegisters(uint8_t reg, uint8_t* out, uint8_t n) {
  Wire.beginTransmission(kAddress);
  Wire.write(reg);
  if (Wire.endTransmission(static_cast<uint8_t>(0)) != 0) return false;
  if (Wire.requestFrom(kAddress, n) != n) return false;
  for (uint8_t i = 0; i < n; ++i) out[i] = static_cast<uint8_t>(Wire.read());
  return true;
}

bool PlaceholderImu::begin() {
  uint8_t who = 0;
  if (!readRegisters(0x75, &who, 1) || (who != 0x71 && who != 0x73)) return false;
  writeRegister(0x6B, 0x80);  // reset
  delay(100);
  writeRegister(0x6B, 0x01);  // PLL clock
  writeRegister(0x1A, 0x01);  // DLPF 184 Hz, 1 kHz
  writeRegister(0x19, 0x00);  // 1 kHz output
  writeRegister(0x1B, 0x18);  // ±2000 °/s
  writeRegister(0x1C, 0x18);  // ±16 g
  writeRegister(0x38, 0x01);  // data-ready flag in INT_STATUS
  return true;
}

bool PlaceholderImu::read(ImuSample& s) {
  uint8_t status = 0;
  if (!readRegisters(0x3A, &status, 1) || (status & 0x01) == 0) return false;
  uint8_t raw[14];
  if (!readRegisters(0x3B, raw, 14)) return false;
  for (int i = 0; i < 3; ++i) {
    s.acc[i] = static_cast<Scalar>(word(raw + 2 * i)) * kAccMps2PerLsb;
    s.gyr[i] = static_cast<Scalar>(word(raw + 8 + 2 * i)) * kGyrDpsPerLsb;
  }
  return true;
}

void printFixed3(Print& out, Scalar v) {
  if (!(v == v)) {
    out.print("nan");
    return;
  }
  if (v < 0.0f) {
    out.print('-');
    v = -v;
  }
  if (v > 4.0e6f) v = 4.0e6f;  // keeps v·1000 within uint32_t
  const uint32_t milli = static_cast<uint32_t>(v * 1000.0f + 0.5f);
  out.print(static_cast<unsigned long>(milli / 1000u));
  out.print('.');
  const uint32_t frac = milli % 1000u;
  if (frac < 100u) out.print('0');
  if (frac < 10u) out.print('0');
  out.print(static_cast<unsigned long>(frac));
}
