# Redraw with: gnuplot figures/nanoplate/fig10_l2_error.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/nanoplate/fig10_l2_error.png'
set datafile separator ','
set title "Figure 10: l2 error at strain 0.013, paper-size plate, 86940 atoms"
set xlabel 'particles N'
set ylabel 'l2 error (eq. 20)'
set logscale xy
set grid
set key top right
plot 'figures/nanoplate/fig10_points.csv' skip 1 using 1:2 with linespoints pt 7 ps 1.3 lw 2 lc rgb '#d95f02' title 'meshfree against MM, diffraction', '' skip 1 using 1:3 with linespoints pt 9 ps 1.3 lw 2 lc rgb '#7570b3' title 'meshfree against MM, visibility', 0.0349506 * x**(-0.132443) with lines dt 2 lc rgb '#333333' title sprintf('fit (diffraction): %.3g N^{%.3f}', 0.0349506, -0.132443)

