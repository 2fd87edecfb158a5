// Stand-in for Teensyduino's EEPROM library: byte-addressed non-volatile memory (the Teensy 3.2 has
// 2048 bytes, the Teensy 4.0 emulates 1080 in flash). Bytes never written read 0xFF.
// get()/put() copy a trivially copyable object byte by byte, as the real library does.
#ifndef VRDUINO_ARDUINO_API_EEPROM_H
#define VRDUINO_ARDUINO_API_EEPROM_H

#include <stdint.h>

// Highest EEPROM address, as in Teensyduino's avr/eeprom.h.
#ifndef E2END
#if defined(__IMXRT1062__)
#define E2END 0x437
#else
#define E2END 0x7FF
#endif
#endif

extern "C" {
uint8_t eeprom_read_byte(const uint8_t* addr);
void eeprom_write_byte(uint8_t* addr, uint8_t value);
}

class EEPROMClass {
 public:
  // Out-of-range addresses read 0xFF and are not written.
  uint8_t read(int idx) {
    if (idx < 0 || idx > E2END) return 0xFF;
    return eeprom_read_byte(reinterpret_cast<const uint8_t*>(static_cast<uintptr_t>(idx)));
  }
  void write(int idx, uint8_t val) {
    if (idx < 0 || idx > E2END) return;
    eeprom_write_byte(reinterpret_cast<uint8_t*>(static_cast<uintptr_t>(idx)), val);
  }
  // Writes only when the stored byte differs (saves erase cycles).
  void update(int idx, uint8_t val) {
    if (read(idx) != val) write(idx, val);
  }
  uint16_t length() { return E2END + 1; }

  template <typename T>
  T& get(int idx, T& t) {
    uint8_t* p = reinterpret_cast<uint8_t*>(&t);
    for (unsigned i = 0; i < sizeof(T); ++i) p[i] = read(idx + static_cast<int>(i));
    return t;
  }
  template <typename T>
  const T& put(int idx, const T& t) {
    const uint8_t* p = reinterpret_cast<const uint8_t*>(&t);
    for (unsigned i = 0; i < sizeof(T); ++i) update(idx + static_cast<int>(i), p[i]);
    return t;
  }
};

static EEPROMClass EEPROM __attribute__((unused));

#endif
