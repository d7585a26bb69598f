# Timing changes with the number of contact check units and the column schedule; the physics must
# not: the platform's final state after K steps is bit-identical to the untimed engine's, for
# either schedule (docs/architecture.md, "The column schedule") and 1 to 4 boards.
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
"$FUNCTIONAL" --config "$cfg" --state-out "$WORK/engine.txt" >/dev/null
[ -s "$WORK/engine.txt" ] || fail "engine wrote no state"
for sched in paper dataflow; do
  for n in 1 2 3 8; do
    "$PLATFORM" --config "$cfg" --set fpga.ccus=$n --set fpga.schedule=$sched --no-software -q \
      --state-out "$WORK/p$n.txt" >/dev/null
    cmp -s "$WORK/engine.txt" "$WORK/p$n.txt" || fail "$sched, ccus=$n: platform state differs from the engine's"
    pass "$sched schedule, ccus=$n: bit-identical to the functional engine"
  done
  for b in 2 4; do
    "$PLATFORM" --config "$cfg" --set platform.boards=$b --set fpga.schedule=$sched --no-software -q \
      --state-out "$WORK/b$b.txt" >/dev/null
    cmp -s "$WORK/engine.txt" "$WORK/b$b.txt" || fail "$sched, $b boards: platform state differs from the engine's"
    pass "$sched schedule, $b boards: bit-identical to the functional engine"
  done
done
grep -q '^stats ' "$WORK/engine.txt" || fail "state dump lacks stats"
# The test would notice a difference: a different configuration gives a different state.
"$FUNCTIONAL" --config "$cfg" --set run.steps=59 --state-out "$WORK/other.txt" >/dev/null
cmp -s "$WORK/engine.txt" "$WORK/other.txt" && fail "59 and 60 steps give the same state"
pass "a different run differs"
