# accum_aa --bench: error against 1024 passes (a 32x32 grid) and time per frame against the pass
# count, the Red Book's jitter tables and regular grids, native and emulated.
# Called as: gnuplot -e "csv='out/bench/accum_aa.csv'; png='out/bench/accum_aa.png'" tools/plots/accum_aa.gp
heading = "accum\\_aa: scene anti-aliasing, error against 1024 passes"
series = "redbook_table"
series0 = "k×k grid"
series1 = "Red Book table"
load system("dirname '".ARG0."'")."/accum_passes.gpi"
