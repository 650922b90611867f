# aa --bench: every scene anti-aliasing technique and setting on the one test scene, its RMS error
# against the exact box-filtered image (rmse_lsb) against its time per frame, both on log axes; the
# Pareto front (no other setting is both faster and closer: the CSV's pareto column) joined by a
# line; every point labelled with its technique and setting.
# Called as: gnuplot -e "csv='out/bench/aa.csv'; png='out/bench/aa.png'" tools/plots/aa.gp
set datafile separator ","
set datafile columnheaders
# make bench appends one sweep per headless backend; the plot shows the first one's (osmesa where built).
backend = system("awk -F, 'NR == 2 { print $1 }' ".csv)
size = system("awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i } NR == 2 { print $c[\"width\"] \"x\" $c[\"height\"] }' ".csv)
set terminal pngcairo size 1200,850 font "DejaVu Sans,11"
set output png
set logscale xy
set grid xtics ytics mxtics mytics
set key bottom left box opaque
set title "Scene anti-aliasing on the test scene: error against time per frame (".size.", ".backend.")"
set xlabel "ms per frame (median of the timed frames, glFinish after each)"
set ylabel "RMS error against the exact box filter (LSB, 8-bit values)"
mine = 'strcol("backend") eq backend'
stats csv using (@mine ? column("ms_per_frame") : 1/0):(@mine ? column("rmse_lsb") : 1/0) nooutput
set xrange [STATS_min_x / 2 : STATS_max_x * 3]
set yrange [STATS_min_y / 1.5 : STATS_max_y * 1.6]
is(name) = (@mine && strcol("knob") eq name) ? column("rmse_lsb") : 1/0
# Labels: accumulation to the left of its points, the rest to the right; of the two settings that
# land at one error (MSAA 2 and 4 where GL rounds 2 up; post-AA on the edges or the whole screen),
# the first below its point and the second above.
name = 'strcol("knob")." ".strcol("value")'
left = '(@mine && strcol("knob") eq "accumulation" ? @name : "")'
below = '(@mine && (@name eq "msaa 2" || @name eq "post_aa edges") ? @name : "")'
above = '(@mine && (@name eq "msaa 4" || @name eq "post_aa full_screen") ? @name : "")'
right = '(@mine && strcol("knob") ne "accumulation" && @below eq "" && @above eq "" ? @name : "")'
# The front's rows of this backend as ms_per_frame,rmse_lsb under that header, sorted by time.
front = "< awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; print \"ms_per_frame,rmse_lsb\"; next } $1 == \"". \
        backend."\" && $c[\"pareto\"] == 1 { print $c[\"ms_per_frame\"] \",\" $c[\"rmse_lsb\"] }' ".csv." | sort -g"
plot front using 1:2 with linespoints lw 6 pt 6 ps 3 lc rgb "#c8c8c8" title "Pareto front (nothing both faster and closer)", \
     csv using "ms_per_frame":(is("none")) with points pt 7 ps 1.6 lc rgb "black" title "none (1 sample per pixel)", \
     csv using "ms_per_frame":(is("accumulation")) with points pt 5 ps 1.4 lc rgb "#4f81bd" title "accumulation (passes)", \
     csv using "ms_per_frame":(is("ssaa")) with points pt 9 ps 1.6 lc rgb "#c0504d" title "SSAA (k×k sub-pixels)", \
     csv using "ms_per_frame":(is("msaa")) with points pt 11 ps 1.6 lc rgb "#9bbb59" title "MSAA (samples asked for)", \
     csv using "ms_per_frame":(is("post_aa")) with points pt 13 ps 1.6 lc rgb "#8064a2" title "post-AA (edges only, full screen)", \
     csv using "ms_per_frame":(is("msaa_post_aa")) with points pt 15 ps 1.6 lc rgb "#f79646" title "MSAA 4 + post-AA", \
     csv using "ms_per_frame":"rmse_lsb":(@left) with labels offset char -1.2,0 right font ",9" noenhanced notitle, \
     csv using "ms_per_frame":"rmse_lsb":(@right) with labels offset char 1.2,0 left font ",9" noenhanced notitle, \
     csv using "ms_per_frame":"rmse_lsb":(@below) with labels offset char 0,-1.3 center font ",9" noenhanced notitle, \
     csv using "ms_per_frame":"rmse_lsb":(@above) with labels offset char 0,1.3 center font ",9" noenhanced notitle
