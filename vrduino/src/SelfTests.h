// The on-board self-tests for `test = true`: the quaternion and math test cases of
// lib/OrientationSelfTest (the same cases run in the host suite), behind the app's SelfTestRunner.
// Without that library the sketch still builds and reports "total passes: 0/0" with a warning.
#ifndef VRDUINO_SKETCH_SELF_TESTS_H
#define VRDUINO_SKETCH_SELF_TESTS_H

#include "SelfTestRunner.h"

// Returns the sketch's self-test runner, or nullptr when none is built in.
SelfTestRunner* sketchSelfTests();

#endif
