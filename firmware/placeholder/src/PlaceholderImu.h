// The placeholder sketch's minimal MPU-9250 reader (±2000 °/s, ±16 g, data-ready polling) and a
// float printer with 3 decimals that uses integer arithmetic only.
#ifndef VRDUINO_PLACEHOLDER_IMU_H
#define VRDUINO_PLACEHOLDER_IMU_H

#include <Arduino.h>

#include "ImuSource.h"

class PlaceholderImu : public ImuSource {
 public:
  // Configures the chip; false when WHO_AM_I does not answer 0x71 or 0x73.
  bool begin();
  bool read(ImuSample& s) override;

 private:
  bool writeRegister(uint8_t reg, uint8_t value);
  bool readRegisters(uint8_t reg, uint8_t* out, uint8_t n);
};

// Prints v rounded to 3 decimals ("-1.234"), without floating-point formatting.
void printFixed3(Print& out, Scalar v);

#endif
