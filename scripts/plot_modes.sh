#!/usr/bin/env bash
# plot_modes.sh — the figures of a run flown by the flight-software modes (modes.enabled: the CSV's `mode` and
# `meas_*` columns), PNG (pngcairo) and PDF (pdfcairo), beside plot.sh's figures.
#
# Usage:  scripts/plot_modes.sh OUTDIR NAME
#   reads   OUTDIR/NAME.csv (columns addressed by header name), OUTDIR/NAME.config.json (inertia, wheels, coils,
#           the magnetometer's duty cycle: fig21)
#   writes  OUTDIR/figures/NAME/
#     fig19_modes           the mode timeline with the eclipses shaded, the body rate |w| (truth and gyro, log) and
#                           the wheel-speed norm
#     fig20_sensors         measured against true: the Sun vector's angle error (when valid), the gyro's error per
#                           axis (deg/h), the magnetometer's error per axis (nT)
#     fig21_momentum_bound  |H| = |J w + J_rw Omega| of the run against what the coils could remove at best,
#                           along the run's own H, |H0| - int sqrt(3) m_eff |b x H/|H|| dt (only the field's part
#                           across H can act on it: the run's field-momentum geometry),
#                           and the wheels' capacity (one wheel J_rw Omega_max; three along the diagonal, sqrt 3 x);
#                           "any coil law" is the least |H| that any coil command and attitude history could have
#                           reached by t from the run's H_0 (the reachable set's support function, below)
#     fig22_pointing_bound  the share of each wheel's capacity that holding +X on the Sun with the body at rest needs,
#                           max(|H.s|, |H_perp| / sqrt 2) / (J_rw Omega_max) (H_perp on the diagonal of the Y-Z
#                           wheels by a roll about the Sun line): the run's, and the least any coil law could have
#                           left by t, with the sunlit arcs; pointing is possible only below 1
# The "any coil law" bounds (Pontryagin / convex duality): the coils' torque m x b is perpendicular to b and at most
#   rho = sqrt 3 m_eff |b| (every coil saturated, the best attitude), so the momentum reachable by t from H_0 is the
#   convex set H_0 + R(t) with support function h_R(u) = int rho |b_hat x u| dt. A convex target F is out of reach at
#   t exactly when some direction u has u.H_0 - h_R(u) > h_F(u); for the ball |H| <= r, h_F = r |u|; for pointing,
#   h_F = c (|u.s| + sqrt 2 |u_perp|). The least r and c that can be reached are the maxima of u.H_0 - h_R(u) over
#   u, and of that over |u.s| + sqrt 2 |u_perp|: here over 800 directions (a Fibonacci sphere; a maximum over fewer
#   directions is still a lower bound), every 10 s to 40 000 s (the times are good to 10 s). Coil torques only,
#   and again with the gravity-gradient torque helping at its largest, |tau_gg| <= 1.5 mu / r^3 (J_max - J_min),
#   in any direction (int of it added to h_R for every u: a looser bound, still valid for any attitude history;
#   the other disturbances are 100 times smaller here).
# Every row is used for the timeline and the bound; the time series are decimated to at most 20 000 rows.
set -euo pipefail
prog=plot_modes.sh
[ $# -eq 2 ] || { echo "usage: $0 OUTDIR NAME" >&2; exit 2; }
out=${1%/}; name=$2
csv="$out/$name.csv"; cfg="$out/$name.config.json"
for f in "$csv" "$cfg"; do [ -r "$f" ] || { echo "$prog: error: $f not found" >&2; exit 1; }; done
header=$(grep -m 1 -v '^#' "$csv" | tr -d '\r')
need=(t_s mode sun_fraction sun_valid w_b_bi_x_rad_s w_b_bi_y_rad_s w_b_bi_z_rad_s meas_w_b_bi_x_rad_s
      meas_w_b_bi_y_rad_s meas_w_b_bi_z_rad_s s_b_x s_b_y s_b_z meas_s_b_x meas_s_b_y meas_s_b_z b_b_x_nT b_b_y_nT
      b_b_z_nT meas_b_b_x_nT meas_b_b_y_nT meas_b_b_z_nT b_norm_nT Omega_rw_x_rpm Omega_rw_y_rpm Omega_rw_z_rpm
      q_b_i_w q_b_i_x q_b_i_y q_b_i_z s_i_x s_i_y s_i_z r_i_x_m r_i_y_m r_i_z_m)
for c in "${need[@]}"; do
  grep -q "\(^\|,\)$c\(,\|$\)" <<<"$header" || { echo "$prog: error: $csv: missing column \"$c\"" >&2; exit 1; }
done
if ! tr -d ' \n\r\t' <"$cfg" | grep -o '"modes":{[^}]*}' | grep -q '"enabled":true'; then
  echo "$prog: error: run \"$name\" has no flight-software modes (modes.enabled is false in $cfg)" >&2
  exit 1
fi
# the config's numbers (json: "key": value, first occurrence)
num() { tr -d ' \n\r\t' <"$cfg" | grep -o "\"$1\":[-0-9.eE+]*" | head -n 1 | cut -d: -f2; }
J=$(tr -d ' \n\r\t' <"$cfg" | grep -o '"inertia_kg_m2":\[[][0-9.eE+,-]*\]' | head -n 1 | sed 's/^[^:]*://; s/[][]//g; s/,/ /g')
jrw=$(num rotor_inertia_kg_m2); wmax=$(num max_speed_rpm); mmax=$(num max_dipole_Am2); off=$(num duty_off_fraction)
[ "$(wc -w <<<"$J")" -eq 9 ] && [ -n "$jrw" ] && [ -n "$wmax" ] && [ -n "$mmax" ] ||
  { echo "$prog: error: $cfg: no spacecraft.inertia_kg_m2, wheels.rotor_inertia_kg_m2, max_speed_rpm or max_dipole_Am2" >&2; exit 1; }
off=${off:-0}
marg=$(num momentum_margin); marg=${marg:-0.8}
fig="$out/figures/$name"; mkdir -p "$fig"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sunsim-modes.XXXXXX"); trap 'rm -rf "$tmp"' EXIT
rows=$(grep -c -v '^#' "$csv"); dec=$(( (rows + 19999) / 20000 ))
# one pass: series.dat (decimated), modes.dat (mode intervals), ecl.dat (shadow intervals), bound.dat (decimated)
awk -F, -v dec="$dec" -v J="$J" -v jrw="$jrw" -v wmax="$wmax" -v mmax="$mmax" -v off="$off" -v marg="$marg" -v d="$tmp" '
  /^#/ { next }
  !h { h = 1; for (i = 1; i <= NF; ++i) c[$i] = i; split(J, j, " "); pi = atan2(0, -1)
       # the spread of the principal moments, J_max - J_min (symmetric 3x3, the trigonometric closed form)
       p1 = j[2] ^ 2 + j[3] ^ 2 + j[6] ^ 2; qj = (j[1] + j[5] + j[9]) / 3
       p2 = (j[1] - qj) ^ 2 + (j[5] - qj) ^ 2 + (j[9] - qj) ^ 2 + 2 * p1; pj = sqrt(p2 / 6)
       if (pj > 0) {
         b11 = (j[1] - qj) / pj; b22 = (j[5] - qj) / pj; b33 = (j[9] - qj) / pj; b12 = j[2] / pj; b13 = j[3] / pj; b23 = j[6] / pj
         rj = (b11 * (b22 * b33 - b23 * b23) - b12 * (b12 * b33 - b23 * b13) + b13 * (b12 * b23 - b22 * b13)) / 2
         if (rj < -1) rj = -1; if (rj > 1) rj = 1
         phj = atan2(sqrt(1 - rj * rj), rj) / 3
         dj = 2 * pj * cos(phj) - 2 * pj * cos(phj + 2 * pi / 3)
       } else dj = 0
       meff = mmax * (1 - off); rpm = pi / 30; tr = tg = -1; tdet = tarc = tarc_end = ths = -1; nh = 0; ns = 0; next }
  { t = $c["t_s"]; m = $c["mode"] + 0; lit = ($c["sun_fraction"] >= 1)
    wx = $c["w_b_bi_x_rad_s"]; wy = $c["w_b_bi_y_rad_s"]; wz = $c["w_b_bi_z_rad_s"]
    ox = $c["Omega_rw_x_rpm"] * rpm; oy = $c["Omega_rw_y_rpm"] * rpm; oz = $c["Omega_rw_z_rpm"] * rpm
    hx = j[1] * wx + j[2] * wy + j[3] * wz + jrw * ox
    hy = j[4] * wx + j[5] * wy + j[6] * wz + jrw * oy
    hz = j[7] * wx + j[8] * wy + j[9] * wz + jrw * oz
    H = sqrt(hx * hx + hy * hy + hz * hz)
    bx = $c["b_b_x_nT"] * 1e-9; by = $c["b_b_y_nT"] * 1e-9; bz = $c["b_b_z_nT"] * 1e-9
    cx = by * hz - bz * hy; cy = bz * hx - bx * hz; cz = bx * hy - by * hx
    bxh = (H > 0 ? sqrt(cx * cx + cy * cy + cz * cz) / H : 0)   # |b x H/|H||, T
    if (n == 0) { m0 = m; t0m = t; e0 = -1; H0 = H }
    else {
      cum2 += sqrt(3) * meff * 0.5 * (xprev + bxh) * (t - tprev)
      if (m != m0) { print t0m, t, m0 > d "/modes.dat"; m0 = m; t0m = t }
    }
    if (!lit && e0 < 0) e0 = t
    if (lit && e0 >= 0) { print e0, t > d "/ecl.dat"; e0 = -1 }
    xprev = bxh; tprev = t
    # H along the Sun line and across it; the first sunlit arc after DETUMBLE; |H| and the bound sum each hour
    hs = hx * $c["s_b_x"] + hy * $c["s_b_y"] + hz * $c["s_b_z"]; hp = sqrt(H * H > hs * hs ? H * H - hs * hs : 0)
    if (tdet < 0 && m != 0 && n > 0) tdet = t
    if (tdet >= 0 && tarc < 0 && lit) { tarc = t; arc_hs = hs; arc_hp = hp }
    if (tarc >= 0 && tarc_end < 0 && !lit) tarc_end = t
    if (ths < 0 && (hs < 0 ? -hs : hs) < jrw * wmax * pi / 30) ths = t
    if (t >= 3600 * nh) { hh[nh] = H; hc[nh] = cum2; nh++ }
    # every 10 s to 40 000 s: b and s inertial (D_b_i from q_b_i, b_i = D^T b_b) for the any-law bounds; H_0 inertial
    if (t >= 10 * ns && t <= 40000) {
      qw = $c["q_b_i_w"]; qx = $c["q_b_i_x"]; qy = $c["q_b_i_y"]; qz = $c["q_b_i_z"]
      d00 = 1 - 2 * (qy * qy + qz * qz); d01 = 2 * (qx * qy + qw * qz); d02 = 2 * (qx * qz - qw * qy)
      d10 = 2 * (qx * qy - qw * qz); d11 = 1 - 2 * (qx * qx + qz * qz); d12 = 2 * (qy * qz + qw * qx)
      d20 = 2 * (qx * qz + qw * qy); d21 = 2 * (qy * qz - qw * qx); d22 = 1 - 2 * (qx * qx + qy * qy)
      if (ns == 0) { H0x = d00 * hx + d10 * hy + d20 * hz; H0y = d01 * hx + d11 * hy + d21 * hz; H0z = d02 * hx + d12 * hy + d22 * hz }
      st[ns] = t; sbx[ns] = d00 * bx + d10 * by + d20 * bz; sby[ns] = d01 * bx + d11 * by + d21 * bz; sbz[ns] = d02 * bx + d12 * by + d22 * bz
      ssx[ns] = $c["s_i_x"]; ssy[ns] = $c["s_i_y"]; ssz[ns] = $c["s_i_z"]
      rr = sqrt($c["r_i_x_m"] ^ 2 + $c["r_i_y_m"] ^ 2 + $c["r_i_z_m"] ^ 2); sgg[ns] = 1.5 * 3.986004418e14 / (rr * rr * rr) * dj
      sh = (hs < 0 ? -hs : hs); if (hp / sqrt(2) > sh) sh = hp / sqrt(2); share[ns] = sh / (jrw * wmax * pi / 30); ns++
    }
    thr = 0.2 * jrw * wmax * pi / 30   # N m s: 20 % of one wheel (the wheel-speed norm at 20 % of the limit)
    if (H < thr && tr < 0) tr = t; if (H0 - cum2 < thr && tg < 0) tg = t
    if (n++ % dec) next
    mw = sqrt($c["meas_w_b_bi_x_rad_s"]^2 + $c["meas_w_b_bi_y_rad_s"]^2 + $c["meas_w_b_bi_z_rad_s"]^2)
    wn = sqrt(wx * wx + wy * wy + wz * wz)
    on = sqrt($c["Omega_rw_x_rpm"]^2 + $c["Omega_rw_y_rpm"]^2 + $c["Omega_rw_z_rpm"]^2)
    se = "NaN"
    if ($c["sun_valid"] == 1) {
      dot = $c["s_b_x"] * $c["meas_s_b_x"] + $c["s_b_y"] * $c["meas_s_b_y"] + $c["s_b_z"] * $c["meas_s_b_z"]
      if (dot > 1) dot = 1; if (dot < -1) dot = -1
      se = atan2(sqrt(1 - dot * dot), dot) * 180 / pi
    }
    gh = 180 / pi * 3600
    printf "%.6f %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", t / 3600, wn * 180 / pi, mw * 180 / pi, on, se,
      ($c["meas_w_b_bi_x_rad_s"] - wx) * gh, ($c["meas_w_b_bi_y_rad_s"] - wy) * gh, ($c["meas_w_b_bi_z_rad_s"] - wz) * gh,
      $c["meas_b_b_x_nT"] - $c["b_b_x_nT"], $c["meas_b_b_y_nT"] - $c["b_b_y_nT"], $c["meas_b_b_z_nT"] - $c["b_b_z_nT"], H > d "/series.dat"
    b2 = H0 - cum2; if (b2 < 0) b2 = 0
    print t / 3600, H, b2 > d "/bound.dat"
  }
  END { print t0m, tprev, m0 > d "/modes.dat"; if (e0 >= 0) print e0, tprev > d "/ecl.dat"
        # the any-coil-law bounds (header): 800 directions on a Fibonacci sphere
        nu = 800; cap = jrw * wmax * pi / 30; rho0 = sqrt(3) * meff
        for (k = 0; k < nu; k++) { uz[k] = 1 - (2 * k + 1) / nu; r = sqrt(1 - uz[k] * uz[k]); ph = k * pi * (3 - sqrt(5))
          ux[k] = r * cos(ph); uy[k] = r * sin(ph); a0[k] = ux[k] * H0x + uy[k] * H0y + uz[k] * H0z; cu[k] = 0 }
        tc1 = tc9 = tcm = tr1 = tq1 = tq9 = -1; gc1 = gc9 = gcm = gr1 = -1; G = 0
        for (jj = 0; jj < ns; jj++) {
          amax = 0; cmax = 0; gamax = 0; gcmax = 0
          if (jj > 0) G += 0.5 * (sgg[jj - 1] + sgg[jj]) * (st[jj] - st[jj - 1])
          for (k = 0; k < nu; k++) {
            ex = sby[jj] * uz[k] - sbz[jj] * uy[k]; ey = sbz[jj] * ux[k] - sbx[jj] * uz[k]; ez = sbx[jj] * uy[k] - sby[jj] * ux[k]
            cr = rho0 * sqrt(ex * ex + ey * ey + ez * ez)
            if (jj > 0) cu[k] += 0.5 * (pv[k] + cr) * (st[jj] - st[jj - 1])
            pv[k] = cr; a = a0[k] - cu[k]
            if (a > amax) amax = a
            us = ux[k] * ssx[jj] + uy[k] * ssy[jj] + uz[k] * ssz[jj]; us2 = 1 - us * us
            den = (us < 0 ? -us : us) + sqrt(2) * sqrt(us2 > 0 ? us2 : 0)
            if (a / den > cmax) cmax = a / den
            if (a - G > gamax) gamax = a - G; if ((a - G) / den > gcmax) gcmax = (a - G) / den
          }
          print st[jj] / 3600, cmax / cap, share[jj], amax, gcmax / cap, gamax > d "/pbound.dat"
          if (tc1 < 0 && cmax <= cap) tc1 = st[jj]; if (tc9 < 0 && cmax <= 0.9 * cap) tc9 = st[jj]
          if (tcm < 0 && cmax <= marg * cap) tcm = st[jj]; if (tr1 < 0 && amax <= thr) tr1 = st[jj]
          if (gc1 < 0 && gcmax <= cap) gc1 = st[jj]; if (gc9 < 0 && gcmax <= 0.9 * cap) gc9 = st[jj]
          if (gcm < 0 && gcmax <= marg * cap) gcm = st[jj]; if (gr1 < 0 && gamax <= thr) gr1 = st[jj]
          if (tq1 < 0 && jj > 0 && share[jj] <= 1) tq1 = st[jj]; if (tq9 < 0 && jj > 0 && share[jj] <= 0.9) tq9 = st[jj]
        }
        printf "%s: any coil law (field geometry, best attitude, coil torques only): |H| below %.3g N m s at the earliest at %.0f s; Sun pointing holdable with the body at rest at the earliest at %.0f s (wheels to their limit), %.0f s (to 90 %%), %.0f s (to the momentum margin %.2f); this run: %.0f s, %.0f s (-1: not by 40 000 s)\n", \
          FILENAME, thr, tr1, tc1, tc9, tcm, marg, tq1, tq9 > "/dev/stderr"
        printf "%s: the same with the gravity-gradient torque helping at its largest, 1.5 mu / r^3 (J_max - J_min) = %.3g N m in any direction at every instant (an upper bound on what any attitude could draw from it): %.0f s; %.0f s, %.0f s, %.0f s\n", \
          FILENAME, sgg[0], gr1, gc1, gc9, gcm > "/dev/stderr"
        printf "hw1 = %.10g\nhw3 = %.10g\nmeff = %.10g\n", jrw * wmax * pi / 30, sqrt(3) * jrw * wmax * pi / 30, meff > d "/vars.gp"
        printf "%s: |H| below 20 %% of one wheel (%.3g N m s): the run at %.0f s, the best case along its H at %.0f s (-1: never)\n", \
          FILENAME, thr, tr, tg > "/dev/stderr"
        printf "%s: DETUMBLE left at %.0f s; the first sunlit arc after it %.0f-%.0f s, at its start H.s = %.1f N m s along the Sun and |H_perp| = %.1f N m s across it; |H.s| below one wheel (%.3g N m s) from %.0f s\n", \
          FILENAME, tdet, tarc, tarc_end, arc_hs, arc_hp, jrw * wmax * pi / 30, ths > "/dev/stderr"
        printf "%s: momentum removed each hour over the best case along the run H:", FILENAME > "/dev/stderr"
        for (k = 0; k + 1 < nh && hh[k] > thr; k++)
          printf " %d-%d h %.0f %%", k, k + 1, 100 * (hh[k] - hh[k + 1]) / (hc[k + 1] - hc[k]) > "/dev/stderr"
        printf "\n" > "/dev/stderr" }
' "$csv"
touch "$tmp/ecl.dat"
for fmt in png pdf; do
  if [ $fmt = png ]; then term='pngcairo size 1200,900 font ",11"'; else term='pdfcairo size 12in,9in font ",11"'; fi
  gnuplot <<GP
load "$tmp/vars.gp"
set terminal $term
set grid
mcol(m) = (m == 0 ? 0xD55E00 : m == 1 ? 0xE69F00 : m == 2 ? 0x009E73 : 0x0072B2)
shade = "set style rect fc rgb '#dddddd' fs solid 1.0 noborder behind"
set output "$fig/fig19_modes.$fmt"
set multiplot layout 3,1 title "$name: flight-software modes (grey: shadow)" noenhanced
set xrange [0:*]; set xlabel "t [h]"
set ytics ("DETUMBLE" 0, "SUN\\\\_SEARCH" 1, "SUN\\\\_POINTING" 2, "ECLIPSE" 3); set yrange [-0.6:3.6]
set ylabel "mode"
plot "$tmp/ecl.dat" using (\$1/3600):(3.55):(\$1/3600):(\$2/3600):(-0.55):(3.55) with boxxyerror fc rgb "#dddddd" fs solid 1.0 noborder notitle, \
     "$tmp/modes.dat" using (\$1/3600):3:(\$1/3600):(\$2/3600):(\$3-0.35):(\$3+0.35):(mcol(\$3)) with boxxyerror fs solid 1.0 noborder lc rgb variable notitle
set ytics auto; set yrange [*:*]; set logscale y; set format y "10^{%L}"
set ylabel "|w| [deg/s]"
plot "$tmp/series.dat" using 1:3 with lines lw 1 lc rgb "#E69F00" title "gyro", "" using 1:2 with lines lw 1.5 lc rgb "black" title "truth"
unset logscale y; set format y "%g"
set ylabel "|Omega| [RPM]" noenhanced
plot "$tmp/series.dat" using 1:4 with lines lw 1.5 lc rgb "#0072B2" title "wheel-speed norm", 0.2 * $wmax with lines dt 2 lc rgb "red" title "20 % of the limit"
unset multiplot
set output "$fig/fig20_sensors.$fmt"
set multiplot layout 3,1 title "$name: what the flight software measured, against the truth" noenhanced
set xrange [0:*]
set ylabel "Sun vector error [deg]"; set logscale y; set format y "10^{%L}"
plot "$tmp/series.dat" using 1:5 with points pt 7 ps 0.15 lc rgb "#D55E00" title "angle(measured, true) when valid"
unset logscale y; set format y "%g"
set ylabel "gyro - truth [deg/h]"
plot "$tmp/series.dat" using 1:6 with lines lc rgb "#D55E00" title "x", "" using 1:7 with lines lc rgb "#009E73" title "y", "" using 1:8 with lines lc rgb "#0072B2" title "z"
set ylabel "magnetometer - truth [nT]"
plot "$tmp/series.dat" using 1:9 with lines lc rgb "#D55E00" title "x", "" using 1:10 with lines lc rgb "#009E73" title "y", "" using 1:11 with lines lc rgb "#0072B2" title "z"
unset multiplot
set output "$fig/fig21_momentum_bound.$fmt"
set title sprintf("$name: total angular momentum against what the coils can remove (m_{eff} = %.3g A m^2 per coil)", meff)
set xrange [0:*]; set yrange [0:*]; set ylabel "|H| [N m s]"; set key top right
plot "$tmp/bound.dat" using 1:2 with lines lw 2 lc rgb "black" title "|H| of the run", \
     "$tmp/pbound.dat" using 1:4 with lines lw 2 dt 2 lc rgb "red" title "any coil law from H_0: max_u (u.H_0 - int sqrt(3) m_{eff} |b x u| dt)", \
     "" using 1:6 with lines lw 1.5 dt 3 lc rgb "#CC79A7" title "the same with the gravity gradient helping at its largest", \
     "$tmp/bound.dat" using 1:3 with lines lw 2 dt 4 lc rgb "#E69F00" title "best case along this run's H: |H_0| - int sqrt(3) m_{eff} |b x H/|H|| dt", \
     0.2 * $wmax * pi / 30 * $jrw with lines lw 1 dt 2 lc rgb "#009E73" title "20 % of one wheel's limit", \
     hw3 with lines lw 1.5 lc rgb "#0072B2" title "three wheels, along the diagonal", \
     hw1 with lines lw 1.5 dt 3 lc rgb "#0072B2" title "one wheel (any direction fits)"
set output "$fig/fig22_pointing_bound.$fmt"
set title "$name: the share of each wheel that holding +X on the Sun at rest needs (grey: shadow)" noenhanced
set xrange [0:12]; set yrange [0:2.5]; set ylabel "max(|H.s|, |H_perp|/sqrt 2) / (J_rw Omega_max)"; set key top right
plot "$tmp/ecl.dat" using (\$1/3600):(1.25):(\$1/3600):(\$2/3600):(0):(2.5) with boxxyerror fc rgb "#dddddd" fs solid 1.0 noborder notitle, \
     "$tmp/pbound.dat" using 1:3 with lines lw 2 lc rgb "black" title "this run", \
     "" using 1:2 with lines lw 2 dt 2 lc rgb "red" title "the least any coil law could leave (from H_0, best attitude)", \
     "" using 1:5 with lines lw 1.5 dt 3 lc rgb "#CC79A7" title "the same with the gravity gradient helping at its largest", \
     $marg with lines lw 1 dt 4 lc rgb "#009E73" title sprintf("the software's momentum margin %.2f", $marg), \
     1 with lines lw 1.5 lc rgb "#0072B2" title "the wheels' limit", 0.9 with lines lw 1 dt 3 lc rgb "#0072B2" title "90 %"
GP
done
echo "$prog: figures in $fig" >&2
