#!/bin/sh
# The golden suite's wall time, measured in one run with the same parallelism:
#   before — the same headless renders, one demo process each (every variant on osmesa and egl, and
#            every wrong render on osmesa), as the suite ran them before --batch; PNGs written, the
#            comparisons (done in the test process either way) left out, so this is a lower bound;
#   after  — ctest -L golden (one --batch process per demo and backend, with the comparisons), and
#            the whole golden suite in one ctest run: those tests and window.golden (the window
#            renders under Xvfb), with the same parallelism;
#   the baseline — one bare OSMesa process per render of the whole suite (build/bin/bare_osmesa),
#            run before and after the rest, its figure the mean of the two runs.
# Prints the render counts, the wall times and the ratios.
#   tools/time_golden_suite.sh [BUILD] [JOBS]      (make bench-suite)
set -eu
build=${1:-build}
jobs=${2:-2}
bare=$build/bin/bare_osmesa
[ -x "$bare" ] || {
  echo "time_golden_suite: $bare was not built (no OSMesa)" >&2
  exit 1
}
size=256x256 # the goldens'
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# One line per headless render: demo, backend, variant, then --set arguments.
variants=0
for demo in $(cat "$build/demos.txt"); do
  for variant in $("$build/bin/$demo" --list-variants); do
    variants=$((variants + 1))
    for backend in osmesa egl; do echo "$demo $backend $variant" >>"$scratch/renders"; done
  done
done
grep -vE '^(#|$)' tests/golden/wrong_renders.tsv | while IFS='	' read -r demo variant settings why; do
  printf '%s osmesa %s' "$demo" "$variant"
  for s in $settings; do printf ' --set %s' "$s"; done
  echo
done >>"$scratch/renders"
wrong=$(grep -cvE '^(#|$)' tests/golden/wrong_renders.tsv)
headless=$(wc -l <"$scratch/renders")
window=0
if ctest --test-dir "$build" -N -L '^window$' | grep -qE 'Test +#[0-9]+: window\.golden$'; then window=$variants; fi
renders=$((headless + window))

now() { date +%s.%N; }
calc() { awk "BEGIN { print $1 }"; }
bare_run() {
  start=$(now)
  seq "$renders" | xargs -P "$jobs" -I{} "$bare" "$scratch/{}.raw"
  calc "$(now) - $start"
}
per_process_run() {
  start=$(now)
  # Each line: its number, demo, backend, variant, --set arguments; $0 of the inner sh is the build.
  awk '{ printf "%d %s\n", NR, $0 }' "$scratch/renders" |
    SCRATCH=$scratch xargs -P "$jobs" -L 1 sh -c 'n=$1 demo=$2 backend=$3 variant=$4; shift 4
      "$0/bin/$demo" --backend "$backend" --variant "$variant" --size '"$size"' --out "$SCRATCH/p$n.png" "$@" ||
      { echo "time_golden_suite: $demo/$variant on $backend failed" >&2; exit 255; }' "$build"
  calc "$(now) - $start"
}
ctest_run() { # ctest's selection, e.g. -L '^golden$'
  start=$(now)
  ctest --test-dir "$build" -j "$jobs" "$@" >"$scratch/ctest.log" || {
    cat "$scratch/ctest.log"
    exit 1
  }
  calc "$(now) - $start"
}

bare1=$(bare_run)
before=$(per_process_run)
golden=$(ctest_run -L '^golden$')
suite=$golden
[ "$window" -eq 0 ] || suite=$(ctest_run -R '^(golden\..*|window\.golden)$')
bare2=$(bare_run)
bare_mean=$(calc "($bare1 + $bare2) / 2")
printf 'renders: %d headless (%d variants x osmesa, egl + %d wrong renders) + %d in a window; %d jobs in parallel\n' \
  "$headless" "$variants" "$wrong" "$window" "$jobs"
printf 'before: one demo process per headless render: %.1f s\n' "$before"
printf 'after: ctest -L golden (one process per demo and backend, comparisons included): %.1f s\n' "$golden"
printf 'after: the whole golden suite, ctest -L golden and window.golden in one run: %.1f s\n' "$suite"
printf 'baseline: one bare OSMesa process per render of the whole suite: %.1f s (runs: %.1f s, %.1f s)\n' \
  "$bare_mean" "$bare1" "$bare2"
printf 'ratio headless after / before: %.2f\n' "$(calc "$golden / $before")"
printf 'ratio whole suite / baseline: %.2f\n' "$(calc "$suite / $bare_mean")"
