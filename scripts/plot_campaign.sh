#!/usr/bin/env bash
# plot_campaign.sh — the figures of a campaign (sunsim campaign), PNG (pngcairo).
#
# Usage:  scripts/plot_campaign.sh OUTDIR NAME [LIMIT_S] [HEAT_X HEAT_Y [HEAT_BY]]
#   reads   OUTDIR/NAME.cases.csv, OUTDIR/NAME.envelope.csv (columns addressed by header name)
#   writes  OUTDIR/figures/NAME/
#     t_acq_hist.png        histogram of t_acq_1deg_s (cases that acquired), LIMIT_S (default 3600) marked
#     t_acq_cdf.png         its empirical CDF (the cases that never acquired count as beyond the axis)
#     t_acq_vs_momentum.png t_acq_1deg_s against the initial body momentum |H0| (initial_momentum_Nms)
#     t_acq_vs_sun_angle.png t_acq_1deg_s against the angle between +X and the Sun at t = 0
#                           (initial_sun_angle_deg; not drawn, with a note, for a table without the column)
#     envelope_point_err.png, envelope_wheel.png   P5-P95 band, median and worst case per time bin, log scale
#     heat_<BY>_<v>.png     with HEAT_X HEAT_Y: mean t_acq_1deg_s over the grid (one map per value of HEAT_BY)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 OUTDIR NAME [LIMIT_S] [HEAT_X HEAT_Y [HEAT_BY]]" >&2; exit 2; }
out=${1%/}; name=$2; limit=${3:-3600}; hx=${4:-}; hy=${5:-}; hby=${6:-}
cases="$out/$name.cases.csv"; env="$out/$name.envelope.csv"
for f in "$cases" "$env"; do [ -f "$f" ] || { echo "plot_campaign.sh: error: $f not found" >&2; exit 1; }; done
fig="$out/figures/$name"; mkdir -p "$fig"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# columns by name (the cases table quotes no numeric field; the message column is last)
col() { awk -F, -v n="$1" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == n) { print i; exit } }' "$cases"; }
ct=$(col t_acq_1deg_s); cm=$(col initial_momentum_Nms); ca=$(col initial_sun_angle_deg); cs=$(col status)
[ -n "$ct" ] || { echo "plot_campaign.sh: error: no t_acq_1deg_s column in $cases" >&2; exit 1; }
[ -n "$cm" ] || { echo "plot_campaign.sh: error: no initial_momentum_Nms column in $cases" >&2; exit 1; }
# columns 1 2 3: t_acq_1deg_s, |H0|, the initial Sun angle (NaN when the table has none: an older sunsim's)
awk -F, -v t="$ct" -v m="$cm" -v a="${ca:-0}" -v s="$cs" \
  'NR > 1 && $s == "ok" && $t >= 0 { print $t, $m, (a ? $a : "NaN") }' "$cases" | sort -g >"$tmp/acq"
n_all=$(awk -F, -v s="$cs" 'NR > 1 { n++ } END { print n + 0 }' "$cases")
awk -v n="$n_all" '{ print $1, NR / n }' "$tmp/acq" >"$tmp/cdf"
gnuplot <<GP
set terminal pngcairo size 900,560 font ",11"
set grid
set output "$fig/t_acq_hist.png"
set title "$name: time to acquire 1 deg for good ($n_all cases)" noenhanced
set xlabel "t_acq_1deg [s]" noenhanced; set ylabel "cases"
bw = $limit / 30.0
set boxwidth bw; set style fill solid 0.6
set arrow 1 from $limit, graph 0 to $limit, graph 1 nohead lw 2 lc rgb "red"
plot "$tmp/acq" using (bw * floor(\$1 / bw) + bw / 2):(1) smooth freq with boxes title "cases", \
     NaN with lines lw 2 lc rgb "red" title "criterion $limit s"
set output "$fig/t_acq_cdf.png"
set title "$name: empirical CDF of the acquisition time" noenhanced; set ylabel "fraction of all cases"; set yrange [0:1]
plot "$tmp/cdf" using 1:2 with steps lw 2 title "ECDF", NaN with lines lw 2 lc rgb "red" title "criterion $limit s"
unset arrow 1; set autoscale y
set output "$fig/t_acq_vs_momentum.png"
set title "$name: acquisition time against the initial body momentum" noenhanced
set xlabel "|H0| = |J w0 + J_rw Omega0| [N m s]" noenhanced; set ylabel "t_acq_1deg [s]" noenhanced
plot "$tmp/acq" using 2:1 with points pt 7 ps 0.5 title "cases"
if ("$ca" ne "") {
  set output "$fig/t_acq_vs_sun_angle.png"
  set title "$name: acquisition time against the initial angle between +X and the Sun" noenhanced
  set xlabel "angle(+X, Sun) at t = 0 [deg]"; set xrange [0:180]; set xtics 30
  plot "$tmp/acq" using 3:1 with points pt 7 ps 0.5 title "cases"
  unset xrange; set xtics autofreq
}
set datafile separator ","
set key autotitle columnhead
set logscale y; set format y "10^{%L}"
set xlabel "t [h]"
set output "$fig/envelope_point_err.png"
set title "$name: Sun-pointing error across cases (per time bin: each case's largest)" noenhanced; set ylabel "error [deg]"
plot "$env" using (column("t_start_s") / 3600):"point_err_p5_deg":"point_err_p95_deg" with filledcurves lc rgb "#a0c0ff" title "P5-P95", \
     "" using (column("t_start_s") / 3600):"point_err_p50_deg" with lines lw 2 lc rgb "blue" title "median", \
     "" using (column("t_start_s") / 3600):"point_err_max_deg" with lines lw 1 lc rgb "red" title "worst case"
set output "$fig/envelope_wheel.png"
set title "$name: wheel-speed norm across cases" noenhanced; set ylabel "|Omega| [RPM]" noenhanced
plot "$env" using (column("t_start_s") / 3600):"wheel_rpm_norm_p5":"wheel_rpm_norm_p95" with filledcurves lc rgb "#a0c0ff" title "P5-P95", \
     "" using (column("t_start_s") / 3600):"wheel_rpm_norm_p50" with lines lw 2 lc rgb "blue" title "median", \
     "" using (column("t_start_s") / 3600):"wheel_rpm_norm_max" with lines lw 1 lc rgb "red" title "worst case"
GP
[ -n "$ca" ] || echo "plot_campaign.sh: note: no initial_sun_angle_deg column in $cases (an older sunsim's): t_acq_vs_sun_angle.png not drawn" >&2
if [ -n "$hx" ] && [ -n "$hy" ]; then
  cx=$(col "$hx"); cy=$(col "$hy"); cb=""; [ -n "$hby" ] && cb=$(col "$hby")
  [ -n "$cx" ] && [ -n "$cy" ] || { echo "plot_campaign.sh: error: no column $hx or $hy" >&2; exit 1; }
  for v in $( [ -n "$cb" ] && awk -F, -v b="$cb" 'NR > 1 { print $b }' "$cases" | sort -gu || echo all); do
    awk -F, -v x="$cx" -v y="$cy" -v b="${cb:-0}" -v v="$v" -v t="$ct" -v s="$cs" \
      'NR > 1 && (b == 0 || $b == v) { k = $x " " $y; if ($s == "ok" && $t >= 0) { sum[k] += $t; n[k]++ } else bad[k] = 1; seen[k] = 1 }
       END { for (k in seen) print k, (k in bad || !(k in n)) ? "NaN" : sum[k] / n[k] }' "$cases" | sort -g -k1,1 -k2,2 |
      awk 'NR > 1 && $1 != p { print "" } { print; p = $1 }' >"$tmp/heat"
    gnuplot <<GP
set terminal pngcairo size 900,700 font ",11"
set output "$fig/heat_${hby:-grid}_$v.png"
set title "$name: mean t_acq_1deg [s]${hby:+ at $hby = $v} (white: never or failed)" noenhanced
set xlabel "$hx" noenhanced; set ylabel "$hy" noenhanced
set logscale xy; set view map; set palette rgbformulae 22,13,-31
plot "$tmp/heat" using 1:2:3 with points pt 5 ps 4 palette notitle
GP
  done
fi
echo "plot_campaign.sh: figures in $fig" >&2
