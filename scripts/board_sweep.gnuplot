# Efficiency against board count from scripts/board_sweep.sh output files (docs/multiboard.md).
# gnuplot -e "a='sweep100k.txt'; b='sweep20k.txt'; out='docs/img/board-sweep.png'" scripts/board_sweep.gnuplot
# The dashed curves are the by-hand estimate of docs/multiboard.md: t1 / (t1 + e N t_edge) with
# t_edge = 105 x 34 B / 12 MB/s + 2 us, e = 1 edge transfer per board that cannot overlap
# (100,000 per board) or e = 2 (20,000 per board, one bank held all step); t1 from the 1-board run.
set terminal pngcairo size 900,560 font ",11" noenhanced
set output out
set logscale x 2
set xlabel "boards on one PCI bus (weak scaling: fixed load per board)"
set ylabel "efficiency  t(1 board) / t(N boards)"
set yrange [0:1.05]
set grid
set key bottom left
te = 105*34/12e6 + 2e-6
plot a every ::1 using 1:3 with points pt 7 ps 1.5 lc rgb "purple" title "simulated, 100,000 particles per board (2 SRAM banks)", \
     b every ::1 using 1:3 with points pt 5 ps 1.5 lc rgb "dark-green" title "simulated, 20,000 particles per board (1 SRAM bank)", \
     a every ::1 using 1:(0.0812098/(0.0812098 + 1*$1*te)) with lines dt 2 lw 2 lc rgb "purple" title "by hand, 100,000 per board", \
     b every ::1 using 1:(0.0163992/(0.0163992 + 2*$1*te)) with lines dt 2 lw 2 lc rgb "dark-green" title "by hand, 20,000 per board"
