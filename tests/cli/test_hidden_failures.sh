# Particles that leave the domain are counted and named (a deposit on soft
# spring walls sinks through the floor: kn = 200 N/m holds no pile), --strict turns them into
# exit 3; the same deposit at kn = 10^4 N/m and the section-5 benchmark show no exits, no
# position clamps and no step with overlaps but no contacts found. (configs/deposit.ini's own
# kn = max, 164 N/m, lets many discs through the floor too: docs/robustness.md. A contact
# check that misses overlaps cannot be configured: tests/unit/test_engine_hidden.cpp builds one.)
source "$(dirname "$0")/lib.sh"
deposit=(--config "$SRC/configs/deposit.ini" --set scenario.particles=500 --set run.steps=400 --no-software)
set +e
"$PLATFORM" "${deposit[@]}" --set physics.kn=200 --strict --report "$WORK/soft.json" >"$WORK/soft.out" 2>"$WORK/soft.err"
rc=$?
set -e
[ $rc -eq 3 ] || fail "--strict with particles through the floor: exit $rc, want 3"
grep -q "domain exits" "$WORK/soft.err" || fail "no --strict message: $(cat "$WORK/soft.err")"
exits=$(json_num "$WORK/soft.json" domain_exits)
[ "$exits" -gt 0 ] || fail "domain_exits = $exits with soft walls"
[ "$(json_num "$WORK/soft.json" particles_outside_domain)" -gt 0 ] || fail "nobody outside at the end"
[ "$(json_num "$WORK/soft.json" particles)" = "$(json_num "$WORK/soft.json" particles_at_start)" ] ||
  fail "the hardware keeps particles that left the domain: particles changed"
# The list: the first entries name an id, a step within the run and the reason.
awk '/"domain_exit_list": \[/ { f = 1; next } f && /"id":/ { id++ } f && /"step":/ { s = $2 + 0; if (s < 1 || s > 400) bad = 1 }
     f && /"reason": "left the domain/ { r++ } f && /^  \]/ { f = 0 }
     END { exit !(id > 0 && r > 0 && !bad) }' "$WORK/soft.json" || fail "domain_exit_list malformed"
grep -q "^domain exits: $exits;" "$WORK/soft.out" || fail "summary does not report the exits"
grep -q "    particle [0-9]* at step [0-9]*, column [0-9]*: left the domain" "$WORK/soft.out" ||
  fail "summary does not name an exit"
pass "soft walls: $exits domain exits counted, named and strict"
"$PLATFORM" "${deposit[@]}" --set physics.kn=10000 --strict -q --report "$WORK/stiff.json" >/dev/null ||
  fail "--strict failed the stiff deposit"
for k in domain_exits position_clamps particles_outside_domain missed_contact_steps; do
  [ "$(json_num "$WORK/stiff.json" $k)" = 0 ] || fail "stiff deposit: $k = $(json_num "$WORK/stiff.json" $k)"
done
"$PLATFORM" --config "$SRC/configs/benchmark.ini" --set run.steps=100 --no-software -q \
  --report "$WORK/bench.json" >/dev/null
for k in domain_exits position_clamps particles_outside_domain missed_contact_steps; do
  [ "$(json_num "$WORK/bench.json" $k)" = 0 ] || fail "benchmark: $k = $(json_num "$WORK/bench.json" $k)"
done
pass "stiff deposit (--strict clean) and the benchmark (100 steps): no exits, clamps or missed contacts"
