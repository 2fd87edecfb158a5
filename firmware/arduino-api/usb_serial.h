// Stand-in for Teensyduino's USB serial port, the `Serial` object (class usb_serial_class). On a real
// Teensy the baud rate passed to begin() is ignored (USB runs at full speed); the stand-ins ignore it
// too. The implementation keeps its state itself, so the class has no data members here.
#ifndef VRDUINO_ARDUINO_API_USB_SERIAL_H
#define VRDUINO_ARDUINO_API_USB_SERIAL_H

#include <stdint.h>

#include "Stream.h"

class usb_serial_class : public Stream {
 public:
  void begin(long baud);
  void end();
  int available() override;
  int read() override;
  int peek() override;
  // Sends what is buffered.
  void flush() override;
  size_t write(uint8_t c) override;
  size_t write(const uint8_t* buffer, size_t size) override;
  using Print::write;
  int availableForWrite() override;
  // Baud rate the host program set (informational on USB).
  uint32_t baud();
  // True when a program on the host has the port open (the DTR line is set).
  operator bool();
};

extern usb_serial_class Serial;

#endif
