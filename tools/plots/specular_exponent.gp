# specular_exponent --bench: Gouraud against per-pixel lighting and the tessellation, over the slices
# (tools/plots/lit_slices.gpi). Run by `make bench` as
#   gnuplot -e "csv='out/bench/specular_exponent.csv'; png='out/bench/specular_exponent.png'" tools/plots/specular_exponent.gp
demo = "specular_exponent"
load system("dirname '".ARG0."'")."/lit_slices.gpi"
