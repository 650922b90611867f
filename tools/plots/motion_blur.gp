# motion_blur --bench: error against 1024 instants of the shutter interval and time per frame
# against the number of instants, 120 degrees/s over 0.25 s; 2^k instants (the slide's 2^n images)
# and other counts.
# Called as: gnuplot -e "csv='out/bench/motion_blur.csv'; png='out/bench/motion_blur.png'" tools/plots/motion_blur.gp
heading = "motion\\_blur: error against 1024 instants"
series = "power_of_two"
series0 = "other counts"
series1 = "2^k instants"
load system("dirname '".ARG0."'")."/accum_passes.gpi"
