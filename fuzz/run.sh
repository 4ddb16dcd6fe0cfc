#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan, incremental) into build-fuzz/ and fuzzes one target.
# Usage: fuzz/run.sh TARGET SECONDS [libFuzzer flags...]
#   TARGET   config (adcs::parse_run_config, fuzz_config.cpp) | igrf (adcs::IgrfModel::parse, fuzz_igrf.cpp)
#   SECONDS  fuzzing time; 0 only replays the seed corpus fuzz/corpus/TARGET/ once (a regression check)
# The seed corpus is read, never written: new inputs go to build-fuzz/corpus/TARGET/ (kept between runs),
# findings to build-fuzz/artifacts/TARGET/ (crash-*, timeout-*, oom-*, leak-*). Replay one with
#   build-fuzz/fuzz/fuzz_TARGET FILE
# and, once fixed, add it to fuzz/corpus/TARGET/ (tests/test_gate.cpp replays that folder in every ./test.sh).
# Exit status: 0 when nothing was found, libFuzzer's non-zero status otherwise.
# SUNSIM_FUZZ_BUILD_DIR: the build folder (default build-fuzz/). SUNSIM_FUZZ_SMOKE=1 configures a new folder
# unoptimised (-O0, line tables): half the compile time, for ./test.sh's 15-s smoke; fuzz for long without it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 2 ] || usage
target="$1" seconds="$2"
shift 2
case "$target" in config | igrf) ;; *) usage ;; esac
[[ "$seconds" =~ ^[0-9]+$ ]] || usage
command -v clang++ >/dev/null 2>&1 || { echo "fuzz/run.sh: clang++ not found (scripts/setup.sh installs clang)" >&2; exit 2; }

build="${SUNSIM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  opt=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
  [ "${SUNSIM_FUZZ_SMOKE:-0}" = 1 ] && opt=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O0 -gline-tables-only")
  cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ "${opt[@]}" -DSUNSIM_FUZZ=ON \
    -DSUNSIM_BUILD_TESTS=OFF -DSUNSIM_BUILD_BENCH=OFF -DSUNSIM_HTML_REPORT=OFF >/dev/null
fi
cmake --build "$build" --target "fuzz_$target" -j"$(nproc)" -- --no-print-directory >/dev/null

seeds="$root/fuzz/corpus/$target"
work="$build/corpus/$target"
artifacts="$build/artifacts/$target"
mkdir -p "$work" "$artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
flags=(-dict="$root/fuzz/$target.dict" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/"
       -print_final_stats=1)
if [ "$seconds" -eq 0 ]; then
  # Each seed once, nothing else (libFuzzer runs the files given as arguments).
  exec "$build/fuzz/fuzz_$target" "${flags[@]}" "$@" "$seeds"/*
fi
exec "$build/fuzz/fuzz_$target" "${flags[@]}" -max_total_time="$seconds" "$@" "$work" "$seeds"
