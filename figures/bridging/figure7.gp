# Redraw with: gnuplot figures/bridging/figure7.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/bridging/figure7.png'
set datafile separator ','
set title "Figure 7: initial wave, Gaussian s = 50 r0 with a 6.25 r0 modulation (b = 0.05)"
set xlabel 'X (r0)'
set ylabel 'u (sigma)'
set grid
set key top right
plot 'figures/bridging/data/figure7.csv' every ::1 using 1:2 with lines lw 1.5 lc rgb '#1b5e20' title 'atoms, t = 0'

