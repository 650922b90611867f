# soft_shadows --bench: error against 1024 points of the area light (a 32x32 grid) and time per
# frame against the number of light points, light side 1.5, the Red Book's tables and regular grids.
# Called as: gnuplot -e "csv='out/bench/soft_shadows.csv'; png='out/bench/soft_shadows.png'" tools/plots/soft_shadows.gp
heading = "soft\\_shadows: error against 1024 light points"
series = "redbook_table"
series0 = "k×k grid"
series1 = "Red Book table"
load system("dirname '".ARG0."'")."/accum_passes.gpi"
