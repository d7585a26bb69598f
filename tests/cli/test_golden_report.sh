# Whole-platform regression: reports against traces/golden/<case>.report
# (counts exact, times within a relative 1e-9: the simulation is deterministic, the tolerance only
# absorbs printing). Any difference is listed. Regenerate after an intended change with
#   UPDATE_GOLDEN=1 bash tests/cli/test_golden_report.sh build/release .
source "$(dirname "$0")/lib.sh"
# Two cases: small.ini, and the 300 MHz / DDR what-if, whose force update and contact check units
# wait for the write back (the stall path of the units' methods). Each with the defaults and with
# the other machine (DATAFLOW_MACHINE: the dataflow schedule, each unordered pair checked once, the
# board-to-board exchange; golden files <case>.dataflow.report), against the paper's schedule
# (section 5.2, Fig. 8), its N^2 contact checks (section 4.3.2) and its exchange through the host
# (section 6.1). small.full: the full SRAM record (every field of the engine's record, whole
# neighbour ids) with the first-free-slot policy, against the default paper record and
# direction-sector slots (docs/record-layout.md).
check_golden() {
  local name=$1; shift
  local golden="$SRC/traces/golden/$name.report"
  "$PLATFORM" "$@" -q --report "$WORK/$name.json" >/dev/null
  awk -f "$SRC/tests/cli/flatten_report.awk" "$WORK/$name.json" > "$WORK/$name.flat"
  [ "$(wc -l < "$WORK/$name.flat")" -gt 50 ] || fail "$name: report has too few figures"
  if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then cp "$WORK/$name.flat" "$golden"; pass "$name: golden updated"; return; fi
  [ -f "$golden" ] || fail "no golden file $golden"
  awk 'NR == FNR { g[$1] = $2; next }
       { seen[$1] = 1
         if (!($1 in g)) { print "new figure: " $1 " = " $2; bad = 1; next }
         a = g[$1]; b = $2
         if (a ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/ && b ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) {
           if (a ~ /[.eE]/ || b ~ /[.eE]/) {  # a measurement: relative tolerance
             d = a - b; if (d < 0) d = -d; s = (a < 0 ? -a : a)
             if (d > 1e-9 * s + 1e-15) { print $1 ": golden " a ", now " b; bad = 1 }
           } else if (a != b) { print $1 ": golden " a ", now " b " (a count: exact)"; bad = 1 }
         } else if (a != b) { print $1 ": golden " a ", now " b; bad = 1 }
       }
       END { for (k in g) if (!(k in seen)) { print "missing figure: " k; bad = 1 }; exit bad }' \
    "$golden" "$WORK/$name.flat" || fail "report differs from $golden"
  pass "$name: report matches the golden file ($(wc -l < "$golden") figures)"
}
DATAFLOW_MACHINE=(--set fpga.schedule=dataflow --set fpga.cc_pairs=unordered --set platform.exchange=peer)
small=(--config "$SRC/configs/small.ini" --set run.steps=10 --set fpga.ccus=3)
ddr=(--config "$SRC/configs/whatif-clocks300-ddr.ini" --set run.steps=20)
check_golden small "${small[@]}"
check_golden clocks-ddr "${ddr[@]}"
check_golden small.dataflow "${small[@]}" "${DATAFLOW_MACHINE[@]}"
check_golden clocks-ddr.dataflow "${ddr[@]}" "${DATAFLOW_MACHINE[@]}"
check_golden small.full "${small[@]}" --set fpga.record_layout=full --set fpga.slot_policy=first
for g in clocks-ddr clocks-ddr.dataflow; do
  grep -q "force_update_unit.stalls.write_back" "$SRC/traces/golden/$g.report" \
    || fail "the $g case no longer makes the force update unit wait for the write back"
done
