# Redraw with: gnuplot figures/pareto_boundary.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/pareto_boundary.png'
set datafile separator ','
set title "stable-domain boundary: error against CPU time"
set xlabel 'CPU time (s)'
set ylabel 'mean boundary distance (lambda)'
set logscale xy
set grid
set key outside bottom center horizontal
plot 'figures/data/pareto_boundary.csv' every ::1 using 6:(strcol(1) eq 'lagrangian' ? $7 : 1/0) with points pt 7 ps 0.8 lc rgb '#1b9e77' title 'lagrangian', 'figures/data/pareto_boundary_front.csv' every ::1 using 6:(strcol(1) eq 'lagrangian' ? $7 : 1/0) with lines lw 2 lc rgb '#1b9e77' title 'lagrangian Pareto front', \
     'figures/data/pareto_boundary.csv' every ::1 using 6:(strcol(1) eq 'eulerian' ? $7 : 1/0) with points pt 7 ps 0.8 lc rgb '#d95f02' title 'eulerian', 'figures/data/pareto_boundary_front.csv' every ::1 using 6:(strcol(1) eq 'eulerian' ? $7 : 1/0) with lines lw 2 lc rgb '#d95f02' title 'eulerian Pareto front'

