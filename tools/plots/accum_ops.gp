# accum_ops --bench: the cost of one glAccum operation, the context's own buffer (native, OSMesa)
# against the float32 emulation (OSMesa and EGL), and each one's error against the lecture's table.
# Called as: gnuplot -e "csv='out/bench/accum_ops.csv'; png='out/bench/accum_ops.png'" tools/plots/accum_ops.gp
set datafile separator ","
set terminal pngcairo size 900,620 font "DejaVu Sans,11"
set output png
ops = "accum load add mult return"
op_index(v) = (v[1:5] eq "accum") ? 0 : (v[1:4] eq "load") ? 1 : (v[1:3] eq "add") ? 2 : (v[1:4] eq "mult") ? 3 : 4
# bar position: native OSMesa left, emulated OSMesa middle, emulated EGL right
slot(b, native) = native > 0.5 ? -0.27 : (b eq "osmesa" ? 0 : 0.27)
set xtics ("GL\\_ACCUM" 0, "GL\\_LOAD" 1, "GL\\_ADD" 2, "GL\\_MULT" 3, "GL\\_RETURN" 4)
set xrange [-0.6:4.6]
set style fill solid 0.85 border -1
set boxwidth 0.25
set grid ytics
set key outside top center horizontal
set multiplot layout 2,1 title "glAccum at the frame size, one operation = (t(n steps) − t(none)) / n\nn = 64 for ACCUM, ADD and MULT, 1 for LOAD and RETURN"
set ylabel "ms per operation"
set yrange [0:*]
plot csv every ::1 using (op_index(strcol(3)) + slot(strcol(1), $7)):($7 > 0.5 ? $9 : 1/0) with boxes lc rgb "#c0504d" title "native (Mesa 16-bit, OSMesa)", \
     ""  every ::1 using (op_index(strcol(3)) + slot(strcol(1), $7)):($7 < 0.5 && strcol(1) eq "osmesa" ? $9 : 1/0) with boxes lc rgb "#4f81bd" title "emulated (RGBA32F FBO, OSMesa)", \
     ""  every ::1 using (op_index(strcol(3)) + slot(strcol(1), $7)):($7 < 0.5 && strcol(1) eq "egl" ? $9 : 1/0) with boxes lc rgb "#9bbb59" title "emulated (RGBA32F FBO, EGL)"
set ylabel "max error against the table (LSB)"
set yrange [0:2]
set ytics 0.5
plot csv every ::1 using (op_index(strcol(3)) + slot(strcol(1), $7)):($7 > 0.5 ? $6 + 0.02 : 1/0) with boxes lc rgb "#c0504d" notitle, \
     ""  every ::1 using (op_index(strcol(3)) + slot(strcol(1), $7)):($7 < 0.5 && strcol(1) eq "osmesa" ? $6 + 0.02 : 1/0) with boxes lc rgb "#4f81bd" notitle, \
     ""  every ::1 using (op_index(strcol(3)) + slot(strcol(1), $7)):($7 < 0.5 && strcol(1) eq "egl" ? $6 + 0.02 : 1/0) with boxes lc rgb "#9bbb59" notitle
unset multiplot
