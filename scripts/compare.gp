# compare.gp — the runs overlaid: compare_*.png / .pdf in figdir. Called by scripts/plot.sh with (gnuplot -e):
#   scriptdir, figdir, nruns, have_J (1 when every run has the momentum table), and for run i = 1..nruns:
#   label<i> (run name for enhanced text), data<i> (prefix of its tables), T1_<i>, dur<i> (s), ndec<i>,
#   t_acq1_<i> (s, < 0: never), wlim<i> (RPM), mlim<i> (A m^2).
# Run i is drawn in line style i (blue, orange, green, ...).

load scriptdir . "/common.gp"
eval STYLE

T1 = 0; dur = 0
do for [i = 1:nruns] {
  T1 = value("T1_" . i) > T1 ? value("T1_" . i) : T1
  dur = value("dur" . i) > dur ? value("dur" . i) : dur
}
dur_h = dur / 3600.0
runs_text = value("label1")
do for [i = 2:nruns] { runs_text = runs_text . (i == nruns ? " and " : ", ") . value("label" . i) }
first_xl = sprintf("t [s]      (%s, every sample)", T1 == 3600 ? "first hour" : sprintf("first %.0f min", T1 / 60.0))
whole_xl = sprintf("t [h]      (whole run, %.4g h, decimated)", dur_h)
FIRST = "win = 'first'; ts = 1.0; set xrange [0:T1]; set xtics step_s(T1); set xlabel first_xl"
WHOLE = "win = 'whole'; ts = 3600.0; set xrange [0:dur_h]; set xtics step_h(dur_h); set xlabel whole_xl"
ctitle(what) = sprintf("%s — runs %s", what, runs_text)
MP2 = "set multiplot layout 2,1 title mtitle font fnt(18)"
MP3 = "set multiplot layout 3,1 title mtitle font fnt(18)"
srci(i, g) = value("data" . i) . "." . g . "." . win . ".csv"
lab(i) = value("label" . i)
tacq(i) = value("t_acq1_" . i)

# Acquisition markers, one per run in its colour (arrows 11, 12, ...).
MARKS = "do for [i = 1:nruns] { if (tacq(i) >= 0) { " \
      . "set arrow 10 + i from tacq(i) / ts, graph 0 to tacq(i) / ts, graph 1 nohead ls i dt 3 lw 1.4 front } }"

# --- pointing error ----------------------------------------------------------------------------------------------
do for [fmt in formats] {
  reset; eval STYLE; eval open_fig("compare_point_err", fmt)
  mtitle = ctitle("Sun-pointing error, log scale (dotted: acquisition to 1°)"); eval MP2
  eval KEYOUT
  eval LOGY; set ylabel "error [deg]"
  do for [p in "FIRST WHOLE"] {
    eval value(p); eval MARKS
    plot for [i = 1:nruns] srci(i, "sun") using (tt(0)):(column("point_err_deg")) with lines ls i title lab(i), \
         for [i = 1:nruns] NaN with lines ls i dt 3 lw 1.4 title (tacq(i) >= 0 ? sprintf("1° at %.0f s", tacq(i)) : "not acquired"), \
         1 with lines ls 9 title "1°"
  }
  unset multiplot; set output
}

# --- wheel speed norm --------------------------------------------------------------------------------------------
do for [fmt in formats] {
  reset; eval STYLE; eval open_fig("compare_wheel_speed_norm", fmt)
  mtitle = ctitle("wheel speed norm |Ω| (dashed: limit of one wheel)"); eval MP3
  eval KEYOUT
  set ylabel "|Ω| [RPM]"; set yrange [0:*]
  do for [p in "FIRST WHOLE"] {
    eval value(p)
    plot for [i = 1:nruns] srci(i, "rwspd") using (tt(0)):(column("Omega_rw_norm_rpm")) with lines ls i title lab(i), \
         for [i = 1:nruns] value("wlim" . i) with lines ls i dt 2 lw 1.2 title sprintf("%g RPM", value("wlim" . i))
  }
  eval LOGY; set yrange [*:*]
  plot for [i = 1:nruns] srci(i, "rwspd") using (tt(0)):(column("Omega_rw_norm_rpm")) with lines ls i title lab(i)
  unset multiplot; set output
}

# --- wheel momentum norm -----------------------------------------------------------------------------------------
do for [fmt in formats] {
  reset; eval STYLE; eval open_fig("compare_wheel_momentum", fmt)
  mtitle = ctitle("norm of the wheel-cluster momentum |h_{rw}|"); eval MP3
  eval KEYOUT
  set ylabel "|h_{rw}| [N m s]"; set yrange [0:*]
  do for [p in "FIRST WHOLE"] {
    eval value(p)
    plot for [i = 1:nruns] srci(i, "rwspd") using (tt(0)):(column("h_rw_norm_Nms")) with lines ls i title lab(i)
  }
  eval LOGY; set yrange [*:*]
  plot for [i = 1:nruns] srci(i, "rwspd") using (tt(0)):(column("h_rw_norm_Nms")) with lines ls i title lab(i)
  unset multiplot; set output
}

# --- total angular momentum --------------------------------------------------------------------------------------
if (have_J) {
  do for [fmt in formats] {
    reset; eval STYLE; eval open_fig("compare_momentum_total", fmt)
    mtitle = ctitle("total angular momentum |H| = |J ω + h_{rw}|"); eval MP2
    eval KEYOUT
    set ylabel "|H| [N m s]"
    eval FIRST; set yrange [0:*]
    plot for [i = 1:nruns] srci(i, "mom") using (tt(0)):(column("H_norm_Nms")) with lines ls i title lab(i)
    eval WHOLE; eval LOGY; set yrange [*:*]
    plot for [i = 1:nruns] srci(i, "mom") using (tt(0)):(column("H_norm_Nms")) with lines ls i title lab(i)
    unset multiplot; set output
  }
}

# --- saturation timeline -----------------------------------------------------------------------------------------
# Lanes: run i, actuator k (1-3 wheels x,y,z; 4-6 coils x,y,z) at y = 7 (i - 1) + k.
lane(k) = (k == 1 ? "wheel x" : k == 2 ? "wheel y" : k == 3 ? "wheel z" : k == 4 ? "coil x" : k == 5 ? "coil y" : "coil z")
satf(i) = value("data" . i) . ".sat.csv"
reset; eval STYLE   # stats honours the ranges left by the last figure
ytl = ""
do for [i = 1:nruns] {
  do for [k = 1:6] {
    stats satf(i) using (column("lane") == k ? column("end_s") - column("start_s") : 0) nooutput
    ytl = ytl . (ytl eq "" ? "" : ", ") . sprintf("'%s %s  %.0f s' %d", lab(i), lane(k), STATS_sum, 7 * (i - 1) + k)
  }
}
ymax = 7 * nruns
do for [fmt in formats] {
  reset; eval STYLE; eval open_fig("compare_saturation", fmt)
  mtitle = ctitle("actuators at their limits") . "\nblue: wheel at its speed limit;  orange: coil at its dipole limit;  left: total time"; eval MP2
  eval sprintf("set ytics (%s) scale 0 font '%s'", ytl, fnt(13))
  set yrange [ymax:0]; set grid noytics; set lmargin at screen 0.25
  set key off
  do for [p in "FIRST WHOLE"] {
    eval value(p)
    if (p eq "WHOLE") { set xlabel sprintf("t [h]      (whole run, %.4g h; intervals found at every sample)", dur_h) }
    plot for [i = 1:nruns] satf(i) using ((column("start_s") + column("end_s")) / 2 / ts): \
             (column("lane") >= 1 && column("lane") <= 3 ? 7 * (i - 1) + column("lane") : NaN): \
             ((column("end_s") - column("start_s")) / 2 / ts):(0.32) \
             with boxxyerror fillcolor rgb "#0072B2" fs solid 0.85 border lc rgb "#0072B2" \
             title (i == 1 ? "wheel at its speed limit" : ""), \
         for [i = 1:nruns] satf(i) using ((column("start_s") + column("end_s")) / 2 / ts): \
             (column("lane") > 3 ? 7 * (i - 1) + column("lane") : NaN): \
             ((column("end_s") - column("start_s")) / 2 / ts):(0.32) \
             with boxxyerror fillcolor rgb "#D55E00" fs solid 0.85 border lc rgb "#D55E00" \
             title (i == 1 ? "coil at its dipole limit" : "")
  }
  unset multiplot; set output
}
