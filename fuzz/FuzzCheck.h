// What every fuzz target asserts: a broken invariant prints what and where, then aborts, so that
// libFuzzer records the input as a crash (a plain assert() would vanish under NDEBUG).
#ifndef VRDUINO_FUZZ_CHECK_H
#define VRDUINO_FUZZ_CHECK_H

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "VrduinoQuaternion.h"

#define FUZZ_CHECK(cond, ...)                                                  \
  do {                                                                         \
    if (!(cond)) {                                                             \
      std::fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                       \
      std::fputc('\n', stderr);                                                \
      std::abort();                                                            \
    }                                                                          \
  } while (0)

// A rotation: finite and of unit length within tolerance.
inline bool isUnitRotation(const Quaternion& q, double tolerance = 1e-3) {
  double n2 = 0.0;
  for (double c : q.q) {
    if (!std::isfinite(c)) return false;
    n2 += c * c;
  }
  return std::fabs(std::sqrt(n2) - 1.0) <= tolerance;
}

#endif
