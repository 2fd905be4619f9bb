# The length study at full resolution beside study resolution: cd docs/figures && gnuplot study-length-full.gp
# Two panels: the coupled angles on their own scale (the bender's reach 283 deg and would flatten
# them), then the bender and the tip displacement.
set terminal png size 1300,600 noenhanced
set output 'study-length-full.png'
set multiplot layout 1,2 title 'Length study, reading A: full resolution (2 mm elements) beside study resolution (4 mm)'
set xlabel 'finger length L [mm]'
set key below
set grid
set bmargin 8
set xrange [0:470]   # the 448 mm points clear of the border
set title 'the tip angle'
set ylabel 'angle [deg]'
set yrange [0:*]
plot 'study-data/length-full.dat' using 1:5 with linespoints lw 2 pt 7 lc rgb '#9400d3' title 'phi_board, full resolution', \
     'study-data/length.dat' using 1:2 with linespoints lw 1 pt 5 dt 2 lc rgb '#009e73' title 'phi_max, study resolution (earlier settings)'
set title 'the bender beside it, and the tip displacement'
set yrange [0:*]
set ylabel 'angle [deg]'
set y2label 'tip displacement -delta_x [mm]'
set y2tics
set y2range [0:*]
set ytics nomirror
plot 'study-data/length-full.dat' using 1:10 with linespoints lw 1 pt 9 dt 3 lc rgb '#e69f00' title 'bender (Eqs. 1-5) from the run''s J1, J2', \
     'study-data/length-full.dat' using 1:5 with linespoints lw 2 pt 7 lc rgb '#9400d3' title 'phi_board, full resolution', \
     'study-data/length-full.dat' using 1:(-$8) axes x1y2 with linespoints pt 11 lc rgb '#56b4e9' title '-delta_x, full resolution'
unset multiplot
