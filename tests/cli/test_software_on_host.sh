# The host can run the float reference instead of the boards (section 4.2); its simulated time,
# charged step by step from the reference's work, equals the software time the cost model gives
# for the whole run (to the time resolution), and the boards stay idle.
source "$(dirname "$0")/lib.sh"
"$PLATFORM" --config "$SRC/configs/small.ini" --software-on-host -q --report "$WORK/sw.json" >/dev/null
"$PLATFORM" --config "$SRC/configs/small.ini" -q --report "$WORK/hw.json" >/dev/null
a=$(json_num "$WORK/sw.json" simulated_time_s); b=$(json_num "$WORK/hw.json" software_time_s)
awk -v a="$a" -v b="$b" 'BEGIN {d = (a - b) / b; if (d < 0) d = -d; exit !(d < 1e-9 && b > 0)}' ||
  fail "software on the host took $a s, the cost model says $b s"
[ "$(json_in "$WORK/sw.json" movement_update_unit busy_s)" = 0 ] || fail "the boards were busy"
pass "software on the host: $a s simulated, as the cost model"
