// The benchmark's fixed table of realistic IMU samples (bench/tools/make_bench_samples.cpp):
// a simulated head movement at 1 kHz with MPU-9250 noise, shared by the target benchmark, the host
// benchmark and the fast-math tests.
#ifndef VRDUINO_BENCH_SAMPLES_H
#define VRDUINO_BENCH_SAMPLES_H

#include <stdint.h>

#include "VrduinoScalar.h"

struct BenchSample {
  Scalar gyr[3];  // deg/s, bias not removed
  Scalar acc[3];  // m/s²
  Scalar dtS;     // time since the previous sample, s
  uint32_t dtUs;  // the same in µs
};

extern const BenchSample kBenchSamples[];
extern const uint32_t kBenchSampleCount;

#endif
