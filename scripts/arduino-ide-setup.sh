#!/usr/bin/env bash
# Makes the toolkit's Arduino libraries (lib/*) visible to the Arduino IDE by linking each one into
# the sketchbook's libraries/ folder, so that vrduino/vrduino.ino builds as it is. Safe to run again.
set -euo pipefail

usage() {
  cat <<'TEXT'
Usage: scripts/arduino-ide-setup.sh [options]

Links every library of the toolkit (each lib/<Name>/ with a library.properties) into the Arduino
sketchbook's libraries/ folder, so the Arduino IDE (with Teensyduino) finds them when it builds
vrduino/vrduino.ino. Running it again changes nothing; it replaces only links and copies that it
made itself and never touches a folder of yours with the same name.

Options:
  --sketchbook DIR  the sketchbook folder (default: $ARDUINO_SKETCHBOOK, else the directory set in
                    arduino-cli's config, else ~/Arduino, else ~/Documents/Arduino)
  --copy            copy the libraries instead of linking them (for file systems without symbolic
                    links; run again after every update of the toolkit)
  --remove          remove the links and copies this script made, and nothing else
  --dry-run         only say what would be done
  -h, --help        show this help

Afterwards open vrduino/vrduino.ino in the Arduino IDE, pick Tools > Board > Teensy 3.2 / 3.1 and
upload. Exit status: 0 done, 1 a library could not be set up, 2 bad usage.
TEXT
}

die_usage() {
  echo "arduino-ide-setup: $1" >&2
  echo "Try 'scripts/arduino-ide-setup.sh --help'." >&2
  exit 2
}

sketchbook=""
mode=link
dry=0
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --sketchbook)
      [ $# -ge 2 ] || die_usage "--sketchbook needs a folder"
      sketchbook="$2"; shift 2 ;;
    --sketchbook=*) sketchbook="${1#--sketchbook=}"; shift ;;
    --copy) mode=copy; shift ;;
    --remove) mode=remove; shift ;;
    --dry-run) dry=1; shift ;;
    *) die_usage "unknown option '$1'" ;;
  esac
done

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
marker=".vrduino-toolkit-copy"

if [ -z "$sketchbook" ] && [ -n "${ARDUINO_SKETCHBOOK:-}" ]; then sketchbook="$ARDUINO_SKETCHBOOK"; fi
if [ -z "$sketchbook" ] && command -v arduino-cli >/dev/null 2>&1; then
  sketchbook="$(arduino-cli config get directories.user 2>/dev/null || true)"
fi
if [ -z "$sketchbook" ]; then
  if [ -d "$HOME/Arduino" ] || [ ! -d "$HOME/Documents/Arduino" ]; then
    sketchbook="$HOME/Arduino"
  else
    sketchbook="$HOME/Documents/Arduino"
  fi
fi
if [ -e "$sketchbook" ] && [ ! -d "$sketchbook" ]; then
  echo "arduino-ide-setup: the sketchbook '$sketchbook' is not a folder" >&2
  exit 1
fi
libraries="$sketchbook/libraries"

run() {
  if [ "$dry" = 1 ]; then echo "  would run: $*"; else "$@"; fi
}

shopt -s nullglob
props=("$repo"/lib/*/library.properties)
if [ ${#props[@]} -eq 0 ]; then
  echo "arduino-ide-setup: no libraries found under $repo/lib" >&2
  exit 1
fi

echo "Sketchbook libraries folder: $libraries"
if [ "$mode" != remove ] && [ ! -d "$libraries" ]; then
  echo "  creating it"
  run mkdir -p "$libraries"
fi

failed=0
for p in "${props[@]}"; do
  src="$(dirname "$p")"
  name="$(basename "$src")"
  dest="$libraries/$name"
  ours=0
  if [ -L "$dest" ]; then
    target="$(readlink "$dest")"
    case "$target" in "$repo"/lib/*) ours=1 ;; esac
  elif [ -d "$dest" ] && [ -f "$dest/$marker" ]; then
    ours=1
  fi

  if [ "$mode" = remove ]; then
    if [ "$ours" = 1 ]; then
      echo "  $name: removing"
      run rm -rf "$dest"
    elif [ -e "$dest" ] || [ -L "$dest" ]; then
      echo "  $name: left alone (not made by this script)"
    fi
    continue
  fi

  if [ -e "$dest" ] || [ -L "$dest" ]; then
    if [ "$ours" = 0 ]; then
      echo "  $name: SKIPPED: $dest exists and was not made by this script; move it away and run again" >&2
      failed=1
      continue
    fi
    if [ "$mode" = link ] && [ -L "$dest" ] && [ "$(readlink "$dest")" = "$src" ]; then
      echo "  $name: already linked"
      continue
    fi
    run rm -rf "$dest"
  fi
  if [ "$mode" = link ]; then
    echo "  $name: linking -> $src"
    run ln -s "$src" "$dest"
  else
    echo "  $name: copying from $src"
    run cp -R "$src" "$dest"
    run touch "$dest/$marker"
  fi
done

if [ "$failed" = 1 ]; then
  echo "Some libraries were not set up (see above)." >&2
  exit 1
fi
if [ "$mode" = remove ]; then
  echo "Done."
else
  echo "Done. Restart the Arduino IDE if it is open, then open $repo/vrduino/vrduino.ino."
fi
