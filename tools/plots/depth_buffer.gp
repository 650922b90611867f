# depth_buffer --bench: the frame with each depth buffer the backend offers, time per frame and the
# error against the deepest one, on every backend in the CSV. Run by `make bench` as
#   gnuplot -e "csv='out/bench/depth_buffer.csv'; png='out/bench/depth_buffer.png'" tools/plots/depth_buffer.gp
set terminal pngcairo size 900,560 font "DejaVu Sans,11" noenhanced
set output png
set datafile separator ","
set datafile columnheaders
on(b, v) = strcol("backend") eq b ? v : NaN
set title "depth_buffer --bench: depth bits against time and picture (near 1, far 10)"
set style fill solid 0.85 border -1
set boxwidth 1.6
set xlabel "depth bits"
set xtics (16, 24, 32)
set xrange [12:36]
set yrange [0:*]
set ylabel "ms per frame (median, glFinish after each)"
set y2label "RMS error against the deepest buffer (LSB)"
set ytics nomirror
set y2tics
set y2range [0:*]
set grid ytics
set key top left
plot csv using (column("value") - 0.9):(on("osmesa", column("ms_per_frame"))) with boxes lc rgb "#4f81bd" title "ms per frame, OSMesa (left)", \
     "" using (column("value") + 0.9):(on("egl", column("ms_per_frame"))) with boxes lc rgb "#9bbb59" title "ms per frame, EGL (left)", \
     "" using (column("value")):(on("osmesa", column("rms_error_lsb"))) axes x1y2 with points pt 7 ps 1.5 lc rgb "#c0504d" title "RMS error, OSMesa (right)", \
     "" using (column("value")):(on("egl", column("rms_error_lsb"))) axes x1y2 with points pt 6 ps 2 lc rgb "#c0504d" title "RMS error, EGL (right)"
