# common.gp — terminals, styles and helpers shared by plot.gp (one run) and compare.gp (runs overlaid).
# Loaded once per gnuplot process. Each figure: `reset; eval STYLE; eval open_fig(NAME, fmt)`, then panels.
#
# Data: the small tables written by plot.sh, <data>.<group>.<win>.csv, win = first | whole: comma separated,
# '#' comment lines, one header line of column names; every column is addressed by its name, column("t_s").
# A panel is set up by one of (strings run with `eval`):
#   FIRST  the first window (normally the first hour), every sample, time axis in seconds
#   WHOLE  the whole run, decimated, time axis in hours
# after which tt(0) is the time of a row in the panel's unit and src(group) the panel's table of that group.
# The plot lists are built as strings (xyz(), line()) after the panel is set up and run with eval: they embed
# the table names of the current panel.

set encoding utf8

formats = "png pdf"
# Terminals. The PDF is the PNG at another scale: same layout, same font sizes relative to the figure, so the two
# look alike once pasted at the same width. Font sizes in the scripts are given in PNG points through fnt(n).
png_w = 1200; png_h = 840   # px
pdf_w = 8.0                 # in (height in proportion)
base_pt = 16                # default font size of the PNG
png_dpi = 144               # pngcairo draws a font as a PDF page drawn at 144 dpi would (measured)
fscale = 1.0                # font scale of the current terminal: 1 for PNG, pdf_w * png_dpi / png_w for PDF
psz = 1.0                   # point size scale of the current terminal (pdfcairo draws points larger)
fnt(n) = sprintf(",%.3g", n * fscale)
open_fig(name, fmt) = (fmt eq "png" \
    ? sprintf("fscale = 1.0; psz = 1.0; set terminal pngcairo size %d,%d enhanced font 'DejaVu Sans,%g' linewidth 1.3 rounded", \
              png_w, png_h, base_pt) \
    : sprintf("fscale = %.6g; psz = 0.6; set terminal pdfcairo size %gin,%gin enhanced font 'DejaVu Sans,%.3g' linewidth 1.5 rounded", \
              pdf_w * png_dpi / png_w, pdf_w, pdf_w * png_h / png_w, base_pt * pdf_w * png_dpi / png_w)) \
  . "; set output '" . figdir . "/" . name . "." . fmt . "'"

# Re-applied after every `reset` (which clears the datafile format and the line styles).
L_MARGIN = 0.11      # screen fraction: all panels of all figures share the left edge of their plot area
R_KEYOUT = 0.80      # right edge of the plot area when the key sits outside, on the right
STYLE = "set datafile separator comma; set datafile columnheaders; set datafile commentschars '#';" \
      . "set grid lc rgb '#d4d4d4' lw 0.6 dt 1; set border lw 1.0; set tics nomirror; set tics out scale 0.6;" \
      . "set key opaque box lc rgb '#b0b0b0' samplen 2 spacing 1.1;" \
      . "set style line 1 lc rgb '#0072B2' lw 1.6;" \
      . "set style line 2 lc rgb '#D55E00' lw 1.6;" \
      . "set style line 3 lc rgb '#009E73' lw 1.6;" \
      . "set style line 4 lc rgb '#7B3294' lw 1.6;" \
      . "set style line 5 lc rgb '#E69F00' lw 1.6;" \
      . "set style line 6 lc rgb '#56B4E9' lw 1.6;" \
      . "set style line 9 lc rgb '#000000' lw 1.2 dt 2;" \
      . "set style line 8 lc rgb '#555555' lw 1.2 dt 3;" \
      . "set lmargin at screen L_MARGIN; set rmargin at screen 0.97; set ylabel offset 0, 0;" \
      . "set format y '%g'; set mytics default; set mxtics default; yscale = 1.0; acq_y = 0.5; lw_x = 1.6; lw_y = 1.6; lw_z = 1.6"
KEYOUT = "set rmargin at screen R_KEYOUT; set key at screen R_KEYOUT + 0.008, graph 0.5 left center vertical Left reverse nobox"

# Panels
win = "first"
ts = 1.0
yscale = 1.0        # plotted value = yscale * column (e.g. 1000 for mN m)
src(g) = data . "." . g . "." . win . ".csv"
tt(d) = column("t_s") / ts

# Plot lists. xyz(group, prefix, suffix, symbol): the three body-axis components <prefix>{x,y,z}<suffix>.
q(s) = "'" . s . "'"
xyz(g, pre, suf, sym) = \
    sprintf('%s using (tt(0)):(yscale * column("%sx%s")) with lines ls 1 lw lw_x title "%s_x", ', q(src(g)), pre, suf, sym) \
  . sprintf('%s using (tt(0)):(yscale * column("%sy%s")) with lines ls 2 lw lw_y title "%s_y", ', q(src(g)), pre, suf, sym) \
  . sprintf('%s using (tt(0)):(yscale * column("%sz%s")) with lines ls 3 lw lw_z title "%s_z"', q(src(g)), pre, suf, sym)
# line(group, column, style, title)
line(g, col, ls, ti) = sprintf('%s using (tt(0)):(yscale * column("%s")) with lines ls %d title "%s"', q(src(g)), col, ls, ti)
# limits(v, title): dashed lines at +v and -v
limits(v, ti) = sprintf(', %.10g with lines ls 9 title "%s", %.10g with lines ls 9 notitle', v, ti, -v)
limits_first(v, ti) = sprintf('%.10g with lines ls 9 title "%s", %.10g with lines ls 9 notitle, ', v, ti, -v)

# Angles that wrap (true anomaly at 360, yaw and roll at +-180): brkN(x) is NaN where consecutive samples jump
# by more than 180 deg, which breaks the line there instead of drawing a vertical stroke across the panel.
# One state per curve; `eval reset_brk` before each plot command.
reset_brk = "p1_ = NaN; p2_ = NaN; p3_ = NaN"
brk1(x) = (d1_ = abs(x - p1_), p1_ = x, d1_ > 180 ? NaN : x)
brk2(x) = (d2_ = abs(x - p2_), p2_ = x, d2_ > 180 ? NaN : x)
brk3(x) = (d3_ = abs(x - p3_), p3_ = x, d3_ > 180 ? NaN : x)
p1_ = NaN; p2_ = NaN; p3_ = NaN

# Log axes: decades as powers of ten.
LOGY = "set logscale y; set format y '10^{%L}'; set ytics autofreq; set mytics 1"
LINY = "unset logscale y; set format y '%g'; set mytics default"

# Tick steps of the time axes: about six labels, on round values (s for the first window, h for the whole run).
step_s(T) = T <= 300 ? 60 : T <= 600 ? 100 : T <= 1200 ? 200 : T <= 3600 ? 600 : T <= 7200 ? 1200 : 1800
step_h(H) = H <= 0.25 ? 0.05 : H <= 0.5 ? 0.1 : H <= 1 ? 0.2 : H <= 2 ? 0.25 : H <= 6 ? 1 : H <= 12 ? 2 : H <= 24 ? 4 : H <= 48 ? 8 : 24
