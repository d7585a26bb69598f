#!/usr/bin/env bash
# The paper's 34-byte SRAM record (fpga.record_layout = paper, direction-sector slots) against the
# full record with the first free slot (fpga.record_layout = full, fpga.slot_policy = first), each
# beside the 32-bit float reference (the debugger, section 4.3.10): docs/physics.md, "The 34-byte
# record against the full one".
#   scripts/record_physics.sh BUILD_DIR OUT_DIR [STEPS]
# Cases: the section-5 implosion (configs/benchmark.ini), the dense random packing
# (tests/configs/dense.ini) and the LAMMPS referee case (tests/configs/lammps.ini). Writes
# OUT_DIR/<case>_<layout>.csv (the debugger's rows), OUT_DIR/summary.csv (one row per case and
# layout: departures from the reference averaged over the steps, contacts, shear histories per
# step) and OUT_DIR/record_physics.png (mean speed and kinetic energy over time).
set -euo pipefail
BUILD=${1:?build dir}; OUT=${2:?output dir}; STEPS=${3:-1000}
SRC=$(cd "$(dirname "$0")/.." && pwd)
P="$BUILD/platform/dem_platform"
mkdir -p "$OUT"
echo "case,layout,steps,particles,mean_speed_rel_diff,kinetic_energy_rel_diff,contacts_rel_diff,mean_position_diff_d_end,contacts_hw_end,contacts_sw_end,true_contacts_refused_per_step,histories_dropped_per_step,histories_orphaned_per_step" > "$OUT/summary.csv"
for case in implosion:configs/benchmark.ini dense:tests/configs/dense.ini lammps:tests/configs/lammps.ini; do
  name=${case%%:*}; cfg=$SRC/${case#*:}
  for layout in paper full; do
    extra=(); [ $layout = full ] && extra=(--set fpga.record_layout=full --set fpga.slot_policy=first)
    "$P" --config "$cfg" --set run.steps="$STEPS" --no-software -q "${extra[@]}" \
      --debugger "$OUT/${name}_$layout.csv" --report "$OUT/${name}_$layout.json" >/dev/null
    num() { sed -n "s/^ *\"$1\": \([0-9.e+-]*\).*/\1/p" "$OUT/${name}_$layout.json" | head -1; }
    awk -F, -v c="$name" -v l="$layout" -v s="$STEPS" -v r="$(num slot_overflows_touching)" \
        -v dr="$(num sector_histories_dropped)" -v orph="$(num sector_histories_orphaned)" '
      function rel(a, b) { d = (a - b) / b; return d < 0 ? -d : d }
      NR > 1 { n++; sv += rel($6, $7); se += rel($10, $11); sc += rel($16, $17); p = $2; ch = $16; cs = $17; np = $8 }
      END { printf "%s,%s,%d,%d,%.4f,%.4f,%.4f,%.4f,%d,%d,%.3f,%s,%s\n", c, l, s, np, sv / n, se / n, sc / n, p, ch, cs,
                   r / s, dr == "" ? "" : sprintf("%.3f", dr / s), orph == "" ? "" : sprintf("%.3f", orph / s) }' \
      "$OUT/${name}_$layout.csv" >> "$OUT/summary.csv"
  done
done
column -s, -t "$OUT/summary.csv"
if command -v gnuplot >/dev/null; then
  {
    echo 'set terminal pngcairo size 1500,800 font "DejaVu Sans,10"'
    echo "set output '$OUT/record_physics.png'"
    echo 'set datafile separator ","'
    echo 'set key bottom left'
    echo 'set multiplot layout 2,3 title "16-bit datapath with the paper record (34 B, sector slots) and the full record (first free slot), against the float reference"'
    for col in "6:7:mean speed (m/s)" "10:11:kinetic energy (J)"; do
      hw=${col%%:*}; rest=${col#*:}; sw=${rest%%:*}; what=${rest#*:}
      for c in implosion dense lammps; do
        echo "set title '$c: $what'; set xlabel 'step'"
        echo "plot '$OUT/${c}_paper.csv' u 1:$hw w l lw 2 t '16-bit, paper record', '$OUT/${c}_full.csv' u 1:$hw w l t '16-bit, full record', '$OUT/${c}_paper.csv' u 1:$sw w l dt 2 lc rgb 'black' t 'float reference'"
      done
    done
    echo 'unset multiplot'
  } | gnuplot
fi
