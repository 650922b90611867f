# reflection_color --bench: the spheres' slices (GL lights per vertex), time per frame against the
# image error relative to 128 slices, one backend (osmesa where it ran, else egl). Run by `make bench` as
#   gnuplot -e "csv='out/bench/reflection_color.csv'; png='out/bench/reflection_color.png'" tools/plots/reflection_color.gp
set terminal pngcairo size 900,560 font "DejaVu Sans,11" noenhanced
set output png
set datafile separator ","
set datafile columnheaders
backend = "osmesa"
stats csv using (strcol("backend") eq backend ? 1 : NaN) nooutput
if (STATS_records == 0) backend = "egl"
mine(v) = strcol("backend") eq backend ? v : NaN
set title sprintf("reflection_color: sphere slices (stacks: half) against 128 slices (%s)", backend)
set xlabel "slices per sphere"
set logscale x 2
set ylabel "ms per frame (median, glFinish after each)"
set y2label "RMS error against 128 slices (LSB of 255)"
set logscale y
set ytics nomirror
set y2tics
set grid
set key top center
plot csv using (column("value")):(mine(column("ms_per_frame"))) with linespoints lw 2 pt 7 title "time per frame (left)", \
     "" using (column("value")):(mine(column("rms_error_lsb"))) axes x1y2 with linespoints lw 2 pt 5 title "RMS error (right)"
