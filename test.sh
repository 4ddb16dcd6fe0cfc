#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every test (ctest). Usage: ./test.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/scripts/build.sh"
cd "${SUNSIM_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j"$(nproc)"
