# The length study at full resolution beside study resolution: cd docs/figures && gnuplot study-length-full.gp
set terminal png size 900,600 noenhanced
set output 'study-length-full.png'
set title 'Length study, reading A: full resolution (2 mm elements) beside study resolution (4 mm)'
set xlabel 'finger length L [mm]'
set ylabel 'angle [deg]'
set y2label 'tip displacement -delta_x [mm]'
set y2tics
set ytics nomirror
set key below
set grid
set xrange [0:470]   # the 448 mm points clear of the border
plot 'study-data/length-full.dat' using 1:5 with linespoints lw 2 pt 7 title 'phi_board, full resolution', \
     'study-data/length.dat' using 1:2 with linespoints lw 1 pt 5 dt 2 title 'phi_max, study resolution (earlier settings)', \
     'study-data/length-full.dat' using 1:10 with linespoints lw 1 pt 9 dt 3 title 'bender (Eqs. 1-5) from the run''s J1, J2', \
     'study-data/length-full.dat' using 1:(-$8) axes x1y2 with linespoints pt 11 title '-delta_x, full resolution'
