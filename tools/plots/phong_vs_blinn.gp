# phong_vs_blinn --bench: one large Blinn sphere with exponent factor·16 against one Phong sphere
# with S = 16 (the RMS error is smallest near the best factor), and the per-pixel render's slices
# against 256 slices; one backend (osmesa where it ran, else egl). Run by `make bench` as
#   gnuplot -e "csv='out/bench/phong_vs_blinn.csv'; png='out/bench/phong_vs_blinn.png'" tools/plots/phong_vs_blinn.gp
set terminal pngcairo size 900,700 font "DejaVu Sans,11" noenhanced
set output png
set datafile separator ","
set datafile columnheaders
backend = "osmesa"
stats csv using (strcol("backend") eq backend ? 1 : NaN) nooutput
if (STATS_records == 0) backend = "egl"
pick(knob, v) = (strcol("backend") eq backend && strcol("knob") eq knob) ? v : NaN
set grid
set key top center
set multiplot layout 2,1 title sprintf("phong_vs_blinn --bench (%s, default light)", backend)
set xlabel "Blinn exponent / Phong exponent (Phong S = 16)"
set xrange [0.5:8.5]
set ylabel "RMS error against Phong (LSB of 255)"
plot csv using (column("value")):(pick("blinn_factor_vs_phong_s16", column("rms_error_lsb"))) \
       with linespoints lw 2 pt 7 lc rgb "#4f81bd" title "Blinn (h·N)^(factor·16) against Phong (r·a)^16"
set logscale x 2
set xrange [6:170]
set xlabel "slices (and stacks) per sphere"
set ylabel "RMS error against 256 slices (LSB)"
set y2label "ms per frame"
set ytics nomirror
set y2tics
plot csv using (column("value")):(pick("per_pixel_slices", column("rms_error_lsb"))) \
       with linespoints lw 2 pt 7 lc rgb "#c0504d" title "RMS error (left)", \
     "" using (column("value")):(pick("per_pixel_slices", column("ms_per_frame"))) axes x1y2 \
       with linespoints lw 2 pt 5 lc rgb "#9bbb59" title "ms per frame (right)"
unset multiplot
