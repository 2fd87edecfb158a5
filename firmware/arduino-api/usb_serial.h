// Stand-in for Teensyduino's USB serial port, the `Serial` object (class usb_serial_class). On a real
// Teensy the baud rate passed to begin() is ignored (USB runs at full speed); the stand-ins ignore it
// too. The implementation keeps its state itself, so the class has no data members here.
// Transmit timing on the Teensy 3.x (teensy3/usb_serial.c): a full 64-byte packet goes to the USB
// controller at once; a partly filled one waits until flush()/send_now() or until the flush timer
// (TRANSMIT_FLUSH_TIMEOUT, 5 ms, restarted by every write) runs out. Teensy 4: 75 µs. The virtual
// board models this (host/arduino/HostSerial.cpp, setSerialFlushTimeoutUs).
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
  // Sends what is buffered, including a partly filled USB packet.
  void flush() override;
  // Teensyduino's name for the same.
  void send_now();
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
