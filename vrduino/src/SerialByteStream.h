// The Teensy's USB Serial as the toolkit's ByteStream.
#ifndef VRDUINO_SERIAL_BYTE_STREAM_H
#define VRDUINO_SERIAL_BYTE_STREAM_H

#include <Arduino.h>

#include "VrduinoByteStream.h"

class SerialByteStream : public ByteStream {
 public:
  explicit SerialByteStream(Stream& port) : port_(port) {}
  int read() override { return port_.read(); }  // -1 when nothing is waiting
  void write(const char* data, size_t n) override {
    port_.write(reinterpret_cast<const uint8_t*>(data), n);
  }
  // Teensyduino's Serial.flush() is Serial.send_now(): the partly filled USB packet goes out now.
  void flush() override { port_.flush(); }

 private:
  Stream& port_;
};

#endif
