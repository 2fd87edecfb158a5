// The Teensy's EEPROM (2048 bytes on the Teensy 3.2) as the toolkit's ByteStorage.
#ifndef VRDUINO_EEPROM_STORAGE_H
#define VRDUINO_EEPROM_STORAGE_H

#include <EEPROM.h>

#include "VrduinoByteStorage.h"

class EepromStorage : public ByteStorage {
 public:
  size_t size() const override { return static_cast<size_t>(E2END) + 1u; }
  uint8_t read(size_t address) const override { return EEPROM.read(static_cast<int>(address)); }
  void write(size_t address, uint8_t value) override { EEPROM.write(static_cast<int>(address), value); }
};

#endif
