#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs both cases of the assignment (4000 and 6000 RPM, 24 h
# each) and the 4000 RPM case in the real environment (case4000_env: SGP4, moving Sun, eclipses, disturbance
# torques) and the realistic run (realistic4000: real sensors and actuators, the flight-software modes from a
# 3 deg/s tumble), in parallel, then makes the figures and the reports (report.md, and report.html: the interactive one).
# Everything lands in out/ (or OUTDIR, relative to the current folder; the reports name it as given).
# Usage: ./run.sh [--campaigns] [OUTDIR]
#   --campaigns  also runs configs/campaign_acq4000.json (1000 24-h cases), configs/sweep_gains.json (128) and
#                configs/campaign_realistic_seeds.json (realistic4000 over 12 seeds),
#                on every core (the README's "Campaigns" gives their wall time), into OUTDIR, draws their
#                figures (scripts/plot_campaign.sh) and adds their section to report.md (--campaign)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
campaigns=0
if [ "${1:-}" = --campaigns ]; then campaigns=1; shift; fi
"$root/scripts/build.sh"
sunsim="$(realpath "${SUNSIM_BUILD_DIR:-$root/build}/sunsim")"
if [ $# -ge 1 ]; then
  out=$1
else
  cd "$root"   # the default, out/ of the source tree, named "out" in the reports
  out=out
fi
mkdir -p "$out"
start=$(date +%s.%N)
pids=()
for c in case4000 case6000 case4000_env realistic4000; do
  "$sunsim" run --config "$root/configs/$c.json" --output-dir "$out" &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=$?; done
[ "$status" -eq 0 ] || { echo "run.sh: a simulation failed (exit $status)" >&2; exit "$status"; }
report_campaigns=()
if [ "$campaigns" = 1 ]; then
  for c in campaign_acq4000 sweep_gains campaign_realistic_seeds; do
    "$sunsim" campaign --config "$root/configs/$c.json" --output-dir "$out"
  done
  "$root/scripts/plot_campaign.sh" "$out" campaign_acq4000 3600
  "$root/scripts/plot_campaign.sh" "$out" sweep_gains 3600 controller.kp_Nm_rad controller.max_rate_rad_s \
    wheels.max_speed_rpm
  "$root/scripts/plot_campaign.sh" "$out" campaign_realistic_seeds 9928  # the first sunlit arc's end
  report_campaigns=(--campaign campaign_acq4000,sweep_gains,campaign_realistic_seeds)
fi
if [ -x "$root/scripts/plot.sh" ]; then
  "$root/scripts/plot.sh" "$out" case4000 case6000 case4000_env realistic4000
  "$root/scripts/plot_modes.sh" "$out" realistic4000
  "$sunsim" report --dir "$out" --runs case4000,case6000,case4000_env,realistic4000 --html "${report_campaigns[@]}"
fi
end=$(date +%s.%N)
awk -v a="$start" -v b="$end" -v o="$out" 'BEGIN { printf "run.sh: done in %.1f s. Outputs in %s\n", b - a, o > "/dev/stderr" }' 
