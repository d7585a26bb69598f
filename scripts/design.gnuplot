# The design search (docs/results.md, "The best design that fits"): time per step (simulated, from
# each run's report) against slices (the resource model, sc_models/resources/resources.hpp) for every
# grid point that fits the part and ran, coloured by schedule and pair count; the Pareto front; the
# paper's design and the fastest point that fits marked. Written by
# `dem_explore --study design --out DIR [--part P]`, which calls
#   gnuplot -e "csv='DIR/design.csv'; pareto='DIR/design_pareto.csv'; png='DIR/design.png'; svg='DIR/design.svg'; part='P'; slices_max=N" scripts/design.gnuplot
# Columns of design.csv: 2 paper, 3 ccus, 8 schedule, 9 cc_pairs, 10 slices, 14 status,
# 15 time_per_step_s (plotted in us), 20 fastest.
set datafile separator ","
ok(k) = strcol(14) eq "ok" ? column(k) : NaN
kind(s, q, k) = (strcol(14) eq "ok" && strcol(8) eq s && strcol(9) eq q) ? column(k) : NaN
us(k) = 1e6 * column(k)
mark(c, k) = (strcol(14) eq "ok" && column(c) == 1) ? column(k) : NaN
panel = "\
set key outside right top box opaque font ',9'; set grid lc rgb '#dddddd'; set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05; \
set xlabel 'slices (resource model; the '.part.' has '.sprintf('%d', slices_max).')'; \
set ylabel 'time per step (us, simulated)'; set logscale y; set ytics (100, 200, 300, 500, 700, 1000, 2000, 3000, 5000, 7000, 10000, 20000, 30000, 50000, 70000, 100000, 200000, 300000, 500000, 700000, 1000000, 2000000, 5000000); set format y '%.0f'; set autoscale yfix; set autoscale xfix; \
set title 'Design search on the '.part.': time per step against slices'; \
plot csv using (kind('paper','ordered',10)):(1e6*kind('paper','ordered',15)) skip 1 with points pt 6 ps 0.8 lc rgb '#999999' title 'paper schedule, ordered pairs', \
  csv using (kind('paper','unordered',10)):(1e6*kind('paper','unordered',15)) skip 1 with points pt 4 ps 0.8 lc rgb '#56b4e9' title 'paper schedule, unordered pairs', \
  csv using (kind('dataflow','ordered',10)):(1e6*kind('dataflow','ordered',15)) skip 1 with points pt 8 ps 0.8 lc rgb '#e69f00' title 'dataflow, ordered pairs', \
  csv using (kind('dataflow','unordered',10)):(1e6*kind('dataflow','unordered',15)) skip 1 with points pt 10 ps 0.8 lc rgb '#009e73' title 'dataflow, unordered pairs', \
  pareto using 10:(us(15)) skip 1 with steps lw 2 lc rgb 'black' title 'Pareto front', \
  pareto using 10:(us(15)) skip 1 with points pt 7 ps 1.0 lc rgb 'black' notitle, \
  csv using (mark(2,10)):(1e6*mark(2,15)) skip 1 with points pt 3 ps 3 lw 2 lc rgb '#d55e00' title 'the paper''s design (4 CCUs, 30 / 7.5 MHz)', \
  csv using (mark(20,10)):(1e6*mark(20,15)) skip 1 with points pt 12 ps 3 lw 2 lc rgb '#cc79a7' title 'fastest that fits'"
set terminal pngcairo size 1100,550 font ",10"
set output png
eval panel
set terminal svg size 1100,550 dynamic font ",10"
set output svg
eval panel
unset output
