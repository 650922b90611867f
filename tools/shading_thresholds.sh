#!/bin/sh
# The "equal quality" table of docs/shading.md from `make bench DEMO=shading` (out/bench/shading.csv):
# for each threshold T (LSB, RMSE inside the silhouette) the triangles and ms per frame each method
# needs to reach it, and the lecture's ratios. Between the two measured tessellations around T the
# triangles and the ms are interpolated linearly in log(rmse) against log(value); "-" where the sweep
# never reaches T. A row per threshold and backend: two measurements of the same rasteriser on a
# shared machine, whose spread shows the timing noise.
#   usage: tools/shading_thresholds.sh out/bench/shading.csv [T ...]   (default T: 1 2 4 8)
set -e
if [ $# -lt 1 ] || [ ! -f "$1" ] || [ ! -r "$1" ]; then
  echo "usage: tools/shading_thresholds.sh SHADING_CSV [THRESHOLD_LSB ...]" >&2
  exit 2
fi
csv=$1
shift
thresholds=${*:-1 2 4 8}
for t in $thresholds; do
  case $t in
    '' | *[!0-9.]* | *.*.* | .)
      echo "shading_thresholds: a threshold must be a positive number of LSB, got '$t'" >&2
      exit 2
      ;;
  esac
done
awk -F, -v thresholds="$thresholds" '
  NR == 1 {
    for (i = 1; i <= NF; ++i) column[$i] = i
    n = split("backend knob triangles ms_per_frame rmse_lsb", needed, " ")
    for (k = 1; k <= n; ++k) if (!(needed[k] in column)) { print "shading_thresholds: the CSV has no column " needed[k] > "/dev/stderr"; failed = 1; exit 1 }
    next
  }
  { backend[$column["backend"]] = 1; rows[NR] = $0 }
  END {
    if (failed) exit 1
    n = split(thresholds, ts, " ")
    split("flat gouraud phong", methods, " ")
    print "| RMSE <= T | backend | flat: triangles / ms | Gouraud | Phong | triangles flat/Gouraud | Gouraud/Phong | ms flat/Gouraud | flat/Phong |"
    print "|---|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= n; ++i) {
      t = ts[i] + 0
      for (b = 1; b <= 2; ++b) {
        use = b == 1 ? "osmesa" : "egl"
        if (!(use in backend)) continue
        for (m = 1; m <= 3; ++m) {
          tri[m] = ""; ms[m] = ""
          have = 0
          for (r = 2; r in rows; ++r) {
            split(rows[r], f, ",")
            if (f[column["backend"]] != use || f[column["knob"]] != methods[m]) continue
            e = f[column["rmse_lsb"]] + 0; x = f[column["triangles"]] + 0; y = f[column["ms_per_frame"]] + 0
            if (e <= t) {
              if (have && pe > t) {  # between the previous row and this one
                w = (log(t) - log(pe)) / (log(e) - log(pe))
                tri[m] = exp(log(px) + w * (log(x) - log(px))); ms[m] = exp(log(py) + w * (log(y) - log(py)))
              } else { tri[m] = x; ms[m] = y }
              break
            }
            have = 1; pe = e; px = x; py = y
          }
        }
        printf "| %g LSB | %s", t, use
        for (m = 1; m <= 3; ++m) printf(tri[m] == "" ? " | -" : " | %.0f / %.1f", tri[m], ms[m])
        printf " | %s | %s | %s | %s |\n", ratio(tri[1], tri[2]), ratio(tri[2], tri[3]), ratio(ms[1], ms[2]), ratio(ms[1], ms[3])
      }
    }
  }
  function ratio(a, b) { return (a == "" || b == "") ? "-" : sprintf("%.2g", a / b) }
' "$csv"
