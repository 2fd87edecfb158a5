#!/usr/bin/env bash
# ctest replay_eval_bad_recordings: vrduino-replay and vrduino-eval on recordings that are broken
# the ways real files are (issue 10): a NUL byte, a 10 MB line, a 2 GB sparse file (all NUL bytes,
# made with truncate where the file system allows it), a value beyond the float range, a zero and a
# near-zero truth quaternion. Each must end with status 1 and "FILE:LINE:COLUMN: reason" on stderr;
# a file with a UTF-8 byte-order mark must be read. Memory is bounded: unless --no-memory-limit
# (sanitizer builds reserve terabytes of address space), the tools run under ulimit -v 256 MB, so
# reading the 2 GB file into memory would fail. Prints how long each run took (not asserted).
# Usage: bad_recordings.sh PATH/TO/vrduino-replay PATH/TO/vrduino-eval WORK_DIR [--no-memory-limit]
set -uo pipefail
replay=$1 eval=$2 dir=$3/bad-recordings
limit_kb=262144
[ "${4:-}" = --no-memory-limit ] && limit_kb=unlimited
mkdir -p "$dir"
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

header='t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2'
theader="$header,truth_w,truth_x,truth_y,truth_z"
printf '%s\n0,0,0,0,0,9.81,0\n0.01,0.2\0005,0,0,0,9.81,0\n' "$header" >"$dir/nul.csv"
{ printf '%s\n' "$header"; head -c 10000000 /dev/zero | tr '\0' '7'; printf '\n'; } >"$dir/long-line.csv"
printf '%s\n0,0,0,0,0,9.81,0\n0.01,1e39,0,0,0,9.81,0\n' "$header" >"$dir/beyond-float.csv"
printf '%s\n0,0,0,0,0,9.81,0,1,0,0,0\n0.01,0,0,0,0,9.81,0,0,0,0,0\n' "$theader" >"$dir/zero-truth.csv"
printf '%s\n0,0,0,0,0,9.81,0,1e-6,0,1e-6,0\n' "$theader" >"$dir/tiny-truth.csv"
printf '\357\273\277%s,scored\n0,0,0,0,0,9.81,0,1,0,0,0,1\n0.01,0,0,0,0,9.81,0,1,0,0,0,1\n' "$theader" >"$dir/bom.csv"

# name  expected "LINE:COLUMN: reason" (extended regex)
cases=(
  "nul.csv|3:9: NUL byte"
  "long-line.csv|2:65537: line longer than 65536 characters"
  "beyond-float.csv|3:6: value '1e39' in column gyr_x_dps is beyond the float range"
  "zero-truth.csv|3:21: truth quaternion of length 0 "
  "tiny-truth.csv|2:18: truth quaternion of length 1.41421e-06 "
)
if truncate -s 2G "$dir/sparse-2GB.csv" 2>/dev/null; then
  cases+=("sparse-2GB.csv|1:1: NUL byte")
else
  echo "note: truncate -s 2G is not possible here; the sparse 2 GB file is not tried" >&2
fi

run() {  # tool file -> sets rc, err, ms
  local start end
  start=$(date +%s%N)
  err=$( (ulimit -v "$limit_kb"; "$1" "$2" >/dev/null) 2>&1)
  rc=$?
  end=$(date +%s%N)
  ms=$(((end - start) / 1000000))
}

for c in "${cases[@]}"; do
  name=${c%%|*} want=${c#*|}
  for tool in "$replay" "$eval"; do
    run "$tool" "$dir/$name"
    echo "  $(basename "$tool") $name: status $rc in $ms ms: $err" | cut -c1-200 >&2
    [ "$rc" -eq 1 ] || fail "$(basename "$tool") $name: status $rc, expected 1"
    [[ "$err" =~ ^(vrduino-[a-z]+: )?"$dir/$name":$want ]] || fail "$(basename "$tool") $name: message is not '$dir/$name:$want...': $err"
  done
done

run "$replay" "$dir/bom.csv"
[ "$rc" -eq 0 ] || fail "vrduino-replay could not read a file with a UTF-8 byte-order mark: $err"
run "$eval" "$dir/bom.csv"
[ "$rc" -eq 0 ] || fail "vrduino-eval could not read a file with a UTF-8 byte-order mark: $err"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed" >&2; exit 1; fi
echo "all bad-recording checks passed" >&2
