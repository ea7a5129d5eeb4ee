# Redraw with: gnuplot figures/taylor_bar/history_fine_quarter.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/taylor_bar/history_fine_quarter.png'
set datafile separator ','
set multiplot layout 2,1 title "Taylor bar, fine quarter model"
set key outside right
set grid
set xlabel 't (us)'
set ylabel 'mm'
plot 'figures/taylor_bar/runs/fine_quarter/time_series.csv' skip 1 using ($2*1e6):($7*1e3) with lines lw 2 title 'length', '' skip 1 using ($2*1e6):($8*1e3) with lines lw 2 title 'impact-face radius', 21.47 with lines dt 2 title 'DYNA3D length', 7.03 with lines dt 3 title 'DYNA3D radius'
set ylabel 'J (full bar)'
plot 'figures/taylor_bar/runs/fine_quarter/time_series.csv' skip 1 using ($2*1e6):($3*4.000000) with lines lw 2 title 'kinetic', '' skip 1 using ($2*1e6):($11*4.000000) with lines lw 2 title 'elastic', '' skip 1 using ($2*1e6):($12*4.000000) with lines lw 2 title 'plastic work', '' skip 1 using ($2*1e6):($13*4.000000) with lines title 'wall', '' skip 1 using ($2*1e6):(($3+$4)*4.000000) with lines dt 2 lw 2 title 'total'
unset multiplot
