# Redraw with: gnuplot figures/bridging/energy.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/bridging/energy.png'
set datafile separator ','
set multiplot layout 3,1
set title "full MD chain (2001 atoms)"
set xlabel 't (tau)'
set ylabel 'E / E0'
set grid
set key outside right
set yrange [-0.05:1.1]
plot 'figures/bridging/data/energy_full_md.csv' every ::1 using 1:2 with lines lw 2 lc rgb '#d95f02' title 'molecular region', 'figures/bridging/data/energy_full_md.csv' every ::1 using 1:3 with lines lw 2 lc rgb '#7570b3' title 'overlap / band', 'figures/bridging/data/energy_full_md.csv' every ::1 using 1:4 with lines lw 2 lc rgb '#1b9e77' title 'continuum', 'figures/bridging/data/energy_full_md.csv' every ::1 using 1:(1-$5) with lines lw 2 dt 2 lc rgb '#000000' title 'absorbed'
set title "handshake"
set xlabel 't (tau)'
set ylabel 'E / E0'
set grid
set key outside right
set yrange [-0.05:1.1]
plot 'figures/bridging/data/energy_handshake.csv' every ::1 using 1:2 with lines lw 2 lc rgb '#d95f02' title 'molecular region', 'figures/bridging/data/energy_handshake.csv' every ::1 using 1:3 with lines lw 2 lc rgb '#7570b3' title 'overlap / band', 'figures/bridging/data/energy_handshake.csv' every ::1 using 1:4 with lines lw 2 lc rgb '#1b9e77' title 'continuum', 'figures/bridging/data/energy_handshake.csv' every ::1 using 1:(1-$5) with lines lw 2 dt 2 lc rgb '#000000' title 'absorbed'
set title "bridging domain (lumped multipliers)"
set xlabel 't (tau)'
set ylabel 'E / E0'
set grid
set key outside right
set yrange [-0.05:1.1]
plot 'figures/bridging/data/energy_bridging.csv' every ::1 using 1:2 with lines lw 2 lc rgb '#d95f02' title 'molecular region', 'figures/bridging/data/energy_bridging.csv' every ::1 using 1:3 with lines lw 2 lc rgb '#7570b3' title 'overlap / band', 'figures/bridging/data/energy_bridging.csv' every ::1 using 1:4 with lines lw 2 lc rgb '#1b9e77' title 'continuum', 'figures/bridging/data/energy_bridging.csv' every ::1 using 1:(1-$5) with lines lw 2 dt 2 lc rgb '#000000' title 'absorbed'
unset multiplot

