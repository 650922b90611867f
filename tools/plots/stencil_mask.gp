# stencil_mask --bench: what asking for buffers the scene does not use costs, the same picture in
# each framebuffer (the error column against stencil only is 0 but for the 4-sample edges), on
# every backend in the CSV (OSMesa has no samples, EGL no accumulation buffer). Run by `make bench` as
#   gnuplot -e "csv='out/bench/stencil_mask.csv'; png='out/bench/stencil_mask.png'" tools/plots/stencil_mask.gp
set terminal pngcairo size 900,600 font "DejaVu Sans,11" noenhanced
set output png
set datafile separator ","
set datafile columnheaders
config(v) = v eq "stencil8" ? 0 : v eq "depth24+stencil8" ? 1 : v eq "depth24+stencil8+accum16" ? 2 : 3
on(b, v) = strcol("backend") eq b ? v : NaN
set title "stencil_mask --bench: the same frame in larger framebuffers than it needs"
set style fill solid 0.85 border -1
set boxwidth 0.35
set xtics ("stencil 8\n(what it needs)" 0, "depth 24\n+ stencil 8" 1, "+ accumulation 16\n(OSMesa only)" 2, "+ 4 samples\n(EGL only)" 3)
set xrange [-0.6:3.6]
set yrange [0:*]
set ylabel "ms per frame (median, glFinish after each)"
set grid ytics
set bmargin 5
set key top left
plot csv using (config(strcol("value")) - 0.18):(on("osmesa", column("ms_per_frame"))) with boxes lc rgb "#4f81bd" title "OSMesa", \
     "" using (config(strcol("value")) + 0.18):(on("egl", column("ms_per_frame"))) with boxes lc rgb "#9bbb59" title "EGL"
