# Normal error against the true surface (ray cast) against triangle
# count: mean (solid) and 99th percentile (dashed), degrees, for flat,
# linear and parametric normals; data from paper.sh (DIR/err_SCENE_MODE.dat:
# triangles mean p99 max).
# gnuplot -e "dir='DIR'; out='F.png'" err.gp
set terminal pngcairo size 1100,460 font "DejaVu Sans,11" background rgb "white"
set output out
set multiplot layout 1,2 title "Normal error against the true surface (ray cast), degrees: mean (solid) and 99th percentile (dashed)"
set logscale xy
set grid
set xlabel "triangles"
set ylabel "degrees"
set key bottom left
m1 = "flat"; m2 = "linear"; m3 = "exact"
c1 = "#a0a0a0"; c2 = "#c04020"; c3 = "#204080"
do for [sc in "teapot blob"] {
    set title sc
    plot for [m in "flat linear exact"] dir.'/err_'.sc.'_'.m.'.dat' u 1:2 w lp lw 2 pt 7 \
             lc rgb (m eq "flat" ? c1 : m eq "linear" ? c2 : c3) t (m eq "exact" ? "parametric" : m).", mean", \
         for [m in "flat linear exact"] dir.'/err_'.sc.'_'.m.'.dat' u 1:3 w lp lw 1.5 dt 2 pt 6 \
             lc rgb (m eq "flat" ? c1 : m eq "linear" ? c2 : c3) t (m eq "exact" ? "parametric" : m).", p99"
}
unset multiplot
