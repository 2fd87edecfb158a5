#!/usr/bin/env bash
# Builds vrduino/vrduino.ino the way the Arduino IDE does, with Debian's arduino-builder (the IDE's own
# sketch builder: .ino preprocessing with generated prototypes, library discovery by header name),
# in a sketchbook set up by scripts/arduino-ide-setup.sh and crowded with decoy libraries that own
# generic header names, against the project's link stand-in core (firmware/ide/platform.txt).
set -euo pipefail

usage() {
  cat <<'TEXT'
Usage: firmware/ide/ide-build.sh [options]

Compiles and links the sketch with arduino-builder for the Teensy 3.2 and the Teensy 4.0 board of
the project's stand-in platform (Teensyduino's compiler flags, -Wall), in a temporary sketchbook:
  - the toolkit's libraries linked in by scripts/arduino-ide-setup.sh, as a user does;
  - decoy libraries, each owning one generic header name that other Arduino libraries use
    (Clock.h, Scalar.h, ByteStream.h, Quaternion.h, ...) and failing with #error when included.
Fails when the sketch does not build, when a decoy is picked instead of a toolkit header, when a
toolkit header has a name without the toolkit's prefix, or when the compiler warns about the
project's own code.

Options:
  --board NAME   teensy32, teensy40 or all (default all)
  --no-decoys    build in a sketchbook with only the toolkit's libraries
  --keep DIR     build in DIR and keep it (default: a temporary folder, removed at exit)
  -h, --help     show this help
Exit status: 0 built, 1 a check failed, 2 bad usage, 77 arduino-builder or the ARM toolchain missing
(scripts/install-deps.sh firmware installs both).
TEXT
}

boards="teensy32 teensy40"
decoys=1
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --board)
      [ $# -ge 2 ] || { echo "ide-build: --board needs a name" >&2; exit 2; }
      case "$2" in teensy32|teensy40) boards="$2" ;; all) ;; *) echo "ide-build: unknown board '$2'" >&2; exit 2 ;; esac
      shift 2 ;;
    --no-decoys) decoys=0; shift ;;
    --keep)
      [ $# -ge 2 ] || { echo "ide-build: --keep needs a folder" >&2; exit 2; }
      keep="$2"; shift 2 ;;
    *) echo "ide-build: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

for tool in arduino-builder arduino-ctags arm-none-eabi-g++; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "ide-build: $tool not found (scripts/install-deps.sh firmware installs it); skipped" >&2
    exit 77
  fi
done

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
repo="$(cd "$here/../.." && pwd -P)"

# Every public header of the toolkit carries its prefix, so that no other library can claim it.
bad_names=0
for h in "$repo"/lib/*/src/*.h; do
  case "$(basename "$h")" in
    Vrduino*) ;;
    *) echo "ide-build: ${h#"$repo"/} is a public header without the 'Vrduino' prefix: another library in a sketchbook can own that name" >&2
       bad_names=1 ;;
  esac
done
[ "$bad_names" = 0 ] || exit 1

if [ -n "$keep" ]; then
  work="$keep"; mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi
work="$(cd "$work" && pwd -P)"

# The platform: hardware/<vendor>/<architecture>/ with boards.txt, platform.txt, the core and ld/.
platform="$work/hardware/vrduino/standin"
rm -rf "$platform"
mkdir -p "$platform/cores" "$work/tools"
cp "$here/boards.txt" "$here/platform.txt" "$platform/"
cp -R "$repo/firmware/arduino-api" "$platform/cores/standin"
cp -R "$repo/firmware/ld" "$platform/ld"

sketchbook="$work/sketchbook"
rm -rf "$sketchbook"
mkdir -p "$sketchbook/libraries"
"$repo/scripts/arduino-ide-setup.sh" --sketchbook "$sketchbook" >/dev/null

# Decoys: header names that libraries Teensyduino installs or users commonly have, and the generic
# names the toolkit itself used before its headers were prefixed.
decoy_headers="Clock.h Scalar.h ByteStream.h ByteStorage.h Vec3.h I2cBus.h ImuSource.h FloatBits.h
Crc16.h LowPassGain.h Quaternion.h OrientationMath.h OrientationTracker.h HeadTracker.h Mpu9250.h
MPU9250.h SerialProtocol.h Calibration.h SimulatedImu.h RestDetector.h TiltCorrector.h ImuDevice.h
LineWriter.h CalibrationStore.h CalibrationValues.h RestCalibration.h ImuStatistics.h"
if [ "$decoys" = 1 ]; then
  for h in $decoy_headers; do
    name="Decoy${h%.h}"
    mkdir -p "$sketchbook/libraries/$name/src"
    printf 'name=%s\nversion=1.0.0\nauthor=decoy\nmaintainer=decoy\nsentence=Owns %s.\nparagraph=\ncategory=Other\nurl=http://127.0.0.1/\narchitectures=*\n' \
      "${h%.h}" "$h" >"$sketchbook/libraries/$name/library.properties"
    printf '#error "the decoy library %s was used for %s: the toolkit must not rely on this header name"\n' \
      "$name" "$h" >"$sketchbook/libraries/$name/src/$h"
  done
fi

# The sketch is copied, so arduino-builder's generated files stay out of the work tree.
sketch="$work/vrduino"
rm -rf "$sketch"
cp -R "$repo/vrduino" "$sketch"

status=0
for board in $boards; do
  out="$work/build-$board"
  rm -rf "$out"; mkdir -p "$out" "$work/cache-$board"
  log="$work/$board.log"
  echo "ide-build: $board: arduino-builder ..."
  if ! arduino-builder -compile -logger=human -warnings=all \
      -hardware "$work/hardware" -tools "$work/tools" -libraries "$sketchbook/libraries" \
      -fqbn "vrduino:standin:$board" -ide-version 10819 -build-path "$out" \
      -build-cache "$work/cache-$board" "$sketch/vrduino.ino" >"$log" 2>&1; then
    echo "ide-build: $board: the build failed; the end of its log ($log):" >&2
    grep -E 'error|Error|decoy' "$log" | head -20 >&2 || true
    tail -20 "$log" >&2
    status=1
    continue
  fi
  if grep -E 'decoy|Decoy' "$log" | grep -v 'Using library' >/dev/null; then
    echo "ide-build: $board: a decoy library was involved:" >&2
    grep -E 'decoy|Decoy' "$log" >&2
    status=1
  fi
  if grep -E 'Using library Decoy|Multiple libraries were found' "$log" >/dev/null; then
    echo "ide-build: $board: the IDE had to choose between libraries for a header:" >&2
    grep -A3 -E 'Using library Decoy|Multiple libraries were found' "$log" >&2
    status=1
  fi
  # Warnings that point into the project's code (the sketch copy or the linked libraries).
  if grep -E "^($sketch|$repo|$sketchbook/libraries/[A-Za-z]+/)[^:]*:[0-9]+:[0-9]+: warning" "$log" >/dev/null; then
    echo "ide-build: $board: the compiler warns about the project's code:" >&2
    grep -E "^($sketch|$repo|$sketchbook/libraries/[A-Za-z]+/)[^:]*:[0-9]+:[0-9]+: warning" "$log" | head -20 >&2
    status=1
  fi
  size="$(arm-none-eabi-size "$out/vrduino.ino.elf" | awk 'NR==2 { printf "flash %d B (text+data), RAM %d B (data+bss)", $1 + $2, $2 + $3 }')"
  echo "ide-build: $board: built with arduino-builder, $size"
done
exit "$status"
