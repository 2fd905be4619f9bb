# The length study's figures for docs/paper-comparison.md, from the tables in study-data/:
#   cd docs/figures && gnuplot study-length.gp
# study-length.png: the runs with the membrane step fix (18 Dec, filled symbols) beside those of
# 17 Dec (open symbols, before it); the same four measures as tutorials/studies/length's plot.
set terminal png size 1000,650 noenhanced
set output 'study-length.png'
set title 'Length study (study resolution): shrinkage, beta = 1.5; filled: 18 Dec (step fix), open: 17 Dec'
set xlabel 'finger length L [mm]'
set ylabel 'angle [deg]'
set y2label 'tip displacement [mm]'
set y2tics
set ytics nomirror
set key below
set grid
new = 'study-data/length-18Dec.dat'
old = 'study-data/length.dat'
plot new using 1:2 with linespoints lw 2 pt 7 lc 1 title 'phi_max, 18 Dec', \
     old using 1:2 with points pt 6 ps 1.5 lc 1 title 'phi_max, 17 Dec', \
     new using 1:5 with linespoints lw 2 pt 5 dt 2 lc 2 title 'total turning, 18 Dec', \
     old using 1:5 with points pt 4 ps 1.5 lc 2 title 'total turning, 17 Dec', \
     new using 1:($3*1000) axes x1y2 with linespoints lw 2 pt 9 lc 3 title 'delta_x, 18 Dec', \
     old using 1:($3*1000) axes x1y2 with points pt 8 ps 1.5 lc 3 title 'delta_x, 17 Dec', \
     new using 1:($4*1000) axes x1y2 with linespoints lw 2 pt 11 lc 4 title 'delta_z, 18 Dec', \
     old using 1:($4*1000) axes x1y2 with points pt 10 ps 1.5 lc 4 title 'delta_z, 17 Dec'

# study-length-slopeProfile.png: the slope theta(s/L) of each 18 Dec length whose axis profile
# was kept (study-data/length-slopeProfile-18Dec.dat, one block per length).
set output 'study-length-slopeProfile.png'
set title 'Slope along the axis (18 Dec, step fix): bending (steepest at the tip) or curling (past 180 deg)'
set xlabel 's / L (0: fixed end, 1: tip)'
set ylabel 'slope theta [deg]'
unset y2label
unset y2tics
set ytics mirror
profiles = 'study-data/length-slopeProfile-18Dec.dat'
stats profiles nooutput
plot for [b = 0:STATS_blocks - 1] profiles index b using 1:2 with lines lw 2 title columnheader(1)
