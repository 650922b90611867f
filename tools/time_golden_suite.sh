#!/bin/sh
# The cost of the golden suite (ctest labels golden and window: osmesa, egl, the wrong renders and
# the window, one demo process per backend) against the baseline of one bare OSMesa process per
# render (build/bin/bare_osmesa), measured in one run with the same parallelism: bare, suite, bare
# again, the baseline the mean of its two runs. Prints the renders, the wall times and the ratio.
#   tools/time_golden_suite.sh [BUILD] [JOBS]      (make bench-suite)
set -eu
build=${1:-build}
jobs=${2:-2}
bare=$build/bin/bare_osmesa
[ -x "$bare" ] || { echo "time_golden_suite: $bare was not built (no OSMesa)" >&2; exit 1; }

variants=0
for demo in $(cat "$build/demos.txt"); do
  variants=$((variants + $("$build/bin/$demo" --list-variants | wc -l)))
done
# One golden test per backend (golden.osmesa, golden.egl, window.golden) renders every variant.
suites=$(ctest --test-dir "$build" -N -L '^(golden|window)$' | grep -cE 'Test +#[0-9]+: (golden\.(osmesa|egl)|window\.golden)$' || true)
wrong=$(grep -cvE '^(#|$)' tests/golden/wrong_renders.tsv)
renders=$((variants * suites + wrong))

now() { date +%s.%N; }
calc() { awk "BEGIN { print $1 }"; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
bare_run() {
  start=$(now)
  seq "$renders" | xargs -P "$jobs" -I{} "$bare" "$scratch/{}.raw"
  calc "$(now) - $start"
}

bare1=$(bare_run)
start=$(now)
ctest --test-dir "$build" -j "$jobs" -L '^(golden|window)$' >"$scratch/ctest.log" || { cat "$scratch/ctest.log"; exit 1; }
suite=$(calc "$(now) - $start")
bare2=$(bare_run)
bare_mean=$(calc "($bare1 + $bare2) / 2")
printf 'renders: %d (%d variants x %d backends + %d wrong renders), %d jobs in parallel\n' \
  "$renders" "$variants" "$suites" "$wrong" "$jobs"
printf 'one bare OSMesa process per render: %.1f s (runs: %.1f s, %.1f s)\n' "$bare_mean" "$bare1" "$bare2"
printf 'golden suite (ctest -L golden|window): %.1f s\n' "$suite"
printf 'ratio suite / bare: %.2f\n' "$(calc "$suite / $bare_mean")"
