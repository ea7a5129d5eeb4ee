# Redraw with: gnuplot figures/nanoplate/quick/fig9_energy.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/nanoplate/quick/fig9_energy.png'
set datafile separator ','
set title "Figure 9: strain energy, quick plate 90 x 108 = 9720 atoms, not the paper's size"
set xlabel 'applied displacement (sigma)'
set ylabel 'strain energy (epsilon)'
set grid
set key top left
plot 'figures/nanoplate/quick/energy.csv' skip 1 using 2:4 with linespoints pt 7 ps 1.2 lw 2 lc rgb '#1b5e20' title 'molecular mechanics (LAMMPS)', '' skip 1 using 2:5 with linespoints pt 4 lw 1.5 dt 1 lc rgb '#d95f02' title 'meshfree, 400 particles, diffraction', '' skip 1 using 2:6 with linespoints pt 6 lw 1.5 dt 1 lc rgb '#7570b3' title 'meshfree, 900 particles, diffraction', '' skip 1 using 2:9 with linespoints pt 4 lw 1.5 dt 2 lc rgb '#d95f02' title 'meshfree, 400 particles, visibility', '' skip 1 using 2:10 with linespoints pt 6 lw 1.5 dt 2 lc rgb '#7570b3' title 'meshfree, 900 particles, visibility'

