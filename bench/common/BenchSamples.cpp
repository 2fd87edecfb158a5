#include "BenchSamples.h"

const BenchSample kBenchSamples[] = {
#include "BenchSamples.inc"
};
const uint32_t kBenchSampleCount = sizeof(kBenchSamples) / sizeof(kBenchSamples[0]);
