# Figure 2: the polygonalization, and the vertical normal component under
# exact and linear interpolation, with the events a (where the fold is)
# and b (where linear interpolation puts it).
# gnuplot -e "dir='DIR'; out='F.png'" fig2.gp
set terminal pngcairo size 1100,480 font "DejaVu Sans,11" background rgb "white"
set output out
set multiplot layout 1,2 title "Figure 2. Polygonalization and the vertical normal component: a, where reflection events should occur; b, where they do"
set key top left
set title "\"surface\" and its \"polygonalization\""
set size ratio -1
plot dir.'/curve.dat' u 1:2 w l lw 2 lc rgb "#204080" t "surface", \
     dir.'/poly.dat' u 1:2 w lp lw 1.5 pt 7 lc rgb "#208040" t "polygonalization", \
     dir.'/poly.dat' u 1:2:($3*0.5):($4*0.5) w vectors head filled lc rgb "#208040" t "vertex normals"
set size noratio
set title "vertical component of the normal"
set xlabel "x"
set ylabel "n_y"
set key bottom center
ax = real(system("awk '$1==\"a\" {print $2}' ".dir."/events.dat")); ay = real(system("awk '$1==\"a\" {print $4}' ".dir."/events.dat"))
bx = real(system("awk '$1==\"b\" {print $2}' ".dir."/events.dat")); by = real(system("awk '$1==\"b\" {print $4}' ".dir."/events.dat"))
set label 1 "a" at ax, ay + 0.012 center font ",14"
set label 2 "b" at bx, by + 0.012 center font ",14"
set arrow 1 from ax, graph 0 to ax, ay nohead dt 2 lc rgb "black"
set arrow 2 from bx, graph 0 to bx, by nohead dt 2 lc rgb "#208040"
plot dir.'/fig2.dat' u 1:2 w l lw 2 lc rgb "#204080" t "exact (parametric) normal", \
     dir.'/fig2.dat' u 1:3 w l lw 2 lc rgb "#208040" t "linear (Phong) interpolation", \
     dir.'/poly.dat' u 1:4 w p pt 7 lc rgb "#208040" notitle
unset multiplot
