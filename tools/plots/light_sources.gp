# light_sources --bench: Gouraud against per-pixel lighting and the tessellation, over the slices
# (tools/plots/lit_slices.gpi). Run by `make bench` as
#   gnuplot -e "csv='out/bench/light_sources.csv'; png='out/bench/light_sources.png'" tools/plots/light_sources.gp
demo = "light_sources"
load system("dirname '".ARG0."'")."/lit_slices.gpi"
