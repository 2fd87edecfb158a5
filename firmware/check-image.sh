#!/usr/bin/env bash
# Prints a firmware image's flash and RAM use and the soft-float runtime routines it contains, and
# checks that the project's own code calls no double-precision routine (the Teensy 3.2 has no FPU:
# a double operation costs about twice a float one, and both are library calls).
#
# Usage: check-image.sh --board TITLE --elf FILE --flash-bytes N --ram-bytes N --fail-on-double 0|1
#                       --tool-prefix PREFIX --project-objects OBJ...
#   PREFIX is e.g. /usr/bin/arm-none-eabi- (for size, nm, objdump, c++filt).
# Exit status: 0 fine, 1 the project calls double-precision routines (with --fail-on-double 1),
# 2 bad arguments or a missing tool/file.
set -euo pipefail

board="" elf="" flash_bytes="" ram_bytes="" fail_on_double=1 prefix="arm-none-eabi-"
objects=()
while [ $# -gt 0 ]; do
  case "$1" in
    --board) board=$2; shift 2 ;;
    --elf) elf=$2; shift 2 ;;
    --flash-bytes) flash_bytes=$2; shift 2 ;;
    --ram-bytes) ram_bytes=$2; shift 2 ;;
    --fail-on-double) fail_on_double=$2; shift 2 ;;
    --tool-prefix) prefix=$2; shift 2 ;;
    --project-objects) shift; objects=("$@"); break ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "check-image: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$elf" ] || [ -z "$flash_bytes" ] || [ -z "$ram_bytes" ] || [ ${#objects[@]} -eq 0 ]; then
  echo "check-image: --elf, --flash-bytes, --ram-bytes and --project-objects are required" >&2
  exit 2
fi
[ -f "$elf" ] || { echo "check-image: no image '$elf'" >&2; exit 2; }
for tool in size nm objdump c++filt; do
  command -v "${prefix}${tool}" >/dev/null || { echo "check-image: ${prefix}${tool} not found" >&2; exit 2; }
done

# Double-precision routines: the ARM EABI helpers (__aeabi_dadd, __aeabi_dcmplt, __aeabi_cdcmple,
# __aeabi_f2d, __aeabi_i2d, ...), libgcc's generic names for them, and the double versions of the
# C math functions (sin, sqrt, atan2, ... instead of sinf, sqrtf, atan2f).
double_re='^(__aeabi_(d[a-z0-9]+|cd[a-z0-9]+|[a-z]*2d)|__(add|sub|mul|div|neg)df3|__extendsfdf2|__truncdfsf2|__fix(uns)?df[sd]i|__float(un)?[sd]idf|__(eq|ne|lt|le|gt|ge|un)df2|sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|log1p|pow|sqrt|cbrt|hypot|fmod|remainder|floor|ceil|round|trunc|lround|lrint|rint|nearbyint|fabs|fmin|fmax|copysign|ldexp|frexp|modf|strtod|atof)$'

echo "== ${board}: $(basename "$elf")"

# --- flash and RAM ---------------------------------------------------------------------------------
"${prefix}size" "$elf"
read -r text data bss < <("${prefix}size" -B "$elf" | awk 'NR == 2 { print $1, $2, $3 }')
flash=$((text + data))
ram=$((data + bss))
pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", 100.0 * a / b }'; }
echo "flash: ${flash} bytes of ${flash_bytes} ($(pct "$flash" "$flash_bytes") %)   [text ${text} + data ${data}]"
echo "RAM:   ${ram} bytes of ${ram_bytes} ($(pct "$ram" "$ram_bytes") %)   [data ${data} + bss ${bss}; static use, without stack]"
echo "(the image links the project's stand-in for the Teensyduino core; the real core adds its own code and buffers)"

# --- soft-float routines in the image --------------------------------------------------------------
aeabi=$("${prefix}nm" "$elf" | awk '$3 ~ /^__aeabi_/ { print $3 }' | sort -u | tr '\n' ' ')
echo "__aeabi_* routines in the image: ${aeabi:-none}"
doubles_in_image=$("${prefix}nm" "$elf" | awk -v re="$double_re" '$2 ~ /^[TtWw]$/ && $3 ~ re { print $3 }' | sort -u)

# Symbols the project's objects define (their functions, in the image's mangled names).
project_syms=$(for o in "${objects[@]}"; do "${prefix}nm" --defined-only "$o" | awk '{ print $3 }'; done | sort -u)

status=0

# 1. Each project object: which of its functions refer to a double-precision routine.
offenders=""
for o in "${objects[@]}"; do
  undef=$("${prefix}nm" -u "$o" | awk -v re="$double_re" '$2 ~ re { print $2 }')
  [ -n "$undef" ] || continue
  refs=$("${prefix}objdump" -r "$o" | awk -v re="$double_re" '
    /^RELOCATION RECORDS FOR \[/ { sec = $4; gsub(/[\[\]:]/, "", sec); sub(/^\.text\./, "", sec); sub(/^(startup|hot|unlikely)\./, "", sec) }
    NF >= 3 && $3 ~ re { print sec " -> " $3 }' | sort -u | "${prefix}c++filt")
  offenders+="  $(basename "$o"):"$'\n'"$(printf '%s\n' "$refs" | sed 's/^/    /')"$'\n'
done
if [ -n "$offenders" ]; then
  echo "double-precision routines referenced by the project's objects (function -> routine):"
  printf '%s' "$offenders"
  status=1
fi

# 2. The linked image: who calls each double-precision routine that is in it.
if [ -n "$doubles_in_image" ]; then
  echo "double-precision routines in the image, and their callers:"
  callers=$("${prefix}objdump" -d "$elf" | awk -v re="$double_re" '
    /^[0-9a-f]+ <.*>:$/ { fn = $2; gsub(/[<>:]/, "", fn) }
    /\t(bl|blx|b|b\.w|beq\.w|bne\.w)[ \t]/ && match($0, /<[^>+]+>/) {
      target = substr($0, RSTART + 1, RLENGTH - 2)
      if (target ~ re && target != fn) print target, fn
    }' | sort -u)
  while read -r routine; do
    [ -n "$routine" ] || continue
    line="  ${routine}:"
    found=0
    while read -r target caller; do
      [ "$target" = "$routine" ] || continue
      mark=""
      if grep -qxF -- "$caller" <<<"$project_syms"; then mark=" [PROJECT CODE]"; status=1; fi
      line+=" $(echo "$caller" | "${prefix}c++filt")${mark};"
      found=1
    done <<<"$callers"
    [ "$found" = 1 ] || line+=" (no direct caller: linked as part of a library module listed above)"
    echo "$line"
  done <<<"$doubles_in_image"
else
  echo "double-precision routines in the image: none"
fi

if [ "$status" -ne 0 ]; then
  if [ "$fail_on_double" = 1 ]; then
    echo "FAILED: the project's code calls double-precision routines on ${board} (see above)." >&2
    echo "        Use float math (sqrtf, atan2f, 0.5f literals), never print(float) or printf(\"%f\")." >&2
    exit 1
  fi
  echo "note: double-precision routines are called from the project's code (allowed on this board: it has a double FPU)"
  exit 0
fi
echo "OK: no double-precision routine is called from the project's code on ${board}."
exit 0
