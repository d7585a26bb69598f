# The paper's 34-byte SRAM record against the full one, beside the 32-bit float reference on the
# LAMMPS referee case (tests/configs/lammps.ini, 400 steps; the reference itself against LAMMPS is
# tests/cli/test_lammps_reference.sh): the 16-bit model's departure from the reference with the
# default record (direction-sector slots) is no larger than with the full record and the first
# free slot, within 5 %, in the mean speed, the kinetic energy and the contact count (relative
# differences averaged over the steps) and in the mean position difference at the end
# (docs/physics.md, "The 34-byte record against the full one": 0.136 / 0.140, 0.178 / 0.197,
# 0.084 / 0.090, 0.157 / 0.189 d).
source "$(dirname "$0")/lib.sh"
CFG="$SRC/tests/configs/lammps.ini"
"$PLATFORM" --config "$CFG" --set run.steps=400 --no-software -q --debugger "$WORK/paper.csv" \
  --report "$WORK/paper.json" >/dev/null
"$PLATFORM" --config "$CFG" --set run.steps=400 --no-software -q --debugger "$WORK/full.csv" \
  --set fpga.record_layout=full --set fpga.slot_policy=first --report "$WORK/full.json" >/dev/null
[ "$(json_num "$WORK/paper.json" sram_record_bytes)" = 34 ] || fail "the default record is not 34 bytes"
departure() {  # mean |relative difference| of mean speed, kinetic energy, contacts; final mean position difference
  awk -F, 'function rel(a, b) { d = (a - b) / b; return d < 0 ? -d : d }
    NR > 1 { n++; v += rel($6, $7); e += rel($10, $11); c += rel($16, $17); p = $2 }
    END { printf "%.6f %.6f %.6f %.6f\n", v / n, e / n, c / n, p }' "$1"
}
read -r pv pe pc pp <<<"$(departure "$WORK/paper.csv")"
read -r fv fe fc fp <<<"$(departure "$WORK/full.csv")"
awk -v a="$pv $pe $pc $pp" -v b="$fv $fe $fc $fp" 'BEGIN {
  split(a, p, " "); split(b, f, " "); split("mean speed,kinetic energy,contacts,mean position", name, ",")
  for (i = 1; i <= 4; i++) {
    if (!(p[i] > 0 && f[i] > 0)) { print name[i] ": no departure measured (" p[i] ", " f[i] ")"; bad = 1 }
    if (p[i] > 1.05 * f[i]) { print name[i] ": paper record " p[i] " > 1.05 x full record " f[i]; bad = 1 }
  }
  exit bad }' || fail "the paper record departs further from the float reference than the full record"
pass "departure from the float reference, paper / full record: mean speed $pv / $fv, kinetic energy $pe / $fe, contacts $pc / $fc, mean position $pp / $fp d"
# The comparison can tell: the movement update rounding its position increments down
# (fpga.movement_rounding = floor, a drift) departs further in position.
"$PLATFORM" --config "$CFG" --set run.steps=400 --no-software -q --debugger "$WORK/floor.csv" \
  --set fpga.movement_rounding=floor >/dev/null
read -r wv we wc wp <<<"$(departure "$WORK/floor.csv")"
awk -v a="$wp" -v b="$pp" 'BEGIN { exit !(a > 1.05 * b) }' ||
  fail "rounding down departs no further than the default (mean position $wp against $pp d)"
pass "rounding position increments down departs further (mean position $wp d)"
