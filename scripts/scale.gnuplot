# Wall time and peak memory against boards from scripts/scale_run.sh's output (docs/performance.md,
# "Scale"): gnuplot -e "f='out/scale.txt'; out='docs/img/scale.png'" scripts/scale.gnuplot
set terminal pngcairo size 900,480 font ",11" noenhanced
set output out
set datafile commentschars "#b"
set logscale xy
set xlabel "boards (100,000 particles each, 20 steps)"
set ylabel "wall time (s)"
set y2label "peak memory (GB)"
set logscale y2
set ytics nomirror
set y2tics
set grid
set key top left
plot f using 1:3 with linespoints pt 7 lw 2 title "wall time", \
     f using 1:($4/1048576) axes x1y2 with linespoints pt 5 lw 2 title "peak memory"
