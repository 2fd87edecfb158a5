// Test helper: a Clock whose time the test sets, optionally advancing by a fixed step per read.
//
//   SettableClock clock(0xFFFFFF00u);   // start just before the 2³² µs wrap
//   clock.setStepUs(10000);             // every micros() call returns now, then adds 10 ms
//   clock.set(123);  clock.advance(500);
//
// micros() returns the current time (then adds the step, wrapping like the Teensy's counter);
// calls() counts the reads, so a test can check that code reads the clock once per sample.
// Header-only; include as "support/SettableClock.h" from a test under test/.
#ifndef VRDUINO_TEST_SUPPORT_SETTABLE_CLOCK_H
#define VRDUINO_TEST_SUPPORT_SETTABLE_CLOCK_H

#include <stdint.h>

#include "VrduinoClock.h"

class SettableClock : public Clock {
 public:
  explicit SettableClock(uint32_t startUs = 0, uint32_t stepUs = 0) : now(startUs), step(stepUs) {}

  void set(uint32_t us) { now = us; }
  void advance(uint32_t us) { now += us; }  // unsigned: wraps modulo 2³²
  void setStepUs(uint32_t us) { step = us; }

  uint32_t micros() override {
    ++callCount;
    const uint32_t t = now;
    now += step;
    return t;
  }

  uint32_t peek() const { return now; }  // the value the next micros() returns
  uint32_t calls() const { return callCount; }

 private:
  uint32_t now;
  uint32_t step;
  uint32_t callCount = 0;
};

#endif
