// Stand-in for Teensyduino's Stream: a Print that can also be read byte by byte.
#ifndef VRDUINO_ARDUINO_API_STREAM_H
#define VRDUINO_ARDUINO_API_STREAM_H

#include "Print.h"

class Stream : public Print {
 public:
  // Bytes that can be read without waiting.
  virtual int available() = 0;
  // The next byte, or -1 when none is waiting.
  virtual int read() = 0;
  // The next byte without consuming it, or -1.
  virtual int peek() = 0;
};

#endif
