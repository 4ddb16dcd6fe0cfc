#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), configures once and builds incrementally into build/.
# Usage: scripts/build.sh [extra cmake args...]     Prints nothing when all is up to date, but for make's lines.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
build="${SUNSIM_BUILD_DIR:-$root/build}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
fi
cmake --build "$build" -j"$(nproc)" -- --no-print-directory >/dev/null
