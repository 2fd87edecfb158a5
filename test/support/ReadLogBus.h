// Test helper: a ForwardingBus (every transaction goes to another bus, a simulated chip) that notes
// each read as {I2C address, first register, byte count}, so a test can check which registers a
// driver reads against the datasheet, and how many bytes.
//
//   ReadLogBus bus(chip);
//   Mpu9250 imu(bus, clock);
//   imu.begin();
//   EXPECT_EQ(bus.reads.front(), (std::vector<int>{0x68, 0x75, 1}));   // WHO_AM_I, one byte
//
// Header-only; include as "support/ReadLogBus.h" from a test under test/.
#ifndef VRDUINO_TEST_SUPPORT_READ_LOG_BUS_H
#define VRDUINO_TEST_SUPPORT_READ_LOG_BUS_H

#include <stdint.h>

#include <vector>

#include "ForwardingBus.h"

class ReadLogBus : public ForwardingBus {
 public:
  explicit ReadLogBus(I2cBus& inner) : ForwardingBus(inner) {}
  bool readRegisters(uint8_t a, uint8_t reg, uint8_t* d, uint8_t n) override {
    reads.push_back({a, reg, n});
    return ForwardingBus::readRegisters(a, reg, d, n);
  }
  std::vector<std::vector<int>> reads;
};

#endif
