# Two boards on the section-5 benchmark at 50,000 particles run faster than
# one and slower than half of one (3 steps: the step time is steady from the first step).
source "$(dirname "$0")/lib.sh"
for n in 1 2; do
  "$PLATFORM" --config "$SRC/configs/benchmark.ini" --set scenario.particles=50000 --set run.steps=3 \
    --set platform.boards=$n --no-software -q --report "$WORK/b$n.json" >/dev/null
done
t1=$(json_num "$WORK/b1.json" time_per_step_s); t2=$(json_num "$WORK/b2.json" time_per_step_s)
echo "one board $t1 s/step, two boards $t2 s/step"
lt "$t2" "$t1" || fail "two boards not faster than one"
lt "$(awk -v a="$t1" 'BEGIN {print a / 2}')" "$t2" || fail "two boards faster than half of one"
pass "two boards: speedup $(awk -v a="$t1" -v b="$t2" 'BEGIN {printf "%.3f", a / b}')"
