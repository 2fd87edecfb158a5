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
# Only the build's progress lines (Makefiles: "[ 42%] Building ...", Ninja: "[12/80] Building ...");
# the whole output goes to build/start-build.log, and its end to stderr if the build fails (Ninja
# prints the compiler's errors on stdout).
mkdir -p build
set +e
cmake --build build --target vrduino-sim -j"$(nproc 2>/dev/null || echo 2)" 2>&1 | tee build/start-build.log \
  | { grep --line-buffered -E '^\[ *[0-9]+(%|/[0-9]+)\]' || true; }
built=${PIPESTATUS[0]}
set -e
if [ "$built" -ne 0 ]; then
  echo "start: the build of the virtual board failed; the end of build/start-build.log:" >&2
  tail -n 30 build/start-build.log >&2
  exit 1
fi

case "$choice" in
  auto) exec node web/server.js --auto ${pass[@]+"${pass[@]}"} ;;   # the board if one is plugged in
  sim) exec node web/server.js --sim ${pass[@]+"${pass[@]}"} ;;
  board) exec node web/server.js ${pass[@]+"${pass[@]}"} ;;
esac
