# Redraw with: gnuplot figures/advice/advice.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/advice/advice.png'
set datafile separator ','
set title "advice: paper over lambda1 0.5:3:41 x lambda2 0.5:3:41"
set xlabel 'cost per particle-step (s)'
set ylabel 'stable coverage of the range'
set logscale x
set format x '10^{%T}'
set yrange [-0.05:1.05]
set grid
set key outside bottom center horizontal
plot 'figures/advice/advice.csv' every ::1 using 14:(strcol(3) eq 'lagrangian' && $16 == 0 ? $9 : 1/0) with points pt 7 ps 0.9 lc rgb '#1b9e77' title 'Lagrangian', \
     'figures/advice/advice.csv' every ::1 using 14:(strcol(3) eq 'lagrangian' && $16 == 1 ? $9 : 1/0) with points pt 6 ps 0.9 lc rgb '#1b9e77' title 'Lagrangian, spurious soft modes', \
     'figures/advice/advice.csv' every ::1 using 14:(strcol(3) eq 'eulerian' && $16 == 0 ? $9 : 1/0) with points pt 5 ps 0.8 lc rgb '#d95f02' title 'Eulerian', \
     'figures/advice/advice.csv' every ::1 using 14:(strcol(3) eq 'eulerian' && $16 == 1 ? $9 : 1/0) with points pt 4 ps 0.8 lc rgb '#d95f02' title 'Eulerian, spurious soft modes', \
     'figures/advice/advice_front.csv' every ::1 using 1:2 with steps lw 2 lc rgb '#444444' title 'Pareto front', \
     '-' using 1:2 with points pt 6 ps 3 lw 3 lc rgb '#7570b3' title 'recommended'
3.45484375e-07,1
e

