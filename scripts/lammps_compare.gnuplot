# The float reference against LAMMPS, 2,000-disc implosion (docs/reference.md, "Against LAMMPS"):
# kinetic energy, contact count and the relative kinetic-energy difference against step.
# Written by scripts/lammps_compare.sh, which calls
#   gnuplot -e "csv='OUT/compare.csv'; png='OUT/reference_lammps.png'" scripts/lammps_compare.gnuplot
# Columns: step, ref_speed, ref_kinetic, ref_contacts, lmp_speed, lmp_kinetic, lmp_contacts,
#          jit_speed, jit_kinetic, jit_contacts
set datafile separator ","
set terminal pngcairo size 900,1000 font ",10"
set output png
set multiplot layout 3,1 title "Float reference (float32) against LAMMPS gran/hooke/history (double): 2,000-disc implosion, tests/configs/lammps.ini"
set grid lc rgb "#dddddd"
set key top right box opaque font ",9"
set lmargin 12
set xrange [0:*]
# The collapse (most contacts, least kinetic energy) and the rebound (the packing lets go).
set arrow 1 from 250, graph 0 to 250, graph 1 nohead dt 3 lc rgb "#888888"
set arrow 2 from 420, graph 0 to 420, graph 1 nohead dt 3 lc rgb "#888888"
set label 1 "collapse" at 245, graph 0.93 right font ",9" tc rgb "#555555"
set label 2 "rebound" at 425, graph 0.93 font ",9" tc rgb "#555555"

set ylabel "translational kinetic energy (J)"
plot csv using 1:3 with lines lw 2.5 lc rgb "#0072b2" title "float reference", \
     csv using 1:6 with lines lw 1.5 dt 2 lc rgb "#d55e00" title "LAMMPS"

set ylabel "contacts (pairs with overlap > 0)"
plot csv using 1:4 with lines lw 2.5 lc rgb "#0072b2" title "float reference", \
     csv using 1:7 with lines lw 1.5 dt 2 lc rgb "#d55e00" title "LAMMPS"

set ylabel "|relative difference of kinetic energy|"
set xlabel "step (dt = 0.0078125 s)"
set logscale y
set format y "10^{%L}"
set yrange [1e-9:1]
set key bottom right
rel(a, b) = (a > b ? a - b : b - a) / b
plot csv using 1:(rel($3, $6)) with lines lw 2 lc rgb "#0072b2" title "float reference vs LAMMPS", \
     csv using 1:(rel($9, $6)) with lines lw 1.5 lc rgb "#009e73" title "LAMMPS vs LAMMPS with initial positions jittered by 1e-7 m"
unset multiplot
unset output
