# Figure 1: the curve and its Gauss map (data: pnsim paper curve).
# gnuplot -e "dir='DIR'; out='F.png'" fig1.gp
set terminal pngcairo size 1100,480 font "DejaVu Sans,11" background rgb "white"
set output out
set multiplot layout 1,2 title "Figure 1. A 2-D curve and its Gauss map (y = 0.6x + x^3/12, parabolic point at x = 0)"
set size ratio -1
set key top left
set title "curve, with unit normals"
set xrange [-2.6:2.6]
plot dir.'/curve.dat' u 1:2 w l lw 2 lc rgb "#204080" t "curve", \
     dir.'/curve.dat' every 40 u 1:2:($3*0.5):($4*0.5) w vectors head filled lc rgb "#c04020" t "normals", \
     dir.'/events.dat' u (strcol(1) eq "a" ? $2 : NaN):3 w p pt 7 ps 1.5 lc rgb "black" t "parabolic point"
set title "Gauss map (drawn at radius 1 + 0.25 s along the curve): it folds back"
set xrange [-1.6:0.4]
set yrange [-0.2:1.5]
set parametric
set trange [0:2*pi]
plot cos(t), sin(t) w l lc rgb "#999999" t "unit circle", \
     dir.'/gauss.dat' u 1:2 w l lw 2 lc rgb "#c04020" t "normals of the curve", \
     dir.'/gauss.dat' every 800 u 1:2 w p pt 7 ps 1.2 lc rgb "#204080" t "ends (s = 0, 1)"
unset multiplot
