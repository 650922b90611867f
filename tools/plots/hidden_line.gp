# hidden_line --bench: the three hidden-line methods' time per frame and error against the stencil
# method, and glPolygonOffset's factor (units 1) against the same reference; one backend (osmesa
# where it ran, else egl). Run by `make bench` as
#   gnuplot -e "csv='out/bench/hidden_line.csv'; png='out/bench/hidden_line.png'" tools/plots/hidden_line.gp
set terminal pngcairo size 900,700 font "DejaVu Sans,11" noenhanced
set output png
set datafile separator ","
set datafile columnheaders
backend = "osmesa"
stats csv using (strcol("backend") eq backend ? 1 : NaN) nooutput
if (STATS_records == 0) backend = "egl"
pick(knob, v) = (strcol("backend") eq backend && strcol("knob") eq knob) ? v : NaN
method(v) = v eq "naive" ? 0 : v eq "stencil" ? 1 : 2
set multiplot layout 2,1 title sprintf("hidden_line --bench (%s)", backend)
set style fill solid 0.85 border -1
set boxwidth 0.35
set xtics ("naive (z-fighting)" 0, "stencil" 1, "polygon offset (factor 1)" 2)
set xrange [-0.6:2.6]
set yrange [0:*]
set grid ytics
set key outside top center horizontal
set ylabel "RMS error against stencil (LSB)"
set y2label "ms per frame"
set ytics nomirror
set y2tics
set y2range [0:*]
plot csv using (method(strcol("value")) - 0.18):(pick("method", column("rms_error_lsb"))) with boxes lc rgb "#c0504d" title "RMS error (left)", \
     "" using (method(strcol("value")) + 0.18):(pick("method", column("ms_per_frame"))) axes x1y2 with boxes lc rgb "#4f81bd" title "ms per frame (right)"
unset y2tics
unset y2label
set ytics mirror
set xtics autofreq
set xrange [-0.5:17]
set xlabel "glPolygonOffset factor (units 1)"
set ylabel "RMS error against stencil (LSB)"
set key inside top right
plot csv using (column("value")):(pick("offset_factor", column("rms_error_lsb"))) with linespoints lw 2 pt 7 lc rgb "#c0504d" \
       title "polygon offset: 0 leaves the fighting, too much shows hidden edges"
unset multiplot
