// The Teensy's micros() as the toolkit's Clock.
#ifndef VRDUINO_ARDUINO_CLOCK_H
#define VRDUINO_ARDUINO_CLOCK_H

#include <Arduino.h>

#include "VrduinoClock.h"

class ArduinoClock : public Clock {
 public:
  uint32_t micros() override { return ::micros(); }
};

#endif
