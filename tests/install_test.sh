#!/usr/bin/env bash
# install_test.sh — the ctest `install_and_consume`: installs the built tree to a temporary prefix, moves it (a
# relocated install must still work), and checks what a user of the installed copy relies on:
#   1. the layout: bin/sunsim, include/adcs/*.hpp, lib/libadcs.*, lib/cmake/adcs/adcsConfig.cmake,
#      share/sunsim/{igrf13coeffs.txt,igrf14coeffs.txt,run-config.schema.json,configs/};
#   2. the public headers include only Eigen, the standard library and each other, and each compiles alone;
#   3. the installed sunsim finds its tables beside itself (not in the source tree), runs a shipped config, and
#      SUNSIM_DATA_DIR overrides the folder;
#   4. examples/custom_controller, a CMake project outside the tree, finds the package with
#      find_package(adcs CONFIG REQUIRED), builds against adcs::adcs and runs (a scenario built in code, and a
#      shipped config loaded with adcs::load_run_config).
# Usage: install_test.sh BUILD_DIR SOURCE_DIR CMAKE CXX "EIGEN_INCLUDE_DIRS" (a CMake ;-list)
set -euo pipefail
build=$1 src=$2 cmake=$3 cxx=$4 eigen_dirs=$5
work="$(mktemp -d /tmp/sunsim_install_XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: FAILED: $*" >&2; exit 1; }
step() { echo "install_test: $*"; }

step "cmake --install to a staging prefix, then move it"
"$cmake" --install "$build" --prefix "$work/stage" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
mv "$work/stage" "$work/prefix"
p="$work/prefix"

step "1. layout"
for f in bin/sunsim include/adcs/simulation.hpp include/adcs/controller.hpp include/adcs/config.hpp \
         share/sunsim/igrf13coeffs.txt share/sunsim/igrf14coeffs.txt share/sunsim/run-config.schema.json \
         share/sunsim/configs/case4000.json share/doc/sunsim/config-reference.md; do
  [ -e "$p/$f" ] || fail "missing $f"
done
find "$p" -path "$p/lib*" -name 'libadcs.*' | grep -q . || fail "missing lib/libadcs.*"
find "$p" -path "$p/lib*/cmake/adcs/adcsConfig.cmake" | grep -q . || fail "missing lib/cmake/adcs/adcsConfig.cmake"
! grep -rl "$work/stage" "$p/lib"*/cmake >/dev/null 2>&1 || fail "the package config points at the staging prefix"

step "2. public headers: only Eigen, the standard library and adcs/, each self-contained"
bad="$(grep -h '^[[:space:]]*#[[:space:]]*include' "$p"/include/adcs/*.hpp |
       grep -Ev '#[[:space:]]*include[[:space:]]*(<Eigen/[A-Za-z]+>|<[a-z_]+>|"adcs/[a-z_]+\.hpp")' || true)"
[ -z "$bad" ] || fail "public headers include more than Eigen and the standard library: $bad"
eigen_flags=()
IFS=';' read -r -a eigen_list <<<"$eigen_dirs"
for d in "${eigen_list[@]}"; do [ -n "$d" ] && eigen_flags+=(-isystem "$d"); done
export cxx p
printf '%s\n' "$p"/include/adcs/*.hpp | xargs -P 2 -I{} sh -c \
  'printf "#include <adcs/%s>\n" "$(basename "$1")" | "$cxx" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror \
     -I"$p/include" '"${eigen_flags[*]}"' -x c++ - || { echo "header not self-contained: $1" >&2; exit 255; }' _ {} \
  || fail "a public header does not compile on its own"

step "3. the installed sunsim"
help="$(cd / && "$p/bin/sunsim" --help)"
case "$help" in
  *"Data folder (IGRF tables): $p/share/sunsim (installed, beside the executable)"*) ;;
  *) fail "the installed sunsim does not use its own tables: $(grep 'Data folder' <<<"$help")" ;;
esac
(cd "$work" && "$p/bin/sunsim" run -q -c "$p/share/sunsim/configs/case4000.json" --set duration_s=5 -o "$work/out") \
  || fail "the installed sunsim cannot run a shipped config"
[ -s "$work/out/case4000.csv" ] || fail "no CSV from the installed sunsim"
set +e
SUNSIM_DATA_DIR="$work/no-tables" "$p/bin/sunsim" run -q -c "$p/share/sunsim/configs/case4000.json" \
  --print-config >/dev/null 2>&1
rc_print=$?
err="$(SUNSIM_DATA_DIR="$work/no-tables" "$p/bin/sunsim" run -q -c "$p/share/sunsim/configs/case4000.json" \
  --set duration_s=5 -o "$work/out2" 2>&1 >/dev/null)"
rc=$?
set -e
[ "$rc_print" -eq 0 ] || fail "--print-config needs no tables"
[ "$rc" -ne 0 ] && grep -q "$work/no-tables/igrf13coeffs.txt" <<<"$err" \
  || fail "SUNSIM_DATA_DIR is not used (exit $rc): $err"

step "4. a consumer project: find_package(adcs CONFIG REQUIRED), adcs::adcs"
"$cmake" -S "$src/examples/custom_controller" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$p" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >"$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; fail "the consumer does not configure"; }
grep -q "^adcs_DIR:PATH=$p/lib" "$work/consumer/CMakeCache.txt" \
  || fail "the consumer found another adcs: $(grep '^adcs_DIR' "$work/consumer/CMakeCache.txt")"
"$cmake" --build "$work/consumer" -j2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the consumer does not build"; }
! grep -q "warning:" "$work/build.log" || { cat "$work/build.log"; fail "warnings in the consumer build"; }
out="$(cd / && "$work/consumer/custom_controller")" || fail "the consumer does not run"
echo "$out"
grep -q "PD law on the Sun vector" <<<"$out" && grep -q "t_acq_1deg_s" <<<"$out" || fail "unexpected consumer output"
out="$(cd / && "$work/consumer/custom_controller" "$p/share/sunsim/configs/case6000.json" duration_s=60)" \
  || fail "the consumer cannot load a shipped config"
grep -q "case6000, 60 s simulated" <<<"$out" || fail "unexpected consumer output: $out"
step "ok"
