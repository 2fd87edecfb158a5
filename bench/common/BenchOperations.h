// The operations the benchmarks time, each as "reset the state, then run n updates over the sample
// table" (cycling through it). The target benchmark counts instructions for n = N and n = 2N and
// takes the difference, so reset and start-up cancel; the host benchmark times run() directly.
//
// Every run function is also an extern "C" symbol bench_run_<id>, so the target build can link one
// operation alone (entry = that symbol, unused sections dropped) to measure its code size.
#ifndef VRDUINO_BENCH_OPERATIONS_H
#define VRDUINO_BENCH_OPERATIONS_H

#include <stdint.h>

struct BenchOperation {
  const char* id;           // short identifier, also in bench_run_<id>
  const char* description;  // what one update is
  void (*reset)();
  void (*run)(uint32_t n);
};

extern const BenchOperation kBenchOperations[];
extern const uint32_t kBenchOperationCount;

// Folds the results of the last run into a number (keeps the compiler from dropping the work, and
// lets the host and target compare that they computed the same thing).
uint32_t benchResultChecksum();

#endif
