#!/usr/bin/env bash
# The float reference against LAMMPS over a long run (docs/reference.md, "Against LAMMPS"), on
# tests/configs/lammps.ini for STEPS steps, measured every EVERY steps:
#   - the float reference (dem_reference --measures) and LAMMPS on the deck dem_reference writes,
#     from the same initial state, joined into OUT/compare.csv with a third run, LAMMPS started
#     from positions jittered by up to 1e-7 m per axis (about one float ulp of a column-local x);
#   - the step at which each pair first parts by more than 1e-3 in kinetic energy;
#   - an ensemble: NSEEDS (16) starts jittered by up to ENSEMBLE_JITTER m (1e-4), each run by
#     both codes from the same jittered state; the mean and standard deviation of kinetic energy
#     and contacts of each code at a few steps, and the difference of the means in standard errors
#     (sqrt((sd_ref^2 + sd_lammps^2) / NSEEDS)) (OUT/ensemble.txt);
#   - the figure OUT/reference_lammps.png (scripts/lammps_compare.gnuplot).
# Usage: scripts/lammps_compare.sh BUILD_DIR OUT_DIR [STEPS [EVERY [NSEEDS [ENSEMBLE_JITTER]]]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:?build dir}" && pwd)
mkdir -p "${2:?out dir}"
out=$(cd "$2" && pwd)
steps=${3:-3000}
every=${4:-10}
nseeds=${5:-16}
ejit=${6:-1e-4}
command -v lmp >/dev/null || { echo "lmp (Debian package lammps) not found" >&2; exit 1; }
ref="$build/platform/dem_reference"
cfg="$here/../tests/configs/lammps.ini"
cd "$out"
# run NAME [dem_reference options]: NAME.csv (reference) and NAME.txt (LAMMPS)
run() {
  local name=$1
  shift
  "$ref" --config "$cfg" --steps "$steps" --every "$every" --measures "$name.csv" \
    --lammps-data "$name.data" --lammps-in "$name.lammps" --lammps-out "$name.txt" "$@" >/dev/null
  lmp -in "$name.lammps" -log "$name.log" -screen none
}
run base
run tiny --jitter 1e-7 --jitter-seed 1
{
  echo "step,ref_speed,ref_kinetic,ref_contacts,lmp_speed,lmp_kinetic,lmp_contacts,jit_speed,jit_kinetic,jit_contacts"
  paste -d' ' <(tail -n +2 base.csv | tr , ' ') <(tail -n +2 base.txt) <(tail -n +2 tiny.txt) |
    awk '$1 != $5 || $1 != $9 {print "step mismatch: " $0 > "/dev/stderr"; exit 1}
         {print $1 "," $2 "," $3 "," $4 "," $6 "," $7 "," $8 "," $10 "," $11 "," $12}'
} >compare.csv
awk -F, 'function rel(a, b) { return (a > b ? a - b : b - a) / b }
  NR > 1 && !r && rel($3, $6) > 1e-3 { r = $1 }
  NR > 1 && !j && rel($9, $6) > 1e-3 { j = $1 }
  END { printf "kinetic energy parts by more than 1e-3: reference vs LAMMPS at step %s, LAMMPS vs LAMMPS jittered 1e-7 m at step %s\n", r ? r : "never", j ? j : "never" }' compare.csv
for s in $(seq 1 "$nseeds"); do run "ens$s" --jitter "$ejit" --jitter-seed "$s"; done
{
  printf "%s starts jittered by up to %s m, each run by both codes: mean +- standard deviation\n" "$nseeds" "$ejit"
  printf "%6s  %-24s %-24s %-9s %-18s %-18s %-9s\n" step "reference kinetic (J)" "LAMMPS kinetic (J)" "diff/SE" "reference contacts" "LAMMPS contacts" "diff/SE"
  for t in 250 500 750 1000 1500 2000 2500 3000; do
    [ "$t" -le "$steps" ] || continue
    for s in $(seq 1 "$nseeds"); do
      awk -F, -v t="$t" '$1 == t {print "r", $3, $4}' "ens$s.csv"
      awk -v t="$t" '$1 == t {print "l", $3, $4}' "ens$s.txt"
    done | awk -v t="$t" '
      { n[$1]++; e[$1] += $2; ee[$1] += $2 * $2; c[$1] += $3; cc[$1] += $3 * $3 }
      function sd(s, ss, k) { v = (ss - s * s / k) / (k - 1); return v > 0 ? sqrt(v) : 0 }
      END {
        mr = e["r"] / n["r"]; ml = e["l"] / n["l"]; sr = sd(e["r"], ee["r"], n["r"]); sl = sd(e["l"], ee["l"], n["l"])
        cr = c["r"] / n["r"]; cl = c["l"] / n["l"]; tr = sd(c["r"], cc["r"], n["r"]); tl = sd(c["l"], cc["l"], n["l"])
        se = sqrt((sr * sr + sl * sl) / n["r"]); sc = sqrt((tr * tr + tl * tl) / n["r"])
        ze = (se > 0) ? (mr - ml) / se : 0; zc = (sc > 0) ? (cr - cl) / sc : 0
        printf "%6d  %9.3f +- %-10.3f %9.3f +- %-10.3f %+-9.1f %7.1f +- %-7.1f %7.1f +- %-7.1f %+-9.1f\n", t,
          mr, sr, ml, sl, ze, cr, tr, cl, tl, zc }'
  done
} | tee ensemble.txt
gnuplot -e "csv='$out/compare.csv'; png='$out/reference_lammps.png'" "$here/lammps_compare.gnuplot"
echo "wrote $out/compare.csv, $out/ensemble.txt and $out/reference_lammps.png"
