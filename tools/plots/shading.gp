# shading --bench: the error of flat, Gouraud and Phong shading against the exact picture (RMSE
# inside the silhouette) over the triangles drawn and over the milliseconds per frame, one line
# per method, with the "equal quality" threshold of docs/shading.md (2 LSB) and the floor that 8-bit
# rounding alone sets (uniform rounding errors: 1/sqrt(12) LSB RMS).
# Called by `make bench` as: gnuplot -e "csv='out/bench/shading.csv'; png='out/bench/shading.png'" shading.gp
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1200,520 font "DejaVu Sans,11"
set output png

# One backend's rows: osmesa where it ran, else egl (Mesa >= 25.1 has no OSMesa).
backend = "osmesa"
stats csv using (strcol("backend") eq backend ? 1 : NaN) nooutput
if (STATS_records == 0) backend = "egl"
row(method, value) = (strcol("backend") eq backend && strcol("knob") eq method) ? value : NaN
threshold = 2
rounding = 1 / sqrt(12)

set multiplot layout 1,2 title sprintf("Flat, Gouraud and Phong shading of the sphere against the exact surface lit per pixel (%s)", backend)
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set ylabel "RMSE inside the silhouette [LSB of 255]"
set format x "10^{%T}"
set key top right box opaque
set yrange [0.1:1000]  # room above the curves for the key
set style line 1 lc rgb "#d62728" lw 2 pt 7 ps 0.8
set style line 2 lc rgb "#1f77b4" lw 2 pt 5 ps 0.8
set style line 3 lc rgb "#2ca02c" lw 2 pt 9 ps 0.9
set style line 4 lc rgb "#555555" lw 1.5 dt 2
set style line 5 lc rgb "#999999" lw 1.5 dt 3
set arrow 1 from graph 0, first threshold to graph 1, first threshold nohead ls 4
set arrow 2 from graph 0, first rounding to graph 1, first rounding nohead ls 5

set title "error against polygon count"
set xlabel "triangles drawn"
plot csv using (row("flat", column("triangles"))):(column("rmse_lsb")) with linespoints ls 1 title "Flat (GL\\_FLAT)", \
     "" using (row("gouraud", column("triangles"))):(column("rmse_lsb")) with linespoints ls 2 title "Gouraud (GL\\_SMOOTH)", \
     "" using (row("phong", column("triangles"))):(column("rmse_lsb")) with linespoints ls 3 title "Phong (GLSL)", \
     NaN with lines ls 4 title sprintf("equal quality: %g LSB", threshold), \
     NaN with lines ls 5 title sprintf("8-bit rounding alone: %.2f LSB", rounding)

set title "error against run time"
set xlabel "ms per frame (the fastest round's median, glFinish after each frame)"
set format x "%g"
plot csv using (row("flat", column("ms_per_frame"))):(column("rmse_lsb")) with linespoints ls 1 title "Flat (GL\\_FLAT)", \
     "" using (row("gouraud", column("ms_per_frame"))):(column("rmse_lsb")) with linespoints ls 2 title "Gouraud (GL\\_SMOOTH)", \
     "" using (row("phong", column("ms_per_frame"))):(column("rmse_lsb")) with linespoints ls 3 title "Phong (GLSL)", \
     NaN with lines ls 4 title sprintf("equal quality: %g LSB", threshold), \
     NaN with lines ls 5 title sprintf("8-bit rounding alone: %.2f LSB", rounding)
unset multiplot
