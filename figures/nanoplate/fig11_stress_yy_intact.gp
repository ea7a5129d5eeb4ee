# Redraw with: gnuplot figures/nanoplate/fig11_stress_yy_intact.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/nanoplate/fig11_stress_yy_intact.png'
set datafile separator ','
set multiplot layout 1,2 title "Figure 11: sigma_{yy} (epsilon/sigma^2) at strain 0.013 (last step before MM's crack advances)\npaper-size plate, 86940 atoms"
set size ratio -1
set xlabel 'x (sigma)'
set ylabel 'y (sigma)'
set cbrange [-0.00987265:1.32702]
set palette rgbformulae 33,13,10
unset key
set title "MM: virial over 2 a discs"
plot 'figures/nanoplate/stress_yy_step13.csv' skip 1 using 1:2:3 with points pt 5 ps 1.42002 palette
set title "meshfree, 900 particles, diffraction"
plot 'figures/nanoplate/stress_yy_step13.csv' skip 1 using 1:2:4 with points pt 5 ps 1.42002 palette
unset multiplot

