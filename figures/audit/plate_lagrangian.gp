# Redraw with: gnuplot figures/audit/plate_lagrangian.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/audit/plate_lagrangian.png'
set datafile separator ','
set title "audit: lagrangian kernel, stress-points, corrected gradients (states over its map)"
set xlabel 'lambda_1'
set ylabel 'lambda_2'
set size ratio -1
set autoscale fix
set palette defined (0 '#9ed39b', 1 '#cfe8a9', 2 '#f4f4f4', 3 '#b0b0b0')
set cbrange [-0.5:3.5]
set cbtics ('stable' 0, 'neutral' 1, 'unstable' 2, 'degenerate' 3)
set key outside bottom center horizontal
code(s) = s eq 'stable' ? 0 : s eq 'neutral' ? 1 : s eq 'unstable' ? 2 : 3
set xrange [0.937001915707:1.1510004787]
set yrange [0.937001915707:1.1510004787]
# time from blue (first frame) to red (last)
f(t) = (t - 0) / 0.00401199729097
colour(t) = int(255 * f(t)) * 65536 + int(255 * (1 - f(t)))
plot 'figures/audit/plate_lagrangian_map.csv' every ::1 using 1:2:(code(strcol(3))) with image notitle, \
     'figures/audit/plate_lagrangian_states.csv' every ::1 using 3:($7 == 0 ? $4 : 1/0):(colour($1)) with points pt 7 ps 0.8 lc rgb variable title 'run states (blue: early, red: late)', \
     'figures/audit/plate_lagrangian_states.csv' every ::1 using 3:($7 == 1 ? $4 : 1/0):(colour($1)) with points pt 2 ps 1.6 lw 2 lc rgb variable title 'method-only unstable'

