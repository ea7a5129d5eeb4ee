# Redraw with: gnuplot figures/audit/block_eulerian.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/audit/block_eulerian.png'
set datafile separator ','
set title "audit: eulerian kernel, stress-points, corrected gradients"
set xlabel 'time (s)'
set ylabel 'largest growth rate Im(omega) (1/s)'
set logscale y
set y2label 'volume fraction'
set y2range [0:1]
set y2tics
set ytics nomirror
set grid
set key outside bottom center horizontal
plot 'figures/audit/block_eulerian_history.csv' every ::1 using 1:($2 > 0 ? $2 : 1/0) with linespoints lw 2 pt 7 title 'largest growth rate', 'figures/audit/block_eulerian_history.csv' every ::1 using 1:3 axes x1y2 with lines lw 2 dt 2 title 'unstable fraction', 'figures/audit/block_eulerian_history.csv' every ::1 using 1:4 axes x1y2 with lines lw 2 title 'method-only unstable fraction'

