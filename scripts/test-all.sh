#!/usr/bin/env bash
# Sets up and runs every test of the VRduino toolkit on a Debian 12 machine:
#   1. installs what is missing (scripts/install-deps.sh all),
#   2. host build + unit/integration tests (ctest; with the firmware checks: the sketch built by
#      Debian's arduino-builder as the Arduino IDE builds it), with the course filter in the Q30
#      integer kernels of the Teensy 3.2 (VRDUINO_FIXED_POINT_KERNELS=ON, the default),
#   3. the same suite under AddressSanitizer + UndefinedBehaviorSanitizer, configured with the other
#      arithmetic (VRDUINO_FIXED_POINT_KERNELS=OFF, the float steps of the Teensy 4.0), so each
#      configuration runs the whole host suite once (with --no-sanitize: a plain build-float/ instead),
#   4. a short libFuzzer run (5 s per target, their checked-in corpora first: scripts/fuzz.sh),
#   5. the Teensy 3.2 / 4.0 firmware cross-build (sizes, no double-precision routines),
#   6. builds the benchmarks (they are run by hand: see docs/performance.md),
#   7. the web tests: node unit tests and the end-to-end browser tests.
# Usage: scripts/test-all.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test-all: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

jobs=$(nproc 2>/dev/null || echo 2)
step() { printf '\n=== %s ===\n' "$*"; }

step "dependencies"
scripts/install-deps.sh all

step "host build (fixed-point kernels: VRDUINO_FIXED_POINT_KERNELS=ON)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVRDUINO_FIXED_POINT_KERNELS=ON >/dev/null
cmake --build build -j"$jobs"

step "host tests (fixed-point kernels: VRDUINO_FIXED_POINT_KERNELS=ON)"
ctest --test-dir build --output-on-failure -j"$jobs"

# The firmware checks build with the ARM toolchain and arduino-builder, whose arithmetic is the
# per-core default (not this option): they ran in the step above.
if [ "$sanitize" -eq 1 ]; then
  step "host tests under AddressSanitizer + UndefinedBehaviorSanitizer (float steps: VRDUINO_FIXED_POINT_KERNELS=OFF)"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DVRDUINO_SANITIZE=ON -DVRDUINO_FIXED_POINT_KERNELS=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^firmware_'
else
  step "host tests (float steps: VRDUINO_FIXED_POINT_KERNELS=OFF)"
  cmake -S . -B build-float -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVRDUINO_FIXED_POINT_KERNELS=OFF >/dev/null
  cmake --build build-float -j"$jobs"
  ctest --test-dir build-float --output-on-failure -j"$jobs" -E '^firmware_'
fi

step "fuzzing (libFuzzer, 5 s per target; the long run: scripts/fuzz.sh --minutes N)"
scripts/fuzz.sh --seconds 5

if [ -f firmware/CMakeLists.txt ]; then
  step "firmware for Teensy 3.2 and 4.0"
  cmake --build build --target firmware
fi

if [ -f bench/CMakeLists.txt ]; then
  step "benchmarks (build only)"
  cmake --build build --target bench-target-build bench-host -j"$jobs"
fi

if [ -f web/package.json ]; then
  step "web tests (node unit tests and headless-browser end-to-end tests)"
  (cd web && npm test)
fi

printf '\nAll test steps passed.\n'
