# Errors in the user's words, before the run (docs/robustness.md, "Messages"):
# - an option typo is one line with the nearest option, not the whole help;
# - --trace-steps is A:B or A, plain digits; anything else (0-1, 1:x, +1) is refused;
# - the SystemC banner never shows;
# - values are echoed cut to 80 characters with control bytes escaped;
# - a cross-key error names where each key came from (file:line, --set);
# - dem_functional and dem_fit_host have --help, honour --set and say what they did.
source "$(dirname "$0")/lib.sh"
small=(--config "$SRC/configs/small.ini" --set run.steps=3 --no-software -q)
set +e
"$PLATFORM" "${small[@]}" --reprot "$WORK/r.json" >"$WORK/out" 2>"$WORK/err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "typo: exit $rc"
[ "$(wc -l < "$WORK/err")" -eq 1 ] || fail "typo: $(wc -l < "$WORK/err") lines on stderr, want 1: $(head -5 "$WORK/err")"
grep -q "unknown option '--reprot' (did you mean '--report'?)" "$WORK/err" || fail "typo: $(cat "$WORK/err")"
pass "option typo: $(cat "$WORK/err")"
for bad in 0-1 1:x +1 " 1" "1:" ":1" 99999999999999999999; do
  set +e; "$PLATFORM" "${small[@]}" --vcd "$WORK/t.vcd" --trace-steps "$bad" 2>"$WORK/err"; rc=$?; set -e
  [ $rc -eq 2 ] && grep -q "allowed: A:B (steps A to B) or A (step A alone)" "$WORK/err" ||
    fail "--trace-steps '$bad': exit $rc: $(cat "$WORK/err")"
  [ ! -e "$WORK/t.vcd" ] || fail "--trace-steps '$bad': a VCD was written"
done
pass "--trace-steps 0-1, 1:x, +1, ' 1', '1:', ':1' and a 20-digit number refused"
"$PLATFORM" "${small[@]}" --vcd "$WORK/one.vcd" --trace-steps 2 2>"$WORK/err" || fail "--trace-steps 2: $(cat "$WORK/err")"
[ -s "$WORK/one.vcd" ] || fail "--trace-steps 2: no VCD"
pass "--trace-steps 2 traces step 2 alone"
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=1 --no-software >"$WORK/out" 2>"$WORK/err"
! grep -qi "copyright\|SystemC 2\." "$WORK/out" "$WORK/err" || fail "the SystemC banner shows"
pass "no SystemC banner"
long=$(printf 'x%.0s' $(seq 1 300))
set +e; "$PLATFORM" "${small[@]}" --set "fpga.ccus=$long" 2>"$WORK/err"; set -e
[ "$(wc -c < "$WORK/err")" -lt 500 ] || fail "a 300-character value is echoed whole: $(wc -c < "$WORK/err") bytes"
grep -q "xxx\.\.\." "$WORK/err" || fail "the long value is not cut with '...': $(cat "$WORK/err")"
set +e; "$PLATFORM" "${small[@]}" --set "$(printf 'fpga.ccus=1\033[31m')" 2>"$WORK/err"; set -e
grep -q '\\x1b\[31m' "$WORK/err" || fail "control byte not escaped: $(cat -v "$WORK/err")"
! grep -q "$(printf '\033')" "$WORK/err" || fail "a raw escape byte reached the terminal"
pass "values cut to 80 characters, control bytes escaped"
printf '[fpga]\ncol_low = 110\n' > "$WORK/x.ini"
set +e; "$PLATFORM" --config "$WORK/x.ini" --set fpga.col_high=100 -q 2>"$WORK/err"; set -e
grep -qF "fpga.col_low at $WORK/x.ini:2" "$WORK/err" && grep -qF "fpga.col_high at --set 'fpga.col_high=100'" "$WORK/err" ||
  fail "cross-key error does not name the origins: $(cat "$WORK/err")"
pass "cross-key error: $(cut -c1-200 "$WORK/err")"
# dem_functional and dem_fit_host.
for exe in dem_functional dem_fit_host; do
  "$BUILD/platform/$exe" --help >"$WORK/help" || fail "$exe --help: exit $?"
  grep -q -- "--set" "$WORK/help" && grep -q -- "--help" "$WORK/help" || fail "$exe --help: $(cat "$WORK/help")"
done
"$FUNCTIONAL" --config "$SRC/configs/small.ini" --set run.steps=4 --set scenario.particles=300 \
  --state-out "$WORK/f.txt" >"$WORK/out" || fail "dem_functional"
grep -q "300 particles (of 300 at start), 4 steps" "$WORK/out" || fail "dem_functional does not say what it ran: $(cat "$WORK/out")"
grep -q "final state written to $WORK/f.txt" "$WORK/out" && [ -s "$WORK/f.txt" ] || fail "dem_functional: state"
set +e; "$BUILD/platform/dem_fit_host" --set run.steps=10 >"$WORK/out" 2>"$WORK/err"; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "run.steps = 10: the fit is to the paper's 3120 s" "$WORK/err" ||
  fail "dem_fit_host ignored --set run.steps=10 (exit $rc): $(cat "$WORK/out" "$WORK/err")"
pass "dem_functional and dem_fit_host: --help, --set honoured, what they did"
