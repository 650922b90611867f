# materials --bench: Gouraud against per-pixel lighting and the tessellation, over the slices
# (tools/plots/lit_slices.gpi). Run by `make bench` as
#   gnuplot -e "csv='out/bench/materials.csv'; png='out/bench/materials.png'" tools/plots/materials.gp
demo = "materials"
load system("dirname '".ARG0."'")."/lit_slices.gpi"
