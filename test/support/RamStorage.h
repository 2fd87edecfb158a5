// Test helper: RAM standing in for the Teensy's EEPROM (a ByteStorage). Erased cells read 0xFF, as
// on the chip; `writes` counts the bytes written, so a test can check that a record is written once.
//
//   RamStorage eeprom;              // 2048 bytes, the Teensy 3.2's EEPROM
//   RamStorage small(64);
//
// Header-only; include as "support/RamStorage.h" from a test under test/ (the fuzz targets too).
#ifndef VRDUINO_TEST_SUPPORT_RAM_STORAGE_H
#define VRDUINO_TEST_SUPPORT_RAM_STORAGE_H

#include <stddef.h>
#include <stdint.h>

#include <vector>

#include "VrduinoByteStorage.h"

class RamStorage : public ByteStorage {
 public:
  explicit RamStorage(size_t n = 2048) : bytes(n, 0xFF) {}
  size_t size() const override { return bytes.size(); }
  uint8_t read(size_t a) const override { return bytes.at(a); }
  void write(size_t a, uint8_t v) override {
    bytes.at(a) = v;
    ++writes;
  }
  std::vector<uint8_t> bytes;
  int writes = 0;
};

#endif
