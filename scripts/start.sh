#!/usr/bin/env bash
# Sets up and runs the VRduino toolkit: builds the virtual board, starts the serial-to-WebSocket
# bridge and prints the URLs of the pages. A VRduino plugged in over USB (Teensy 16c0:0483) is used
# instead of the virtual board.
# Usage: scripts/start.sh [--sim | --board] [options of web/server.js ...]
#   --sim     use the virtual board even when a Teensy is plugged in
#   --board   wait for a real board (do not start the virtual one)
#   anything else is passed to web/server.js (see: node web/server.js --help), e.g. --http-port 9000
set -euo pipefail
cd "$(dirname "$0")/.."

choice=auto
pass=()
for arg in "$@"; do
  case "$arg" in
    --sim|--board)
      want=${arg#--}
      if [ "$choice" != auto ] && [ "$choice" != "$want" ]; then
        echo "start: --sim and --board exclude each other (see --help)" >&2
        exit 2
      fi
      choice=$want ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) pass+=("$arg") ;;
  esac
done

echo "start: checking dependencies"
scripts/install-deps.sh run

echo "start: building the virtual board (the first time takes a few minutes; its progress below)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
# Only cmake's progress lines ("[ 42%] Building ..."); errors still reach the terminal on stderr,
# and a failed build stops here (pipefail).
cmake --build build --target vrduino-sim -j"$(nproc 2>/dev/null || echo 2)" \
  | { grep --line-buffered -E '^\[ *[0-9]+%\]' || true; }

case "$choice" in
  auto) exec node web/server.js --auto ${pass[@]+"${pass[@]}"} ;;   # the board if one is plugged in
  sim) exec node web/server.js --sim ${pass[@]+"${pass[@]}"} ;;
  board) exec node web/server.js ${pass[@]+"${pass[@]}"} ;;
esac
