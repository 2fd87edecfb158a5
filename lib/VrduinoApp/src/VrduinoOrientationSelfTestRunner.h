// The sketch's test mode: the quaternion and math self-tests of lib/OrientationSelfTest (the same
// cases the host suite runs), printing one "# self-test: PASS name" / "# self-test: FAIL name: ..." line per case.
#ifndef VRDUINO_ORIENTATION_SELF_TEST_RUNNER_H
#define VRDUINO_ORIENTATION_SELF_TEST_RUNNER_H

#include "VrduinoSelfTestRunner.h"

class OrientationSelfTestRunner : public SelfTestRunner {
 public:
  void run(ByteStream& out, uint32_t& passed, uint32_t& total) override;
};

#endif
