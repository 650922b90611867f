# depth_of_field --bench: error against 1024 eye positions on the lens (a 32x32 grid) and time per
# frame against the pass count, aperture 0.3 at focus 7, the Red Book's tables and regular grids.
# Called as: gnuplot -e "csv='out/bench/depth_of_field.csv'; png='out/bench/depth_of_field.png'" tools/plots/depth_of_field.gp
heading = "depth\\_of\\_field: error against 1024 eye positions on the lens"
series = "redbook_table"
series0 = "k×k grid"
series1 = "Red Book table"
load system("dirname '".ARG0."'")."/accum_passes.gpi"
