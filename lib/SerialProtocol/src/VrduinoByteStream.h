// A byte-wide serial link: USB Serial on the Teensy, a buffer in the host tests and the virtual board.
#ifndef VRDUINO_BYTE_STREAM_H
#define VRDUINO_BYTE_STREAM_H

#include <stddef.h>

class ByteStream {
 public:
  // The next received byte (0..255), or -1 when nothing is waiting. Never blocks.
  virtual int read() = 0;

  // Sends n bytes. May block while the link's transmit buffer is full.
  virtual void write(const char* data, size_t n) = 0;

 protected:
  ~ByteStream() = default;
};

#endif
