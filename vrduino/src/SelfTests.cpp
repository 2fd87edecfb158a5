#include "SelfTests.h"

SelfTestRunner* sketchSelfTests() { return nullptr; }
