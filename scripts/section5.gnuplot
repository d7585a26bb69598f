# The section-5 reproduction in the style of the paper's Fig. 10: run time (log scale, left) and
# speedup (right) against particle count. Written by `dem_explore --reproduce section5 --out DIR`,
# which calls
#   gnuplot -e "csv='DIR/table.csv'; png='DIR/section5.png'; svg='DIR/section5.svg'; steps=1000" scripts/section5.gnuplot
# table.csv columns: 1 particles, 3 software_s, 4 hw1_s, 5 compute1_s, 6 speedup1, 8 hw2_s, 10 speedup2.
if (!exists("steps")) steps = 1000
set datafile separator ","
set key outside bottom center horizontal maxrows 2 font ",9"
set xlabel "particles"
set ylabel sprintf("run time for %d steps (s, log scale)", steps)
set y2label "speedup"
set logscale y
set format x "%.0f"
set ytics nomirror
set y2tics
set y2range [0:*]
set grid lc rgb "#dddddd"
set title sprintf("Section-5 benchmark, %d steps: host cost model vs simulated platform", steps)
plotcmd = "plot csv using 1:3 skip 1 axes x1y1 with linespoints pt 7 lw 2 lc rgb '#d55e00' title 'software (host cost model)',"
plotcmd = plotcmd . " csv using 1:4 skip 1 axes x1y1 with linespoints pt 5 lw 2 lc rgb '#0072b2' title 'hardware, 1 board',"
plotcmd = plotcmd . " csv using 1:8 skip 1 axes x1y1 with linespoints pt 9 lw 2 lc rgb '#009e73' title 'hardware, 2 boards',"
plotcmd = plotcmd . " csv using 1:6 skip 1 axes x1y2 with linespoints pt 4 lw 2 dt 2 lc rgb '#0072b2' title 'speedup 1 board vs software (right)',"
plotcmd = plotcmd . " csv using 1:($3/$8) skip 1 axes x1y2 with linespoints pt 8 lw 2 dt 2 lc rgb '#009e73' title 'speedup 2 boards vs software (right)'"
set terminal pngcairo size 900,650 font ",10"
set output png
eval plotcmd
set terminal svg size 900,650 dynamic font ",10"
set output svg
eval plotcmd
unset output
