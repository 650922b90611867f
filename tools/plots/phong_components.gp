# phong_components --bench: Gouraud against per-pixel lighting and the tessellation, over the slices
# (tools/plots/lit_slices.gpi). Run by `make bench` as
#   gnuplot -e "csv='out/bench/phong_components.csv'; png='out/bench/phong_components.png'" tools/plots/phong_components.gp
demo = "phong_components"
load system("dirname '".ARG0."'")."/lit_slices.gpi"
