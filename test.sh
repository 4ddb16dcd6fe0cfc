#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every test (ctest). Usage: ./test.sh
# Three passes, each built incrementally in its own folder (a second ./test.sh only re-runs the tests):
#   1. build/       the suite (Release), with the browser test of the HTML report (ctest label "browser": headless
#                   Chromium; screenshots in build/browser-artifacts/);
#   2. build-asan/  the same suite under AddressSanitizer + UndefinedBehaviorSanitizer (SUNSIM_SANITIZE=ON,
#                   -O1 with assertions on, leaks checked; the CLI tests run the instrumented sunsim), but for the
#                   browser test (pass 1 ran it; the C++ of `report --html` is checked here by test_report_html)
#                   and the tests named "(24 h)", whole-day runs (at ASan's speed 5-8 min each; their code paths are
#                   the 2-h runs' and the model tests', which do run here);
#   3. build-fuzz-smoke/  a smoke of each libFuzzer harness (fuzz/run.sh TARGET 15: the corpus, then 15 s; built
#                   unoptimised, SUNSIM_FUZZ_SMOKE=1, which halves its compile time), if clang++ is present
#                   (scripts/setup.sh installs it).
# Between 1 and 2, the Python package (python/tests, pytest): a venv build-py/venv made once with the test
# dependencies from PyPI (installed in the background while pass 1 builds: mostly downloads; log
# build-py/test-deps.log), the package pip-installed into it, linked with build/libadcs.a (again only when its sources,
# that library or the version changed;
# CMake rebuilds incrementally in build-py/cmake-*), then pytest, which compares it with build/sunsim.
# SUNSIM_TEST_QUICK=1 ./test.sh runs pass 1 and the Python tests only (while editing; CI runs everything);
# SUNSIM_TEST_ONLY=python ./test.sh builds only build/sunsim and runs the Python tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${SUNSIM_BUILD_DIR:-$root/build}"

venv="$root/build-py/venv"
# The venv and the test dependencies from PyPI (once; mostly downloads: the full run starts it in the background
# while the C++ builds, and waits for it before the Python tests).
python_deps() {
  local py_deps stamp
  py_deps="pytest numpy pandas dask[distributed] nbclient nbformat ipykernel matplotlib scikit-build-core nanobind"
  if [ ! -x "$venv/bin/python" ]; then
    mkdir -p "$root/build-py"
    python3 -m venv "$venv" || { echo "test.sh: python3 -m venv failed (Debian: apt-get install python3-venv)" >&2; return 1; }
  fi
  stamp="$venv/.sunsim-test-deps"
  if [ "$(cat "$stamp" 2>/dev/null)" != "$py_deps" ]; then
    # shellcheck disable=SC2086
    "$venv/bin/python" -m pip install -q --upgrade pip $py_deps || return 1
    echo "$py_deps" >"$stamp"
  fi
}

python_tests() {
  local key
  # The package's inputs and the version it reports (git describe, as sunsim --version): reinstall when they change.
  # The package links build/'s libadcs.a (SUNSIM_PREBUILT_ADCS: the library the C++ tests just tested, not
  # compiled a second time; a user's `pip install .` compiles it).
  key="$( (git -C "$root" describe --always --dirty --tags 2>/dev/null || true
           cd "$root" && find CMakeLists.txt pyproject.toml cmake src include python/CMakeLists.txt python/src \
             python/sunsim data configs -type f ! -name '*.pyc' | LC_ALL=C sort | xargs sha1sum
           sha1sum "$build/libadcs.a") | sha1sum)"
  if [ "$(cat "$venv/.sunsim-installed" 2>/dev/null)" != "$key" ]; then
    local t0=$SECONDS
    "$venv/bin/python" -m pip install -q --no-build-isolation --force-reinstall --no-deps \
      -C cmake.define.SUNSIM_PREBUILT_ADCS="$build/libadcs.a" "$root"
    echo "$key" >"$venv/.sunsim-installed"
    echo "test.sh: python: sunsim built and installed into $venv in $((SECONDS - t0)) s"
  fi
  (cd "$root" && SUNSIM_BINARY="$build/sunsim" "$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests)
}

if [ "${SUNSIM_TEST_ONLY:-}" = python ]; then
  "$root/scripts/setup.sh"
  [ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j"$(nproc)" --target sunsim -- --no-print-directory >/dev/null  # and libadcs.a
  python_deps || exit 1
  python_tests
  exit 0
fi

"$root/scripts/setup.sh"
mkdir -p "$root/build-py"
deps_log="$root/build-py/test-deps.log"
python_deps >"$deps_log" 2>&1 &
deps_pid=$!
trap 'kill "$deps_pid" 2>/dev/null || true' EXIT  # a failed build does not leave pip running
"$root/scripts/build.sh"
(cd "$build" && ctest --output-on-failure -j"$(nproc)")
if ! wait "$deps_pid"; then
  cat "$deps_log" >&2
  echo "test.sh: the Python test dependencies could not be installed (log: $deps_log)" >&2
  exit 1
fi
trap - EXIT
python_tests
[ "${SUNSIM_TEST_QUICK:-0}" = 1 ] && exit 0

asan="${SUNSIM_ASAN_BUILD_DIR:-$root/build-asan}"
SUNSIM_BUILD_DIR="$asan" "$root/scripts/build.sh" -DSUNSIM_SANITIZE=ON -DSUNSIM_BUILD_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
log="$asan/Testing/test.sh.log"
mkdir -p "$asan/Testing"
if (cd "$asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j"$(nproc)" -LE browser -E "\(24 h\)" >"$log" 2>&1); then
  echo "test.sh: under ASan + UBSan ($asan): $(grep -m1 'tests passed' "$log")"
else
  cat "$log" >&2
  echo "test.sh: the suite failed under ASan + UBSan (log: $log)" >&2
  exit 1
fi

if command -v clang++ >/dev/null 2>&1; then
  for target in config igrf; do
    log="$(mktemp)"
    if SUNSIM_FUZZ_BUILD_DIR="$root/build-fuzz-smoke" SUNSIM_FUZZ_SMOKE=1 "$root/fuzz/run.sh" "$target" 15 >"$log" 2>&1; then
      echo "test.sh: fuzz_$target: $(grep -m1 -o 'Done [0-9]* runs in [0-9]* second(s)' "$log"), nothing found"
      rm -f "$log"
    else
      tail -n 40 "$log" >&2
      echo "test.sh: fuzz_$target found a problem (log: $log; inputs in build-fuzz-smoke/artifacts/$target/)" >&2
      exit 1
    fi
  done
else
  echo "test.sh: clang++ not found, fuzz smoke skipped (scripts/setup.sh installs clang)"
fi
