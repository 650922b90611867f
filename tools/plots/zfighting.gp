# zfighting --bench: the measured smallest clean separation (points) against the prediction of
# common/depth/plane_pair.h (lines) and the first-order Δz at the far edge (dashed), over far/near,
# for each depth bit count in the CSV. Called by `make bench` as
#   gnuplot -e "csv='out/bench/zfighting.csv'; png='out/bench/zfighting.png'" tools/plots/zfighting.gp
set datafile separator ","
set datafile columnheaders
set datafile missing "nan"
set terminal pngcairo size 900,600 font "DejaVu Sans,11"
set output png
set title "z-fighting: smallest separation without red pixels (planes at distance 10, far 100, 256×256)"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "far / near"
set ylabel "separation (eye-space units)"
set grid
set key bottom right box opaque
set xrange [50:2e5]
colour(b) = b == 16 ? "#e08000" : b == 24 ? "#2090e0" : "#c030c0"
bits(b) = column("depth_bits") == b
plot for [b in "16 24 32"] csv using (100/column("value")):(bits(b+0) ? column("predicted_separation") : 1/0) \
       with lines lw 2 lc rgb colour(b+0) title sprintf("predicted, %s bits", b), \
     for [b in "16 24 32"] csv using (100/column("value")):(bits(b+0) ? column("first_order_step") : 1/0) \
       with lines dt 2 lc rgb colour(b+0) title sprintf("first-order Δz, %s bits", b), \
     for [b in "16 24 32"] csv using (100/column("value")):(bits(b+0) ? column("measured_separation") : 1/0) \
       with points pt 7 ps 1.3 lc rgb colour(b+0) title sprintf("measured, %s bits", b)
