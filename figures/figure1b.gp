# Redraw with: gnuplot figures/figure1b.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/figure1b.png'
set datafile separator ','
set title "Figure 1(b): eulerian kernel with stress points (centre, quartic, R0/h = 2)"
set xlabel 'lambda_1'
set ylabel 'lambda_2'
set size ratio -1
set autoscale fix
set palette defined (0 '#9ed39b', 1 '#cfe8a9', 2 '#f4f4f4', 3 '#b0b0b0')
set cbrange [-0.5:3.5]
set cbtics ('stable' 0, 'neutral' 1, 'unstable' 2, 'degenerate' 3)
set key outside bottom center horizontal
code(s) = s eq 'stable' ? 0 : s eq 'neutral' ? 1 : s eq 'unstable' ? 2 : 3
plot 'figures/data/figure1_eulerian.csv' every ::1 using 1:2:(code(strcol(3))) with image notitle, \
     'figures/data/figure1_eulerian_boundary.csv' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 3 lc rgb '#1b5e20' title 'method boundary', \
     'figures/data/figure1_exact_201_boundary.csv' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2 dt 2 lc rgb '#000000' title 'exact (material) boundary'

