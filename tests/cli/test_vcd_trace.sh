# --vcd writes a well-formed VCD of the --trace-steps window with every unit's busy signal;
# --vcd-max-bytes and an unwritable path fail with a clear message and leave no file behind.
source "$(dirname "$0")/lib.sh"
CFG=(--config "$SRC/configs/small.ini" --set run.steps=3 --set fpga.ccus=3 --no-software)

# Timestamp of the first "#t" line after $enddefinitions: where the window opens ($dumpvars).
first_time() { awk '/\$enddefinitions/ {d=1; next} d && /^#/ {print substr($0, 2); exit}' "$1"; }
# Identifier code of the variable <leaf> inside scope <scope> ("$var <type> <n> <id> <leaf> $end").
var_id() {
  awk -v s="$2" -v l="$3" '$1 == "$scope" {scope[++n] = $3} $1 == "$upscope" {n--}
    $1 == "$var" && scope[n] == s && $5 == l {print $4; exit}' "$1"
}

"$PLATFORM" "${CFG[@]}" --vcd "$WORK/t00.vcd" > "$WORK/t00.log" 2>&1 || fail "run with --vcd failed: $(tail -3 "$WORK/t00.log")"
[ -s "$WORK/t00.vcd" ] || fail "no VCD written"
[ ! -e "$WORK/t00.vcd.tmp" ] || fail "the .tmp file was left behind"
grep -q '^\$enddefinitions \$end$' "$WORK/t00.vcd" || fail "no \$enddefinitions: not a VCD"
grep -q '^\$timescale 1ps \$end$' "$WORK/t00.vcd" || fail "timescale is not 1ps"
grep -q '^\$dumpvars$' "$WORK/t00.vcd" || fail "no \$dumpvars"
pass "VCD exists and has a header"

# Every unit's busy signal is declared, in its own scope (three CCUs: the count follows the config).
for u in contact_check_unit0 contact_check_unit1 contact_check_unit2 force_update_unit \
         movement_update_unit interface_unit write_back_unit dma; do
  [ -n "$(var_id "$WORK/t00.vcd" "$u" busy)" ] || fail "$u.busy not declared"
done
[ -z "$(var_id "$WORK/t00.vcd" contact_check_unit3 busy)" ] || fail "a 4th CCU traced with fpga.ccus=3"
for sv in control_unit:state control_unit:step sram_bank0:owner bram5:column pci_bus:owner; do
  [ -n "$(var_id "$WORK/t00.vcd" "${sv%%:*}" "${sv#*:}")" ] || fail "${sv/:/.} not declared"
done
pass "busy of every unit, FSM state, bank owner, slot and bus signals declared"

# Value changes after the initial dump, at more than one time, with the FSM leaving IDLE.
changes=$(awk '/^\$dumpvars/ {d=1} d && /^\$end/ {d=0; a=1; next} a && /^[01b]/ {n++} END {print n+0}' "$WORK/t00.vcd")
times=$(awk '/\$enddefinitions/ {d=1} d && /^#/ {n++} END {print n+0}' "$WORK/t00.vcd")
[ "$changes" -gt 100 ] || fail "only $changes value changes after \$dumpvars"
[ "$times" -gt 10 ] || fail "only $times timestamps"
sid=$(var_id "$WORK/t00.vcd" control_unit state)
grep -q "^b10 $sid\$" "$WORK/t00.vcd" || fail "control_unit.state never reaches STREAM (2)"
pass "$changes value changes at $times times"

# --trace-steps 1:1 opens later than 0:0, and its initial dump has step = 1.
"$PLATFORM" "${CFG[@]}" --vcd "$WORK/t11.vcd" --trace-steps 1:1 > "$WORK/t11.log" 2>&1 || fail "run with --trace-steps 1:1 failed"
t00=$(first_time "$WORK/t00.vcd"); t11=$(first_time "$WORK/t11.vcd")
[ -n "$t00" ] && [ -n "$t11" ] || fail "no timestamp after \$enddefinitions ($t00 / $t11)"
lt "$t00" "$t11" || fail "--trace-steps 1:1 starts at $t11 ps, not after 0:0 at $t00 ps"
stid=$(var_id "$WORK/t11.vcd" control_unit step)
awk -v id="$stid" '/^\$dumpvars/ {d=1} d && $2 == id {print $1; exit}' "$WORK/t11.vcd" | grep -qx b1 \
  || fail "the 1:1 window does not open with control_unit.step = 1"
pass "window 1:1 opens at $t11 ps, after 0:0 at $t00 ps"

# A window that ends with the run (0:2 of 3 steps): at its last instant every unit is idle and
# the FSM is DONE (5); the last value of each signal is its value after everything at that time.
"$PLATFORM" "${CFG[@]}" --vcd "$WORK/t02.vcd" --trace-steps 0:2 > "$WORK/t02.log" 2>&1 || fail "run with --trace-steps 0:2 failed"
last_value() { awk -v id="$2" '/^\$enddefinitions/ {d=1} d && ($2 == id || substr($0, 2) == id) && /^[01b]/ {v = $1 ~ /^b/ ? $1 : substr($0, 1, 1)} END {print v}' "$1"; }
for u in contact_check_unit0 force_update_unit movement_update_unit interface_unit write_back_unit; do
  id=$(var_id "$WORK/t02.vcd" "$u" busy)
  [ "$(last_value "$WORK/t02.vcd" "$id")" = 0 ] || fail "$u.busy does not end at 0 in a window that ends with the run"
done
[ "$(last_value "$WORK/t02.vcd" "$(var_id "$WORK/t02.vcd" control_unit state)")" = b101 ] \
  || fail "control_unit.state does not end in DONE in a window that ends with the run"
pass "a window that ends with the run ends with every unit idle and the FSM in DONE"

# A cap smaller than the header: the run fails, says why, and leaves neither the VCD nor the .tmp.
set +e
out=$("$PLATFORM" "${CFG[@]}" --vcd "$WORK/cap.vcd" --vcd-max-bytes 1000 2>&1); rc=$?
set -e
[ $rc -ne 0 ] || fail "--vcd-max-bytes 1000 did not fail the run"
echo "$out" | grep -q "cap of 1000 bytes (--vcd-max-bytes)" || fail "unclear cap message: $(echo "$out" | grep -i vcd)"
[ ! -e "$WORK/cap.vcd" ] || fail "a capped run left $WORK/cap.vcd"
[ ! -e "$WORK/cap.vcd.tmp" ] || fail "a capped run left $WORK/cap.vcd.tmp"
pass "--vcd-max-bytes 1000 fails (rc $rc) and leaves no file"

# An unwritable path fails clearly.
set +e
out=$("$PLATFORM" "${CFG[@]}" --vcd /nonexistent/dir/x.vcd 2>&1); rc=$?
set -e
[ $rc -ne 0 ] || fail "an unwritable --vcd path did not fail the run"
echo "$out" | grep -q -- "--vcd '/nonexistent/dir/x.vcd': cannot write into its directory" || fail "unclear message: $(echo "$out" | grep -i vcd)"
echo "$out" | grep -qi "no such file or directory" || fail "message lacks the reason: $(echo "$out" | grep -i vcd)"
pass "unwritable path fails (rc $rc) with the reason"
