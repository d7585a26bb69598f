# Timing changes with the number of contact check units, the column schedule (fpga.schedule,
# docs/architecture.md) and the pairs each unit steps through (fpga.cc_pairs, section 4.3.2); the
# physics must not: the platform's final state after K steps is bit-identical to the untimed
# engine's for either schedule, either pair count, 1 to 8 CCUs and 1 to 4 boards, and the two pair
# counts give the same state and the same slot overflows, with more pairs checked by the ordered one
# (four slots of the first free slot policy, with the full record, so that slots overflow).
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
for pairs in ordered unordered; do
  "$FUNCTIONAL" --config "$cfg" --set fpga.cc_pairs=$pairs --state-out "$WORK/engine-$pairs.txt" >/dev/null
  [ -s "$WORK/engine-$pairs.txt" ] || fail "engine wrote no state"
  for sched in paper dataflow; do
    for n in 1 2 3 8; do
      "$PLATFORM" --config "$cfg" --set fpga.ccus=$n --set fpga.cc_pairs=$pairs --set fpga.schedule=$sched \
        --no-software -q --state-out "$WORK/p-$pairs-$n.txt" --report "$WORK/p-$pairs-$n.json" >/dev/null
      cmp -s "$WORK/engine-$pairs.txt" "$WORK/p-$pairs-$n.txt" ||
        fail "cc_pairs=$pairs schedule=$sched ccus=$n: platform state differs from the engine's"
      pass "cc_pairs=$pairs schedule=$sched ccus=$n: bit-identical to the functional engine"
    done
    for b in 2 4; do
      "$PLATFORM" --config "$cfg" --set platform.boards=$b --set fpga.cc_pairs=$pairs --set fpga.schedule=$sched \
        --no-software -q --state-out "$WORK/b$b.txt" >/dev/null
      cmp -s "$WORK/engine-$pairs.txt" "$WORK/b$b.txt" ||
        fail "cc_pairs=$pairs schedule=$sched, $b boards: platform state differs from the engine's"
      pass "cc_pairs=$pairs schedule=$sched, $b boards: bit-identical to the functional engine"
    done
  done
done
grep -q '^stats ' "$WORK/engine-ordered.txt" || fail "state dump lacks stats"
# Ordered against unordered: every line but the statistics (whose first figure is the pair count,
# the seventh the slot overflows), with four slots per particle so that slots overflow.
for pairs in ordered unordered; do
  "$FUNCTIONAL" --config "$cfg" --set fpga.slots=4 --set fpga.slot_policy=first --set fpga.record_layout=full --set fpga.cc_pairs=$pairs --state-out "$WORK/e4-$pairs.txt" >/dev/null
  "$PLATFORM" --config "$cfg" --set fpga.slots=4 --set fpga.slot_policy=first --set fpga.record_layout=full --set fpga.ccus=3 --set fpga.cc_pairs=$pairs --no-software -q \
    --state-out "$WORK/p4-$pairs.txt" --report "$WORK/p4-$pairs.json" >/dev/null
  cmp -s "$WORK/e4-$pairs.txt" "$WORK/p4-$pairs.txt" || fail "slots=4 cc_pairs=$pairs: platform state differs from the engine's"
done
for slots in "" 4; do
  a="$WORK/engine-ordered.txt"; b="$WORK/engine-unordered.txt"
  [ -z "$slots" ] || { a="$WORK/e4-ordered.txt"; b="$WORK/e4-unordered.txt"; }
  cmp -s <(grep -v '^stats ' "$a") <(grep -v '^stats ' "$b") ||
    fail "slots=${slots:-6}: ordered and unordered pairs give different states"
  read -r -a so < <(grep '^stats ' "$a"); read -r -a su < <(grep '^stats ' "$b")
  [ "${so[*]:2}" = "${su[*]:2}" ] || fail "slots=${slots:-6}: statistics other than the pair count differ: ${so[*]} / ${su[*]}"
  lt "${su[1]}" "${so[1]}" || fail "slots=${slots:-6}: ordered pairs (${so[1]}) should exceed unordered (${su[1]})"
done
lt 0 "${so[7]}" || fail "four slots should overflow on dense.ini"
ro=$(json_num "$WORK/p4-ordered.json" slot_overflows); ru=$(json_num "$WORK/p4-unordered.json" slot_overflows)
[ "$ro" = "$ru" ] && [ "$ro" = "${so[7]}" ] || fail "slot overflows: platform $ro / $ru, engine ${so[7]}"
po=$(json_in "$WORK/p4-ordered.json" work pair_checks); pu=$(json_in "$WORK/p4-unordered.json" work pair_checks)
lt "$pu" "$po" || fail "ordered pairs ($po) should exceed unordered ($pu)"
to=$(json_num "$WORK/p4-ordered.json" time_per_step_s); tu=$(json_num "$WORK/p4-unordered.json" time_per_step_s)
lt "$tu" "$to" || fail "ordered pairs should take longer ($to against $tu s/step)"
pass "ordered and unordered: same state, $ro slot overflows each, $po against $pu pairs, $to against $tu s/step"
# The test would notice a difference: a different configuration gives a different state.
"$FUNCTIONAL" --config "$cfg" --set run.steps=59 --state-out "$WORK/other.txt" >/dev/null
cmp -s "$WORK/engine-ordered.txt" "$WORK/other.txt" && fail "59 and 60 steps give the same state"
pass "a different run differs"
# The nearest-candidate slot policy through SRAM (its distance fields stay with the engine's copy,
# docs/record-layout.md): four slots so that candidates displace each other, one and two boards.
"$FUNCTIONAL" --config "$cfg" --set fpga.slots=4 --set fpga.slot_policy=nearest --set fpga.record_layout=full --state-out "$WORK/en.txt" >/dev/null
for b in 1 2; do
  "$PLATFORM" --config "$cfg" --set fpga.slots=4 --set fpga.slot_policy=nearest --set fpga.record_layout=full --set platform.boards=$b \
    --no-software -q --state-out "$WORK/pn$b.txt" >/dev/null
  cmp -s "$WORK/en.txt" "$WORK/pn$b.txt" || fail "slot_policy=nearest, $b boards: platform state differs from the engine's"
done
cmp -s "$WORK/en.txt" "$WORK/e4-ordered.txt" && fail "slot_policy=nearest gave the first policy's state (nothing displaced?)"
pass "slot_policy=nearest, 1 and 2 boards: bit-identical to the functional engine, and not the first policy's state"
