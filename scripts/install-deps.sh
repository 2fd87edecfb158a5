#!/usr/bin/env bash
# Installs what the VRduino toolkit needs on a Debian 12 machine, and nothing that is already there.
# Usage: scripts/install-deps.sh [host|firmware|web|fuzz|run|all]   (default: all)
#   host      compilers, CMake, GoogleTest, Google Benchmark, Eigen, GLM
#   firmware  the arm-none-eabi cross toolchain, qemu-system-arm (target builds and benchmarks) and
#             Debian's arduino-builder (the IDE-build check of the sketch)
#   web       Node.js packages of web/ (npm ci), Chromium and socat (browser tests)
#   fuzz      clang 14 and its libFuzzer runtime (libclang-rt-14-dev): scripts/fuzz.sh
#   run       what scripts/start.sh needs: host plus the Node.js packages
set -euo pipefail
cd "$(dirname "$0")/.."

want=${1:-all}
case "$want" in host|firmware|web|fuzz|run|all) ;; -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "install-deps: unknown part '$want' (host, firmware, web, fuzz, run or all)" >&2; exit 2 ;; esac

host_pkgs="cmake g++ make libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev libglm-dev"
firmware_pkgs="gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm arduino-builder"
web_pkgs="chromium socat"
fuzz_pkgs="clang-14 libclang-rt-14-dev"

pkgs=""
case "$want" in
  host) pkgs="$host_pkgs" ;;
  firmware) pkgs="$host_pkgs $firmware_pkgs" ;;
  web) pkgs="$web_pkgs" ;;
  fuzz) pkgs="$fuzz_pkgs" ;;
  run) pkgs="$host_pkgs" ;;
  all) pkgs="$host_pkgs $firmware_pkgs $web_pkgs $fuzz_pkgs" ;;
esac
command -v node >/dev/null 2>&1 || pkgs="$pkgs nodejs"
# Debian's nodejs 18 ships npm separately; NodeSource's nodejs 20 brings its own.
command -v node >/dev/null 2>&1 && ! command -v npm >/dev/null 2>&1 && pkgs="$pkgs npm"

missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done

sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"

# apt may be busy (unattended upgrades, another install): wait and retry instead of failing.
apt_retry() {
  local n=0
  until $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=120 "$@"; do
    n=$((n + 1))
    if [ "$n" -ge 5 ]; then echo "install-deps: apt-get $* failed $n times" >&2; return 1; fi
    echo "install-deps: apt-get busy or failed, retrying in $((n * 10)) s ($n/5)" >&2
    sleep $((n * 10))
  done
}

if [ -n "$missing" ]; then
  echo "install-deps: installing${missing}"
  apt_retry update -qq
  # shellcheck disable=SC2086
  apt_retry install -y -qq --no-install-recommends $missing
fi

node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if [ "$node_major" -lt 18 ]; then
  echo "install-deps: Node.js $(node --version 2>/dev/null || echo missing) is too old; the web bridge needs 18 or newer (20 recommended)" >&2
  exit 1
elif [ "$node_major" -lt 20 ]; then
  echo "install-deps: note: Node.js $(node --version) is older than serialport 13 asks for (20); it usually works, Node.js 20 is what CI uses" >&2
fi

if [ "$want" = web ] || [ "$want" = run ] || [ "$want" = all ]; then
  if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
    echo "install-deps: npm ci in web/"
    n=0
    until (cd web && npm ci --no-audit --no-fund --loglevel=error); do
      n=$((n + 1)); [ "$n" -ge 3 ] && { echo "install-deps: npm ci failed" >&2; exit 1; }
      sleep $((n * 10))
    done
  fi
fi
