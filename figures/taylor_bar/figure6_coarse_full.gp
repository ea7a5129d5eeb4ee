# Redraw with: gnuplot figures/taylor_bar/figure6_coarse_full.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/taylor_bar/figure6_coarse_full.png'
set datafile separator ','
set multiplot layout 1,3 title 'Equivalent plastic strain on the mid-section'
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'z (mm)'
set xrange [-9:9]
set yrange [0:33]
set cbrange [0:3]
set palette rgbformulae 33,13,10
unset key
set title 't = 15 us'
plot 'figures/taylor_bar/runs/coarse_full/mid_section_015us.csv' skip 2 using ($3*1e3):($4*1e3):5 with points pt 7 ps 0.5 palette
set title 't = 30 us'
plot 'figures/taylor_bar/runs/coarse_full/mid_section_030us.csv' skip 2 using ($3*1e3):($4*1e3):5 with points pt 7 ps 0.5 palette
set title 't = 60 us'
plot 'figures/taylor_bar/runs/coarse_full/mid_section_060us.csv' skip 2 using ($3*1e3):($4*1e3):5 with points pt 7 ps 0.5 palette
unset multiplot
