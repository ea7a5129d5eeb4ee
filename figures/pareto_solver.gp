# Redraw with: gnuplot figures/pareto_solver.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/pareto_solver.png'
set datafile separator ','
set title "solver: wave-speed error against CPU time"
set xlabel 'CPU time (s)'
set ylabel 'relative wave-speed error'
set logscale xy
set grid
set key outside bottom center horizontal
plot 'figures/data/pareto_solver.csv' every ::1 using 5:(strcol(1) eq 'nodal' ? $7 : 1/0) with points pt 7 ps 0.8 lc rgb '#1b9e77' title 'nodal', 'figures/data/pareto_solver_front.csv' every ::1 using 5:(strcol(1) eq 'nodal' ? $7 : 1/0) with lines lw 2 lc rgb '#1b9e77' title 'nodal Pareto front', \
     'figures/data/pareto_solver.csv' every ::1 using 5:(strcol(1) eq 'stress-points' ? $7 : 1/0) with points pt 7 ps 0.8 lc rgb '#d95f02' title 'stress-points', 'figures/data/pareto_solver_front.csv' every ::1 using 5:(strcol(1) eq 'stress-points' ? $7 : 1/0) with lines lw 2 lc rgb '#d95f02' title 'stress-points Pareto front'

