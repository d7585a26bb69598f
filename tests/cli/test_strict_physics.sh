# --strict fails on what changes the physics only, and the summary names each such failure in a
# `warning:` line (docs/robustness.md, "Failures counted in the report"):
# - candidates refused beyond the six slots that do not touch are harmless: --strict passes;
# - true contacts refused, lost particles, domain exits, saturations and energy gained by a
#   damped closed system are warned about and make --strict exit 3;
# - the header says "of N at start" when particles were lost.
source "$(dirname "$0")/lib.sh"
run() {  # run NAME ARGS...: exit code in $rc, stdout NAME.out, stderr NAME.err, report NAME.json
  local name=$1; shift
  set +e; "$PLATFORM" "$@" --no-software --report "$WORK/$name.json" >"$WORK/$name.out" 2>"$WORK/$name.err"; rc=$?; set -e
}
# configs/small.ini: candidates refused a contact slot (their sector held by a nearer one), none
# touching.
run harmless --config "$SRC/configs/small.ini" --strict
[ "$(json_num "$WORK/harmless.json" slot_overflows)" -gt 0 ] || fail "the case has no slot overflows any more"
[ "$(json_num "$WORK/harmless.json" slot_overflows_touching)" = 0 ] || fail "the case refuses true contacts"
[ $rc -eq 0 ] || fail "--strict failed harmless slot overflows: exit $rc: $(cat "$WORK/harmless.err")"
! grep -q "^warning:" "$WORK/harmless.out" || fail "a warning for harmless overflows: $(grep warning "$WORK/harmless.out")"
pass "harmless slot overflows ($(json_num "$WORK/harmless.json" slot_overflows)): --strict passes, no warning"
grep -q "^# --strict.*passes" "$SRC/configs/small.ini" || fail "configs/small.ini does not say it passes --strict"
# tests/configs/dense.ini refuses true contacts (two in one direction sector): --strict exit 3,
# a warning, and the file says so.
run small --config "$SRC/tests/configs/dense.ini" --strict
[ "$(json_num "$WORK/small.json" slot_overflows_touching)" -gt 0 ] || fail "the case refuses no true contacts any more"
[ $rc -eq 3 ] || fail "--strict with true contacts refused: exit $rc"
grep -q "true contacts refused" "$WORK/small.err" || fail "--strict does not name the refused contacts"
grep -q "^warning: [0-9]* true contacts refused" "$WORK/small.out" || fail "no warning for refused contacts"
grep -q "^# --strict.*exits 3" "$SRC/tests/configs/dense.ini" ||
  fail "tests/configs/dense.ini does not say why it fails --strict"
pass "true contacts refused: warned, --strict exit 3, and tests/configs/dense.ini says so"
# configs/deposit.ini for 300 steps: domain exits and refused contacts, exit 0 without --strict
# but warned about.
run deposit --config "$SRC/configs/deposit.ini" --set run.steps=300
[ $rc -eq 0 ] || fail "deposit: exit $rc"
grep -q "^warning: [0-9]* domain exits" "$WORK/deposit.out" || fail "no warning for the domain exits: $(head -3 "$WORK/deposit.out")"
grep -q "^warning: [0-9]* true contacts refused" "$WORK/deposit.out" || fail "no warning for the refused contacts"
pass "deposit, 300 steps: $(grep -c '^warning:' "$WORK/deposit.out") warnings"
# Lost particles (a column slot of 100 in tests/configs/dense.ini): the header says of how many.
run lost --config "$SRC/tests/configs/dense.ini" --set fpga.bram_capacity=100 --set run.steps=2
lost=$(json_num "$WORK/lost.json" lost_particles)
[ "$lost" -gt 0 ] || fail "the case loses no particles"
grep -q "^demvp platform: $((3000 - lost)) particles (of 3000 at start)" "$WORK/lost.out" ||
  fail "header: $(grep '^demvp platform' "$WORK/lost.out")"
grep -q "^warning: $lost lost particles" "$WORK/lost.out" || fail "no warning for lost particles"
pass "lost particles: header 'of 3000 at start', warning"
# Energy gained in a damped closed system (dt = 0.3 sqrt(m/kn), local damping 0.001, the first
# free slot for each contact: fpga.slot_policy = first; under the default sector policy this case
# loses energy): counted in the report, warned about, and --strict fails naming it.
run gain --config "$SRC/configs/small.ini" --set physics.dt_fraction=0.3 --set physics.local_damping=0.001 \
  --set fpga.record_layout=full --set fpga.slot_policy=first --set run.steps=100 --strict
[ "$(json_num "$WORK/gain.json" energy_gain)" = true ] || fail "energy_gain not set"
[ $rc -eq 3 ] || fail "--strict with energy gained: exit $rc"
grep -q "mechanical energy grew" "$WORK/gain.err" || fail "--strict does not name the energy gain"
grep -q "^warning: mechanical energy grew" "$WORK/gain.out" || fail "no warning for the energy gain"
# The same with the default damping loses energy: not flagged.
[ "$(json_num "$WORK/harmless.json" energy_gain)" = false ] || fail "energy_gain set for configs/small.ini"
pass "energy gained by a damped system: counted, warned, --strict exit 3"
