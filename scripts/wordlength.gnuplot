# The word-length study (docs/results.md, "Word length"): left, the accuracy against the float
# reference per word length (solid: the largest relative difference of the bulk measures, averaged
# over three realisations; dashed: the mean position difference after the last step, in
# diameters); right, the FPGA cost from the resource model (slices and block RAMs against the
# XCV2000E's 19,200 and 160). Written by `dem_explore --study wordlength --out DIR`, which calls
#   gnuplot -e "csv='DIR/wordlength.csv'; png='DIR/wordlength.png'; svg='DIR/wordlength.svg'" scripts/wordlength.gnuplot
# Columns of wordlength.csv: 1 scenario, 2 stiffness, 3 bits, 12 mean_pos_diff_d, 22 slices,
# 23 brams, 34 bulk_max_rel_diff_pct.
set datafile separator ","
sel(s, k, col) = (strcol(1) eq s && strcol(2) eq k && strcol(10) eq "ok") ? column(col) : NaN
cost(col) = (strcol(1) eq "implosion" && strcol(2) eq "limit") ? column(col) : NaN
panels = "\
set multiplot layout 1,2; \
set key top right box opaque font ',8'; set grid lc rgb '#dddddd'; \
set xlabel 'fpga.word\\_bits'; set xrange [11.5:24.5]; set xtics 12,2,24; \
set logscale y; set ylabel 'bulk: largest relative difference (%)'; \
set logscale y2; set y2range [1e-3:1e2]; set y2label 'mean position difference (d)'; set y2tics; set ytics nomirror; \
set title 'Accuracy against the float reference'; \
plot 1 with lines lc rgb 'black' dt 3 title '1 %', \
  csv using 3:(sel('implosion','common',34)) skip 1 with linespoints pt 7 lw 2 lc rgb '#0072b2' title 'implosion, common kn', \
  csv using 3:(sel('implosion','limit',34)) skip 1 with linespoints pt 6 lw 1 lc rgb '#0072b2' title 'implosion, own limit', \
  csv using 3:(sel('deposit','common',34)) skip 1 with linespoints pt 5 lw 2 lc rgb '#d55e00' title 'deposit, common kn', \
  csv using 3:(sel('deposit','limit',34)) skip 1 with linespoints pt 4 lw 1 lc rgb '#d55e00' title 'deposit, own limit', \
  csv using 3:(sel('implosion','common',12)) skip 1 axes x1y2 with lines dt 2 lc rgb '#0072b2' title 'implosion: position (d)', \
  csv using 3:(sel('deposit','common',12)) skip 1 axes x1y2 with lines dt 2 lc rgb '#d55e00' title 'deposit: position (d)'; \
unset logscale y; unset logscale y2; set key top left; \
set ylabel 'slices'; set y2label 'block RAMs (4,096 bits)'; set yrange [0:*]; set y2range [0:*]; \
set title 'FPGA cost (resource model)'; \
plot csv using 3:(cost(22)) skip 1 with linespoints pt 7 lw 2 lc rgb '#009e73' title 'slices', \
  19200 with lines dt 2 lc rgb '#009e73' title 'XCV2000E slices', \
  csv using 3:(cost(23)) skip 1 axes x1y2 with linespoints pt 5 lw 2 lc rgb '#9400d3' title 'block RAMs', \
  160 axes x1y2 with lines dt 2 lc rgb '#9400d3' title 'XCV2000E block RAMs'; \
unset multiplot"
set terminal pngcairo size 1200,500 font ",10"
set output png
eval panels
set terminal svg size 1200,500 dynamic font ",10"
set output svg
eval panels
unset output
