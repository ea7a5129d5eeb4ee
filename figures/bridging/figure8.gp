# Redraw with: gnuplot figures/bridging/figure8.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/bridging/figure8.png'
set datafile separator ','
set multiplot layout 2,1
set title "Figure 8(a): handshake, t = 100 tau"
set xlabel 'X (r0)'
set ylabel 'u (sigma)'
set grid
set key top left
set object 1 rect from 999, graph 0 to 1000, graph 1 fc rgb '#e0e0e0' fs solid 0.6 behind
plot 'figures/bridging/data/figure8_full_md.csv' every ::1 using 1:2 with lines lw 1 lc rgb '#888888' title 'full MD (2001 atoms)', 'figures/bridging/data/figure8_handshake.csv' every ::1 using 1:(strcol(3) eq 'atoms' ? $2 : 1/0) with lines lw 1.5 lc rgb '#d95f02' title 'coupled: atoms', 'figures/bridging/data/figure8_handshake.csv' every ::1 using 1:(strcol(3) eq 'continuum' ? $2 : 1/0) with linespoints pt 7 ps 0.5 lw 1.5 lc rgb '#1b9e77' title 'coupled: continuum'
unset object 1
set title "Figure 8(b): bridging domain, t = 100 tau"
set xlabel 'X (r0)'
set ylabel 'u (sigma)'
set grid
set key top left
set object 1 rect from 900, graph 0 to 1000, graph 1 fc rgb '#e0e0e0' fs solid 0.6 behind
plot 'figures/bridging/data/figure8_full_md.csv' every ::1 using 1:2 with lines lw 1 lc rgb '#888888' title 'full MD (2001 atoms)', 'figures/bridging/data/figure8_bridging.csv' every ::1 using 1:(strcol(3) eq 'atoms' ? $2 : 1/0) with lines lw 1.5 lc rgb '#d95f02' title 'coupled: atoms', 'figures/bridging/data/figure8_bridging.csv' every ::1 using 1:(strcol(3) eq 'continuum' ? $2 : 1/0) with linespoints pt 7 ps 0.5 lw 1.5 lc rgb '#1b9e77' title 'coupled: continuum'
unset object 1
unset multiplot

