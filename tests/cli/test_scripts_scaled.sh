# scripts/soak.sh and scripts/board_sweep.sh (docs/robustness.md, docs/multiboard.md) state their
# defaults, run from any directory, and pass scaled down (a 100-step soak used to fail on the
# deposit's rounded gravity increment; the board sweep printed no row outside the source tree).
source "$(dirname "$0")/lib.sh"
cd "$WORK"
bash "$SRC/scripts/soak.sh" "$BUILD" 100 200 >soak.out 2>&1 || fail "soak.sh scaled down: $(cat soak.out)"
grep -q "^soak: .*steps 100 200" soak.out && grep -q "^soak: ok" soak.out || fail "soak.sh: $(cat soak.out)"
pass "soak.sh $BUILD 100 200: ok"
bash "$SRC/scripts/board_sweep.sh" "$BUILD" 2000 2 1 2 >sweep.out 2>&1 || fail "board_sweep.sh scaled down: $(cat sweep.out)"
grep -q "^board sweep: .*2000 particles per board.*2 steps, boards 1 2" sweep.out || fail "board_sweep.sh states no defaults: $(cat sweep.out)"
[ "$(grep -cE '^ +[12] +[0-9.e-]+ ' sweep.out)" -eq 2 ] || fail "board_sweep.sh: not two rows: $(cat sweep.out)"
pass "board_sweep.sh $BUILD 2000 2 1 2: two rows"
grep -q "defaults: build/release 10000 100000" "$SRC/scripts/soak.sh" &&
  grep -q 'defaults: build/release 20000 3' "$SRC/scripts/board_sweep.sh" || fail "the scripts' headers state no defaults"
pass "defaults stated"
