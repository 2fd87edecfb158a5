// Bare-metal benchmark: instructions per update of every BenchOperation on an emulated Cortex-M.
//
// QEMU with -icount shift=0 executes one instruction per nanosecond of virtual time, and the SysTick
// (processor clock) advances with virtual time, so SysTick ticks count executed instructions, in a
// fixed ratio measured below with a loop of known length. QEMU counts INSTRUCTIONS, NOT CYCLES: it
// models no wait states, pipeline or multi-cycle instructions.
//
// Each operation runs twice from a fresh state, over N and over 2N samples; the difference of the
// two counts divided by N is the cost of one update, free of start-up and reset.
#include <stdint.h>
#include <stdio.h>

#include "BenchOperations.h"
#include "BenchSamples.h"

extern "C" volatile uint32_t g_systickWraps;

namespace {

volatile uint32_t& SYST_CSR = *reinterpret_cast<volatile uint32_t*>(0xE000E010);
volatile uint32_t& SYST_RVR = *reinterpret_cast<volatile uint32_t*>(0xE000E014);
volatile uint32_t& SYST_CVR = *reinterpret_cast<volatile uint32_t*>(0xE000E018);

uint64_t ticks() {
  uint32_t before, value, after;
  do {
    before = g_systickWraps;
    value = SYST_CVR;
    after = g_systickWraps;
  } while (before != after);
  return static_cast<uint64_t>(before) * 0x1000000u + (0xFFFFFFu - value);
}

// Exactly 2·n + a few instructions: "subs; bne" per iteration.
__attribute__((noinline)) void knownLoop(uint32_t n) {
  __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n));
}

// Instructions per SysTick tick, ×1000 (integer arithmetic: the printing stays free of floats).
uint64_t calibrate() {
  const uint32_t n = 1000000;
  const uint64_t t0 = ticks();
  knownLoop(n);
  const uint64_t t1 = ticks();
  knownLoop(2 * n);
  const uint64_t t2 = ticks();
  const uint64_t dt = (t2 - t1) - (t1 - t0);  // ticks of n iterations = 2n instructions
  return (2000ull * n + dt / 2) / dt;
}

uint64_t timeRun(const BenchOperation& op, uint32_t n) {
  op.reset();
  const uint64_t t0 = ticks();
  op.run(n);
  return ticks() - t0;
}

}  // namespace

int main() {
  SYST_RVR = 0xFFFFFF;
  SYST_CVR = 0;
  SYST_CSR = 7;  // enable, interrupt on wrap, processor clock
  knownLoop(1000);  // let the first reload happen before anything is timed

#if defined(VRDUINO_BENCH_CPU_NAME)
  const char* cpu = VRDUINO_BENCH_CPU_NAME;
#else
  const char* cpu = "unknown";
#endif
  const uint64_t milliInstrPerTick = calibrate();
  printf("BENCH-CPU %s\n", cpu);
  printf("BENCH-CALIBRATION instructions_per_systick_tick=%lu.%03lu\n",
         static_cast<unsigned long>(milliInstrPerTick / 1000), static_cast<unsigned long>(milliInstrPerTick % 1000));
  printf("BENCH-NOTE QEMU counts instructions, not cycles\n");
  const uint32_t n = kBenchSampleCount;
  for (uint32_t k = 0; k < kBenchOperationCount; ++k) {
    const BenchOperation& op = kBenchOperations[k];
    const uint64_t once = timeRun(op, n);
    const uint64_t twice = timeRun(op, 2 * n);
    const int64_t diff = static_cast<int64_t>(twice) - static_cast<int64_t>(once);
    // instructions per update ×10, rounded
    const int64_t tenths = (diff * static_cast<int64_t>(milliInstrPerTick) + 50 * n) / (100 * static_cast<int64_t>(n));
    printf("BENCH-OP %s %ld.%ld %08lx %s\n", op.id, static_cast<long>(tenths / 10), static_cast<long>(tenths % 10),
           static_cast<unsigned long>(benchResultChecksum()), op.description);
  }
  printf("BENCH-DONE samples=%lu\n", static_cast<unsigned long>(n));
  return 0;
}
