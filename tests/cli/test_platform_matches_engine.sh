# Timing changes with the number of contact check units; the physics must not (issue 3, 2):
# the platform's final state after K steps is bit-identical to the untimed engine's.
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
"$FUNCTIONAL" --config "$cfg" --state-out "$WORK/engine.txt" >/dev/null
[ -s "$WORK/engine.txt" ] || fail "engine wrote no state"
for n in 1 2 3 8; do
  "$PLATFORM" --config "$cfg" --set fpga.ccus=$n --no-software -q --state-out "$WORK/p$n.txt" >/dev/null
  cmp -s "$WORK/engine.txt" "$WORK/p$n.txt" || fail "ccus=$n: platform state differs from the engine's"
  pass "ccus=$n bit-identical to the functional engine"
done
grep -q '^stats ' "$WORK/engine.txt" || fail "state dump lacks stats"
# The test would notice a difference: a different configuration gives a different state.
"$FUNCTIONAL" --config "$cfg" --set run.steps=59 --state-out "$WORK/other.txt" >/dev/null
cmp -s "$WORK/engine.txt" "$WORK/other.txt" && fail "59 and 60 steps give the same state"
pass "a different run differs"
