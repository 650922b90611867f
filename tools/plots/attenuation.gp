# attenuation --bench: Gouraud against per-pixel lighting and the tessellation, over the slices
# (tools/plots/lit_slices.gpi). Run by `make bench` as
#   gnuplot -e "csv='out/bench/attenuation.csv'; png='out/bench/attenuation.png'" tools/plots/attenuation.gp
demo = "attenuation"
load system("dirname '".ARG0."'")."/lit_slices.gpi"
