# Redraw with: gnuplot figures/taylor_bar/speed_accuracy.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/taylor_bar/speed_accuracy.png'
set datafile separator ','
set termoption noenhanced
set logscale xy
set grid
set key top right
set title 'Taylor bar: error against DYNA3D (21.47 mm, 7.03 mm) and CPU time'
set xlabel 'wall time of the run (s, 2 cores)'
set ylabel '|error| (%)'
ok(c) = (strcol(2) eq 'finished') ? c : NaN
plot 'figures/taylor_bar/speed_accuracy.csv' skip 1 using (ok($6)):(abs($8)*100) with points pt 7 ps 1.5 title 'final length', '' skip 1 using (ok($6)):(abs($9)*100) with points pt 5 ps 1.5 title 'impact-face radius', '' skip 1 using (ok($6)):(abs($9)*100):1 with labels offset char 0,1 font ',9' notitle, 1.5 with lines dt 2 title 'length band 1.5 %', 3 with lines dt 3 title 'radius band 3 %'
