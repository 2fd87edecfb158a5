// Teensy's Wire library as the MPU-9250 driver's I2cBus: 400 kHz, and a stuck bus freed by
// clocking SCL by hand.
#ifndef VRDUINO_TEENSY_WIRE_BUS_H
#define VRDUINO_TEENSY_WIRE_BUS_H

#include <Arduino.h>
#include <Wire.h>

#include "VrduinoI2cBus.h"

class TeensyWireBus : public I2cBus {
 public:
  // clockHz: 400 kHz, the MPU-9250's fastest I2C rate (a 14-byte burst then takes about 0.4 ms).
  // sdaPin/sclPin: Wire's pins (18/19 on the Teensy 3.2 and 4.0).
  explicit TeensyWireBus(uint32_t clockHz = 400000, uint8_t sdaPin = SDA, uint8_t sclPin = SCL)
      : clockHz_(clockHz), sda_(sdaPin), scl_(sclPin) {}

  // Starts Wire at clockHz. Call once from setup() before the driver's begin().
  void begin();

  bool writeRegisters(uint8_t address, uint8_t reg, const uint8_t* data, uint8_t count) override;
  bool readRegisters(uint8_t address, uint8_t reg, uint8_t* data, uint8_t count) override;

  // A slave interrupted mid-byte (e.g. by a reset of the Teensy) can hold SDA low forever. With Wire
  // stopped: release SDA, clock SCL up to 9 times until the slave lets SDA go, send a stop
  // condition (SDA low→high while SCL is high), then start Wire again.
  void recover() override;

 private:
  uint32_t clockHz_;
  uint8_t sda_;
  uint8_t scl_;
};

#endif
