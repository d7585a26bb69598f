# SIGINT/SIGTERM stop the run at the next step boundary with a report marked incomplete
# and exit 128 + signal; --strict turns a failure the hardware would hide (here contact-slot
# overflows, with one slot per particle) into exit 3, and passes a clean run.
source "$(dirname "$0")/lib.sh"
cd "$WORK"  # a signal's checkpoint goes to the current directory without --checkpoint-dir
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=100000 --no-software -q \
  --report "$WORK/int.json" >/dev/null 2>"$WORK/int.err" &
pid=$!
for i in $(seq 1 100); do sleep 0.1; grep -q . "$WORK/int.err" 2>/dev/null && break; done
sleep 1
kill -TERM $pid
set +e; wait $pid; rc=$?; set -e
[ $rc -eq 143 ] || fail "SIGTERM: exit $rc, want 143"
grep -q "stopped by signal 15" "$WORK/int.err" || fail "no message: $(cat "$WORK/int.err")"
[ "$(json_num "$WORK/int.json" complete)" = false ] || fail "report not marked incomplete"
steps=$(json_num "$WORK/int.json" steps)
[ "$steps" -gt 0 ] && [ "$steps" -lt 100000 ] || fail "steps done: $steps"
[ -f "$(printf 'checkpoint-%09d.ckpt' "$steps")" ] || fail "no checkpoint at step $steps in the current directory: $(ls)"
pass "SIGTERM after $steps steps: report marked incomplete, checkpoint written, exit 143"
set +e
"$PLATFORM" --config "$SRC/tests/configs/dense.ini" --set fpga.record_layout=full --set fpga.slot_policy=first \
  --set fpga.slots=1 --set run.steps=5 --strict \
  --no-software -q --report "$WORK/s.json" >/dev/null 2>"$WORK/s.err"; rc=$?
set -e
[ $rc -eq 3 ] || fail "--strict with slot overflows: exit $rc, want 3"
grep -q "true contacts refused" "$WORK/s.err" || fail "no --strict message"
[ -f "$WORK/s.json" ] || fail "--strict should still write the report"
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=3 --strict --no-software -q >/dev/null ||
  fail "--strict failed a clean run"
pass "--strict: exit 3 on hidden failures, 0 on a clean run"
