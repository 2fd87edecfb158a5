#!/usr/bin/env bash
# Checks that a data symbol of a firmware image lies in flash only: its address inside the flash
# region and no copy of it in RAM. For the Teensy 4, where plain const data is copied to RAM at
# start-up and only PROGMEM data stays in flash (firmware/ld/teensy40.ld, as Teensyduino does).
#
# Usage: check-flash-only.sh --elf FILE --nm PATH --symbol TEXT --flash-start HEX --flash-end HEX
#   TEXT is part of the (mangled) symbol name, e.g. kSamples; it must match exactly one symbol.
# Prints the symbol, its address and size. Exit status: 0 in flash, 1 elsewhere (e.g. in RAM),
# 2 bad arguments, a missing tool or file, or no/several matching symbols.
set -euo pipefail

elf="" nm="" symbol="" flash_start="" flash_end=""
while [ $# -gt 0 ]; do
  case "$1" in
    --elf) elf=$2; shift 2 ;;
    --nm) nm=$2; shift 2 ;;
    --symbol) symbol=$2; shift 2 ;;
    --flash-start) flash_start=$2; shift 2 ;;
    --flash-end) flash_end=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "check-flash-only: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$elf" ] || [ -z "$nm" ] || [ -z "$symbol" ] || [ -z "$flash_start" ] || [ -z "$flash_end" ]; then
  echo "check-flash-only: --elf, --nm, --symbol, --flash-start and --flash-end are required" >&2
  exit 2
fi
[ -f "$elf" ] || { echo "check-flash-only: no image '$elf'" >&2; exit 2; }
command -v "$nm" >/dev/null || { echo "check-flash-only: $nm not found" >&2; exit 2; }

# nm -S: address size type name; an object is of type d/D (data), r/R (read-only), b/B (bss), or
# t/T when it is placed in a code output section (PROGMEM data in .text, as here).
mapfile -t found < <("$nm" -S "$elf" | awk -v s="$symbol" 'NF == 4 && index($4, s) > 0 && $3 ~ /^[dDrRbBtT]$/')
if [ ${#found[@]} -ne 1 ]; then
  echo "check-flash-only: ${#found[@]} symbols match '$symbol' in $elf (expected 1)" >&2
  printf '  %s\n' "${found[@]}" >&2
  exit 2
fi
read -r address size _ name <<<"${found[0]}"
a=$((16#$address)) n=$((16#$size))
if [ "$a" -ge $((flash_start)) ] && [ $((a + n)) -le $((flash_end)) ]; then
  printf '%s: %s (%d bytes) at 0x%s: in flash only\n' "$(basename "$elf")" "$name" "$n" "$address"
  exit 0
fi
printf '%s: %s (%d bytes) at 0x%s is NOT in flash (0x%x-0x%x): it is copied to RAM; mark it PROGMEM\n' \
  "$(basename "$elf")" "$name" "$n" "$address" $((flash_start)) $((flash_end)) >&2
exit 1
