#!/usr/bin/env bash
# The synthetic stress set of docs/head-tracker.md: vrduino-synth recordings with known truth, one
# per stress condition, scored by vrduino-eval (recommended filter at its defaults, with the board's
# start-up calibration, and with the bias estimation in motion). Recordings go to a temporary folder,
# deleted after.
#   scripts/stress-table.sh [BUILD_DIR] [--duration S] [--rate HZ]
# Needs build/vrduino-synth and build/vrduino-eval
# (cmake --build build --target vrduino-synth vrduino-eval).
set -euo pipefail
build=build
duration=180
rate=1000
while [ $# -gt 0 ]; do
  case "$1" in
    --help|-h) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --duration) duration="${2:?--duration needs a value}"; shift 2 ;;
    --rate) rate="${2:?--rate needs a value}"; shift 2 ;;
    -*) echo "stress-table.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) build="$1"; shift ;;
  esac
done
for tool in vrduino-synth vrduino-eval; do
  [ -x "$build/$tool" ] || { echo "stress-table.sh: $build/$tool not found; build it first (see --help)" >&2; exit 2; }
done
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
gen() {  # NAME OPTIONS...
  local name=$1; shift
  echo "generating $name ($duration s at $rate Hz)" >&2
  "$build/vrduino-synth" --out "$dir/$name.csv" --duration "$duration" --rate "$rate" --seed 7 "$@" > /dev/null
}
gen 00_baseline_datasheet_sensor
gen 01_bias_random_walk_0.02dps_per_sqrt_s --gyro-bias-walk 0.02
gen 02_bias_ramp_0.005dps_per_s --gyro-bias-ramp 0.005
gen 03_scale_error_3pct_per_axis --gyro-scale-error 0.03
gen 04_misalignment_0.5deg --misalignment-deg 0.5
gen 05_acc_bias_0.3mps2 --acc-bias 0.3
gen 06_vibration_2mps2_40hz --vibration-mps2 2 --vibration-hz 40
gen 07_no_rest_wobble_20deg --wobble-deg 20
gen 08_all_of_them --gyro-bias-walk 0.02 --gyro-bias-ramp 0.005 --gyro-scale-error 0.03 --misalignment-deg 0.5 \
  --acc-bias 0.3 --vibration-mps2 2 --wobble-deg 20
"$build/vrduino-eval" --quiet --filter recommended,recommended:calibration_samples=1000,recommended:tau_bias_motion_s=300 "$dir"
