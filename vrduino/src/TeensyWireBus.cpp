#include "TeensyWireBus.h"

namespace {
const uint32_t kHalfPeriodUs = 5;  // 100 kHz while clocking by hand: every slave keeps up
}

void TeensyWireBus::begin() {
  Wire.begin();
  Wire.setClock(clockHz_);
}

bool TeensyWireBus::writeRegisters(uint8_t address, uint8_t reg, const uint8_t* data, uint8_t count) {
  Wire.beginTransmission(address);
  Wire.write(reg);
  if (count > 0) Wire.write(data, count);
  return Wire.endTransmission() == 0;
}

bool TeensyWireBus::readRegisters(uint8_t address, uint8_t reg, uint8_t* data, uint8_t count) {
  if (count > BUFFER_LENGTH) return false;
  Wire.beginTransmission(address);
  Wire.write(reg);
  if (Wire.endTransmission(static_cast<uint8_t>(0)) != 0) return false;  // repeated start next
  const uint8_t got = Wire.requestFrom(address, count);
  if (got != count) {
    while (Wire.available() > 0) Wire.read();
    return false;
  }
  for (uint8_t i = 0; i < count; ++i) {
    const int b = Wire.read();
    if (b < 0) return false;
    data[i] = static_cast<uint8_t>(b);
  }
  return true;
}

void TeensyWireBus::recover() {
  Wire.end();
  pinMode(sda_, INPUT_PULLUP);
  pinMode(scl_, OUTPUT_OPENDRAIN);
  digitalWrite(scl_, HIGH);
  delayMicroseconds(kHalfPeriodUs);
  for (int i = 0; i < 9 && digitalRead(sda_) == LOW; ++i) {
    digitalWrite(scl_, LOW);
    delayMicroseconds(kHalfPeriodUs);
    digitalWrite(scl_, HIGH);
    delayMicroseconds(kHalfPeriodUs);
  }
  // Stop condition: SDA goes high while SCL is high.
  pinMode(sda_, OUTPUT_OPENDRAIN);
  digitalWrite(scl_, LOW);
  digitalWrite(sda_, LOW);
  delayMicroseconds(kHalfPeriodUs);
  digitalWrite(scl_, HIGH);
  delayMicroseconds(kHalfPeriodUs);
  digitalWrite(sda_, HIGH);
  delayMicroseconds(kHalfPeriodUs);
  pinMode(sda_, INPUT);
  pinMode(scl_, INPUT);
  begin();
}
