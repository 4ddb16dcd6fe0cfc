#!/usr/bin/env bash
# profile.sh — where a run's instructions go, per control step and per stage: callgrind (valgrind) on a shortened
# run of a config, its inclusive counts of the stages' functions divided by the number of control steps.
# Instruction counts are exact and do not depend on the machine's load (unlike times on this shared 2-core
# machine), so the README's profile table quotes them; times come from bench_run.
#
# Usage:  bench/profile.sh [CONFIG=configs/case4000.json] [DURATION_S=7200] ["KEY=VALUE ..." extra --set]
#         (needs valgrind; ~10 s). The report's campaign-case profile: "environment_interval_s=5
#         output_interval_s=7200" (the shipped campaigns' environment, no time series to speak of).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
config=${1:-$root/configs/case4000.json}; dur=${2:-7200}; extra=()
for kv in ${3:-}; do extra+=(--set "$kv"); done
sunsim="${SUNSIM_BUILD_DIR:-$root/build}/sunsim"
command -v valgrind >/dev/null || { echo "profile.sh: valgrind not found (Debian: apt-get install valgrind)" >&2; exit 1; }
[ -x "$sunsim" ] || { echo "profile.sh: $sunsim not built (scripts/build.sh)" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sunsim-profile.XXXXXX"); trap 'rm -rf "$tmp"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" "$sunsim" run --config "$config" \
  --set duration_s="$dur" "${extra[@]}" -q -o "$tmp" 2>"$tmp/vg.log" || { cat "$tmp/vg.log" >&2; exit 1; }
steps=$(grep -o '"control_steps": *[0-9]*' "$tmp"/*.summary.json | grep -o '[0-9]*$')
callgrind_annotate --inclusive=yes --threshold=100 "$tmp/cg.out" >"$tmp/inc.txt" 2>/dev/null
callgrind_annotate --inclusive=no --threshold=100 "$tmp/cg.out" >"$tmp/self.txt" 2>/dev/null
total=$(awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1; exit }' "$tmp/inc.txt")
# count FILE PATTERN: the largest count of a line whose function matches PATTERN (the outermost frame)
count() { awk -v p="$2" 'index($0, p) { gsub(",", "", $1); if ($1 + 0 > m) m = $1 + 0 } END { print m + 0 }' "$1"; }
# libm: the self counts of the functions of glibc's math library (sincos, atan2, log, ...): its sources' paths
# (./math/..., with glibc's debug information) or its object's name (without it)
libm=$(awk '/%\)  *\.\/math\// || /libm\.so/ { gsub(",", "", $1); s += $1 } END { print s + 0 }' "$tmp/self.txt")
row() { printf "| %-58s | %8.0f | %5.1f %% |\n" "$1" "$(awk -v c="$2" -v n="$steps" 'BEGIN { print c / n }')" \
        "$(awk -v c="$2" -v t="$total" 'BEGIN { print 100 * c / t }')"; }
echo "profile of $(basename "$config") ${3:-}, ${dur} s (${steps} control steps), callgrind instructions (all threads)"
echo
echo "| stage (inclusive) | instr/step | share |"
echo "| --- | --- | --- |"
row "everything (all threads)" "$total"
row "  of it in libm (sin, cos, atan2, log, tanh, hypot ...: self)" "$libm"
row "environment thread: EnvironmentStream::compute" "$(count "$tmp/inc.txt" 'adcs::EnvironmentStream::compute')"
row "  IGRF (field_ned_nT_batch, or field_ned_nT per point)" "$(count "$tmp/inc.txt" 'adcs::IgrfModel::field_ned_nT')"
row "  orbit (TwoBodyOrbit::at_many / Sgp4::at)" "$(( $(count "$tmp/inc.txt" 'adcs::TwoBodyOrbit::at') + $(count "$tmp/inc.txt" 'adcs::Sgp4::at') ))"
row "  geodetic latitude and height (ecef_to_geodetic_points)" "$(count "$tmp/inc.txt" 'adcs::ecef_to_geodetic')"
row "  interpolated stream, its exact knots included (interpolate)" "$(count "$tmp/inc.txt" 'adcs::EnvironmentStream::interpolate')"
sun=$(( $(count "$tmp/inc.txt" 'adcs::sun_vector(') + $(count "$tmp/inc.txt" 'adcs::sun_vector_by_table(') +
        $(count "$tmp/inc.txt" 'adcs::sun_vectors_by_table(') ))
row "  Sun (sun_vector, _by_table, batched) and shadow (shadow_function)" \
    "$(( sun + $(count "$tmp/inc.txt" 'adcs::shadow_function') ))"
row "main thread: run_simulation" "$(count "$tmp/inc.txt" 'adcs::run_simulation(')"
row "  plant: RK4 and event location (Plant::advance)" "$(count "$tmp/inc.txt" 'adcs::Plant::advance')"
row "  flight software (step of the controller)" "$(( $(count "$tmp/inc.txt" 'adcs::SunPointingController::step') + $(count "$tmp/inc.txt" 'adcs::ModedFlightSoftware::step') ))"
row "  sensors (SensorSuite::read)" "$(count "$tmp/inc.txt" 'adcs::SensorSuite::read')"
row "  metrics (RunMetrics::add)" "$(count "$tmp/inc.txt" 'adcs::RunMetrics::add')"
row "CSV thread: CsvWriter::writer_loop" "$(count "$tmp/inc.txt" 'adcs::CsvWriter::writer_loop')"
row "  shortest round-trip formatting (write_shortest)" "$(count "$tmp/inc.txt" 'adcs::write_shortest(char*, double)')"
echo
echo "hottest functions (self):"
awk 'f && NF && n < 12 { print "  " $0; n++ } /^Ir/ && ++h == 2 { f = 1 }' "$tmp/self.txt" | cut -c1-150
