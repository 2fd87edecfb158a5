#!/usr/bin/env bash
# Fuzzes the VRduino toolkit with libFuzzer (clang, AddressSanitizer + UndefinedBehaviorSanitizer):
#   fuzz_protocol     the sketch's command bytes (VrduinoApp, lib/SerialProtocol)
#   fuzz_recording    the recording CSV reader (host/recording)
#   fuzz_calibration  the EEPROM calibration record (lib/Calibration)
#   fuzz_trackers     OrientationTracker / HeadTracker (6D, 9D) updates and the magnetometer fit check on extreme floats
# Each target first runs every input of its checked-in corpus fuzz/corpus/<target>/ (the regression
# part), then mutates for the given time. New inputs go to build-fuzz/corpus/<target>/, findings
# (crash-*, timeout-*, oom-*) to build-fuzz/findings/<target>/; fix the bug, then copy the finding
# into fuzz/corpus/<target>/ so every later run replays it.
# Usage: scripts/fuzz.sh [--seconds N | --minutes N] [TARGET...]   (N whole, 1 to 9999999; default: 5 seconds each, all targets)
#   scripts/test-all.sh runs the short default; the long run is e.g. scripts/fuzz.sh --minutes 10
set -euo pipefail
cd "$(dirname "$0")/.."

# "whole NAME UNIT VALUE": VALUE as a whole number >= 1 (0 would be libFuzzer's "no time limit"),
# else a message and status 2.
whole() {
  case "$3" in
    ''|*[!0-9]*|????????*) ;;
    *) [ "$((10#$3))" -ge 1 ] && return 0 ;;
  esac
  echo "fuzz: $1 needs a whole number of $2 from 1 to 9999999, not '$3' (see scripts/fuzz.sh --help)" >&2
  exit 2
}

seconds=5
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) whole --seconds seconds "${2-}"; seconds=$((10#$2)); shift ;;
    --minutes) whole --minutes minutes "${2-}"; seconds=$((10#$2 * 60)); shift ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    fuzz_protocol|fuzz_recording|fuzz_calibration|fuzz_trackers) targets+=("$1") ;;
    *) echo "fuzz: unknown option or target '$1' (see scripts/fuzz.sh --help)" >&2; exit 2 ;;
  esac
  shift
done
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_protocol fuzz_recording fuzz_calibration fuzz_trackers)

cxx=""
for c in clang++ clang++-14; do command -v "$c" >/dev/null 2>&1 && { cxx=$c; break; }; done
if [ -z "$cxx" ]; then
  echo "fuzz: clang++ not found; install it with scripts/install-deps.sh fuzz" >&2
  exit 1
fi
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
echo "fuzz: building the targets with $cxx in build-fuzz/"
cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc 2>/dev/null || echo 2)" --target "${targets[@]}" >/dev/null

failed=0
for t in "${targets[@]}"; do
  seeds=fuzz/corpus/${t#fuzz_}
  work=build-fuzz/corpus/${t#fuzz_}
  findings=build-fuzz/findings/${t#fuzz_}
  mkdir -p "$work" "$findings"
  echo "fuzz: $t for ${seconds} s (seed corpus $seeds: $(ls "$seeds" | wc -l) inputs)"
  log=build-fuzz/$t.log
  if build-fuzz/"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
       -print_final_stats=1 -artifact_prefix="$findings/" "$work" "$seeds" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
    echo "fuzz:   ok: ${runs:-?} runs, $cov, corpus now $(ls "$work" | wc -l) inputs"
  else
    failed=1
    echo "fuzz:   FAILED: $t found a problem; the input is in $findings/, the report in $log:" >&2
    grep -E 'check failed|ERROR: |SUMMARY|runtime error' "$log" | head -5 >&2 || tail -20 "$log" >&2
  fi
done
if [ "$failed" -ne 0 ]; then exit 1; fi
echo "fuzz: every target ran without a finding"
