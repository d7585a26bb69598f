# The contact-check-unit study in the style of the paper's Fig. 9: time per column
# against particles per column, one curve per CCU count, the measured movement + interface line,
# and dashed the paper's Eq. 8 line. Written by `dem_explore --study ccu --out DIR`, which calls
#   gnuplot -e "csv='DIR/fig9.csv'; png='DIR/fig9.png'; svg='DIR/fig9.svg'; nccu=8" scripts/fig9.gnuplot
if (!exists("nccu")) nccu = 8
set datafile separator ","
set key top left box opaque font ",9"
set xlabel "particles per column (M)"
set ylabel "time per column (microseconds)"
set grid lc rgb "#dddddd"
set xrange [0:260]
set yrange [0:*]
set title "Contact check vs movement update + interface, per column (simulated)"
colours = "#9400d3 #009e73 #56b4e9 #e69f00 #c8b400 #0072b2 #d55e00 #cc79a7 #888888 #444444"
plotcmd = "plot"
do for [n=1:nccu] {
  plotcmd = plotcmd . sprintf(" csv using 1:(1e6*column(%d)) with linespoints pt 7 ps 0.5 lw 1.5 lc rgb '%s' title '%d CCU%s',", 4 + n, word(colours, (n - 1) % 10 + 1), n, (n > 1 ? "s" : ""))
}
plotcmd = plotcmd . " csv using 1:(1e6*column(3)) with linespoints pt 5 ps 0.7 lw 3 lc rgb 'black' title 'movement + interface (simulated)',"
plotcmd = plotcmd . " csv using 1:(1e6*column(4)) with lines dt 2 lw 2 lc rgb '#cc0000' title 'Eq. 8: 6M/7.5 MHz + (17M/2)/30 MHz'"
set terminal pngcairo size 900,600 font ",10"
set output png
eval plotcmd
set terminal svg size 900,600 dynamic font ",10"
set output svg
eval plotcmd
unset output
