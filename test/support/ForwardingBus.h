// Test helper: an I2cBus that passes every transaction to another bus (a simulated chip). Tests
// derive from it and override only the transaction they change: lose a write, log the reads,
// replace the bytes read.
//
//   class LosingBus : public ForwardingBus { ... bool writeRegisters(...) override; };
//
// Header-only; include as "support/ForwardingBus.h" from a test under test/.
#ifndef VRDUINO_TEST_SUPPORT_FORWARDING_BUS_H
#define VRDUINO_TEST_SUPPORT_FORWARDING_BUS_H

#include <stdint.h>

#include "VrduinoI2cBus.h"

class ForwardingBus : public I2cBus {
 public:
  explicit ForwardingBus(I2cBus& inner) : inner_(inner) {}
  bool writeRegisters(uint8_t a, uint8_t reg, const uint8_t* d, uint8_t n) override {
    return inner_.writeRegisters(a, reg, d, n);
  }
  bool readRegisters(uint8_t a, uint8_t reg, uint8_t* d, uint8_t n) override {
    return inner_.readRegisters(a, reg, d, n);
  }
  void recover() override { inner_.recover(); }

 private:
  I2cBus& inner_;
};

#endif
