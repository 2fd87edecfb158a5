// The on-board self-tests (test = true): whatever runs them prints its own lines to the stream and
// returns the counts; the app prints "total passes: N/M".
#ifndef VRDUINO_SELF_TEST_RUNNER_H
#define VRDUINO_SELF_TEST_RUNNER_H

#include <stdint.h>

#include "VrduinoByteStream.h"

class SelfTestRunner {
 public:
  // Runs every test case; passed ≤ total.
  virtual void run(ByteStream& out, uint32_t& passed, uint32_t& total) = 0;

 protected:
  ~SelfTestRunner() = default;
};

#endif
