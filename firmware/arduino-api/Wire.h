// Stand-in for Teensyduino's Wire library (I2C master), the `Wire` object of class TwoWire, with the
// real core's overload set (including its (int, int) requestFrom overloads: pass both arguments as
// the same type, e.g. requestFrom(uint8_t, uint8_t), to avoid an ambiguous call).
//
// endTransmission() returns Arduino's codes:
//   0 success, 1 data too long for the transmit buffer, 2 address not acknowledged,
//   3 data byte not acknowledged, 4 other error (bus stuck, arbitration lost, timeout).
#ifndef VRDUINO_ARDUINO_API_WIRE_H
#define VRDUINO_ARDUINO_API_WIRE_H

#include <stdint.h>

#include "Stream.h"

// Size of the transmit and receive buffers (bytes), as in Teensyduino's Wire for the Teensy 3.x.
#define BUFFER_LENGTH 32

class TwoWire : public Stream {
 public:
  // Joins the bus as master. The bus clock starts at 100 kHz.
  void begin();
  void end();
  // Bus clock in Hz (100000, 400000, ...).
  void setClock(uint32_t frequency);

  // Starts collecting the bytes of a write transaction to the 7-bit address.
  void beginTransmission(uint8_t address);
  void beginTransmission(int address) { beginTransmission(static_cast<uint8_t>(address)); }
  // Sends the collected bytes; sendStop = 0 keeps the bus (repeated start, e.g. before a read).
  uint8_t endTransmission(uint8_t sendStop);
  uint8_t endTransmission() { return endTransmission(1); }

  // Reads quantity bytes (at most BUFFER_LENGTH) from the address; returns how many were received
  // (0 when the device did not acknowledge). Then read() them one by one.
  uint8_t requestFrom(uint8_t address, uint8_t quantity, uint8_t sendStop);
  uint8_t requestFrom(uint8_t address, uint8_t quantity) { return requestFrom(address, quantity, static_cast<uint8_t>(1)); }
  uint8_t requestFrom(int address, int quantity, int sendStop) {
    return requestFrom(static_cast<uint8_t>(address), static_cast<uint8_t>(quantity), static_cast<uint8_t>(sendStop ? 1 : 0));
  }
  uint8_t requestFrom(int address, int quantity) { return requestFrom(address, quantity, 1); }

  size_t write(uint8_t data) override;
  size_t write(const uint8_t* data, size_t quantity) override;
  using Print::write;
  int available() override;
  int read() override;
  int peek() override;
  void flush() override {}
};

extern TwoWire Wire;

#endif
