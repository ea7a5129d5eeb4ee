# Redraw with: gnuplot figures/nanoscale/three_domains.gp
set terminal pngcairo size 900,800 font 'Sans,12'
set output 'figures/nanoscale/three_domains.png'
set datafile separator ','
set title "LJ triangular lattice (bond along x): stable domains; background = phonons"
set xlabel 'lambda_1'
set ylabel 'lambda_2'
set size ratio -1
set autoscale fix
set palette defined (0 '#9ed39b', 1 '#cfe8a9', 2 '#f4f4f4', 3 '#b0b0b0')
set cbrange [-0.5:3.5]
set cbtics ('stable' 0, 'neutral' 1, 'unstable' 2, 'degenerate' 3)
set key outside bottom center vertical maxrows 3
code(s) = s eq 'stable' ? 0 : s eq 'neutral' ? 1 : s eq 'unstable' ? 2 : 3
plot 'figures/nanoscale/data/phonons.csv' every ::1 using 1:2:(code(strcol(3))) with image notitle, \
     'figures/nanoscale/data/phonons_boundary.csv' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2.5 dt 1 lc rgb '#000000' title '(a) lattice phonons', \
     'figures/nanoscale/data/cauchy_born_boundary.csv' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2.5 dt 2 lc rgb '#6a3d9a' title '(b) Cauchy-Born ellipticity', \
     'figures/nanoscale/data/meshfree_lagrangian_boundary.csv' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2.5 dt 4 lc rgb '#1f78b4' title '(c) meshfree, lagrangian kernel', \
     'figures/nanoscale/data/meshfree_eulerian_boundary.csv' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2.5 dt 4 lc rgb '#e31a1c' title '(c) meshfree, eulerian kernel'

