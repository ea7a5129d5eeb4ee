# Redraw with: gnuplot figures/bridging/spectrum.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/bridging/spectrum.png'
set datafile separator ','
set title "Reflection spectrum R(k) at the molecular-continuum coupling"
set xlabel 'k r0'
set ylabel 'reflected energy fraction R(k)'
set logscale y
set yrange [1e-6:2]
set format y '10^{%L}'
set grid
set key outside bottom center horizontal maxrows 4
set arrow 1 from 0.314159, graph 0 to 0.314159, graph 1 nohead dt 2 lw 2 lc rgb '#000000'
set label 1 'continuum cut-off k = pi/h' at 0.314159, graph 0.05 offset 0.5,0
plot 'figures/bridging/data/spectrum.csv' every ::1 using 1:(($2) > 0 ? $2 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#1b9e77' title 'bridging lumped, overlap 10 h', \
     'figures/bridging/data/spectrum.csv' every ::1 using 1:(($3) > 0 ? $3 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#d95f02' title 'bridging lumped, overlap 5 h', \
     'figures/bridging/data/spectrum.csv' every ::1 using 1:(($4) > 0 ? $4 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#7570b3' title 'bridging consistent, overlap 10 h', \
     'figures/bridging/data/spectrum.csv' every ::1 using 1:(($5) > 0 ? $5 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#e7298a' title 'bridging consistent, overlap 5 h', \
     'figures/bridging/data/spectrum.csv' every ::1 using 1:(($6) > 0 ? $6 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#66a61e' title 'handshake, graded', \
     'figures/bridging/data/spectrum.csv' every ::1 using 1:(($7) > 0 ? $7 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#a6761d' title 'handshake, h at once', \
     'figures/bridging/data/spectrum.csv' every ::1 using 1:(($8) > 0 ? $8 : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '#555555' title 'full MD (baseline)'

