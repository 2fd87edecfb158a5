#!/usr/bin/env bash
# Self-test of firmware/check-image.sh (ctest firmware_double_check): a Teensy 3.2 program whose
# "project" object calls double-precision routines must fail the check and name the function;
# the same program in float must pass. Needs arm-none-eabi-g++ (ctest skips it otherwise).
# Usage: check-image-selftest.sh WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=${1:?usage: check-image-selftest.sh WORK_DIR}
mkdir -p "$work"
cd "$work"
cxx=arm-none-eabi-g++
command -v "$cxx" >/dev/null || { echo "arm-none-eabi-g++ not found"; exit 77; }
flags=(-mcpu=cortex-m4 -mthumb -mfloat-abi=soft -fsingle-precision-constant -O2 -ffunction-sections -fdata-sections)

cat > double.cpp <<'SRC'
#include <math.h>
volatile float input = 2.0f, output;
float rootOf(float x) { return static_cast<float>(sqrt(static_cast<double>(x))); }
float mulAdd(float x) { return static_cast<float>(static_cast<double>(x) * static_cast<double>(input) + static_cast<double>(input)); }
int main() { output = rootOf(input) + mulAdd(input); return 0; }
SRC
cat > single.cpp <<'SRC'
#include <math.h>
volatile float input = 2.0f, output;
float rootOf(float x) { return sqrtf(x); }
float mulAdd(float x) { return x * input + input; }
int main() { output = rootOf(input) + mulAdd(input); return 0; }
SRC

status=0
for kind in double single; do
  "$cxx" "${flags[@]}" -c $kind.cpp -o $kind.o
  "$cxx" "${flags[@]}" -Wl,--gc-sections --specs=nano.specs --specs=nosys.specs $kind.o -o $kind.elf -lm
  set +e
  out=$(bash "$here/../check-image.sh" --board "self-test $kind" --elf $kind.elf --flash-bytes 262144 \
        --ram-bytes 65536 --fail-on-double 1 --tool-prefix arm-none-eabi- --project-objects $kind.o 2>&1)
  rc=$?
  set -e
  echo "$out"
  if [ $kind = double ]; then
    [ $rc -eq 1 ] || { echo "SELF-TEST FAILED: the double-precision program passed the check (rc $rc)"; status=1; }
    grep -q 'rootOf(float) -> sqrt' <<<"$out" || { echo "SELF-TEST FAILED: rootOf's call to sqrt not named"; status=1; }
    grep -q 'mulAdd(float) -> __aeabi_dadd' <<<"$out" || { echo "SELF-TEST FAILED: mulAdd's __aeabi_dadd not named"; status=1; }
    grep -q 'PROJECT CODE' <<<"$out" || { echo "SELF-TEST FAILED: callers in the image not marked"; status=1; }
  else
    [ $rc -eq 0 ] || { echo "SELF-TEST FAILED: the single-precision program failed the check (rc $rc)"; status=1; }
  fi
done
exit $status
