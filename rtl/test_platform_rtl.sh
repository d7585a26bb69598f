# The platform through the RTL: dem_platform_rtl (the engine's force and movement updates
# evaluated by the Verilated rtl/force_update_unit.v and rtl/movement_update_unit.v,
# rtl/harness/rtl_datapath.cpp) against dem_platform (the model's functions) on
# tests/configs/dense.ini: the final state and the report (but the run object and wall times)
# must be identical. The RTL variant must also refuse a configuration whose constants are not the
# ones its units were Verilated with: that shows the Verilated units are in its path.
#   bash rtl/test_platform_rtl.sh BUILD_DIR SOURCE_DIR
source "$(dirname "$0")/../tests/cli/lib.sh"
RTL="$BUILD/rtl/dem_platform_rtl"
cfg="$SRC/tests/configs/dense.ini"
"$PLATFORM" --config "$cfg" --no-software -q --state-out "$WORK/model.txt" --report "$WORK/model.json" >/dev/null
"$RTL" --config "$cfg" --no-software -q --state-out "$WORK/rtl.txt" --report "$WORK/rtl.json" >/dev/null
[ -s "$WORK/rtl.txt" ] || fail "the RTL platform wrote no state"
cmp -s "$WORK/model.txt" "$WORK/rtl.txt" || fail "final state through the RTL differs from the model's"
pass "final state through the RTL identical to the model's ($(wc -l < "$WORK/rtl.txt") lines)"
diff <(report_body "$WORK/model.json") <(report_body "$WORK/rtl.json") > "$WORK/report.diff" ||
  { head -20 "$WORK/report.diff" >&2; fail "report through the RTL differs from the model's"; }
pass "report through the RTL identical to the model's ($(report_body "$WORK/rtl.json" | wc -l) lines)"
contacts=$(json_num "$WORK/rtl.json" contacts_evaluated)
lt 0 "$contacts" || fail "no contacts evaluated"
pass "$contacts contacts evaluated through the Verilated force update unit"
if "$RTL" --config "$SRC/tests/configs/rtl_stress.ini" --no-software -q --set run.steps=1 >/dev/null 2>"$WORK/err.txt"; then
  fail "the RTL platform ran a configuration whose constants its units do not hold"
fi
grep -q "^dem_platform_rtl: the Verilated datapath units hold" "$WORK/err.txt" ||
  { cat "$WORK/err.txt" >&2; fail "no constants error before the run"; }
pass "the RTL platform refuses other constants: $(head -c 160 "$WORK/err.txt")"
