# color_models --bench: the L*a*b* slice's grid of per-vertex quads, time per frame against the
# image error relative to the 512-cell grid. Run by `make bench` as
#   gnuplot -e "csv='out/bench/color_models.csv'; png='out/bench/color_models.png'" tools/plots/color_models.gp
set terminal pngcairo size 900,560 font "DejaVu Sans,11" noenhanced
set output png
set datafile separator ","
set title "color_models: L*a*b* slice, grid cells per side (against 512 cells)"
set xlabel "cells per side"
set logscale x 2
set ylabel "ms per frame"
set y2label "RMS error (LSB)"
set logscale y
set ytics nomirror
set y2tics
set grid
set key top center
plot csv using 3:4 every ::1 with linespoints lw 2 pt 7 title "time per frame (ms, left)", \
     csv using 3:5 every ::1 axes x1y2 with linespoints lw 2 pt 5 title "RMS error (LSB, right)"
