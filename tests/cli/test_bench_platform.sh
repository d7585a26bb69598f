# bench/bench_platform (docs/performance.md, "Platform against the functional engine") on a small
# workload: it runs every step on both sides, reports the ratios and finds the final states
# bit-identical, with the data path and without it (--no-bytes, the measure of what the data
# path costs), with the same SystemC delta cycles (the timing does not depend on the bytes); the
# board's SRAM holds the final state in the record's bytes with the data path and not without it
# (no bytes moved); a configuration it does not compare (several boards) and an unknown argument
# are refused (bench_platform --help and the common conventions: tests/cli/test_conventions.sh).
source "$(dirname "$0")/lib.sh"
bench="$BUILD/bench/bench_platform"
[ -x "$bench" ] || fail "no $bench"
args=(--config "$SRC/configs/benchmark.ini" --set scenario.particles=5000 --set run.steps=30)
"$bench" "${args[@]}" > "$WORK/with.txt" 2>/dev/null || fail "bench_platform failed (exit $?)"
"$bench" "${args[@]}" --no-bytes > "$WORK/without.txt" 2>/dev/null || fail "bench_platform --no-bytes failed (exit $?)"
for f in with without; do
  grep -q '^final states: bit-identical$' "$WORK/$f.txt" || fail "$f: final states not bit-identical"
  grep -Eq '^steps 2\.\.30 .* ratio [0-9.]+ wall [0-9.]+ cpu$' "$WORK/$f.txt" || fail "$f: no ratio line"
done
grep -q -- '--no-bytes: the interface unit moved no bytes' "$WORK/without.txt" || fail "--no-bytes not said"
! grep -q -- '--no-bytes' "$WORK/with.txt" || fail "--no-bytes said without it"
[ "$(grep '^SystemC delta cycles' "$WORK/with.txt")" = "$(grep '^SystemC delta cycles' "$WORK/without.txt")" ] ||
  fail "the delta cycles differ without the bytes"
grep -q '^SRAM holds the final state: yes$' "$WORK/with.txt" || fail "with the bytes, the SRAM does not hold the final state"
grep -q '^SRAM holds the final state: no$' "$WORK/without.txt" || fail "--no-bytes: the SRAM holds the final state (bytes moved)"
pass "bench_platform: bit-identical states and the same delta cycles with and without the bytes, which --no-bytes does not move"
set +e
"$bench" "${args[@]}" --set platform.boards=2 > /dev/null 2> "$WORK/err.txt"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q 'compares one board' "$WORK/err.txt" || fail "two boards: exit $rc, $(cat "$WORK/err.txt")"
set +e
"$bench" "${args[@]}" --bytes > /dev/null 2> "$WORK/err.txt"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "unknown option '--bytes'" "$WORK/err.txt" || fail "unknown argument: exit $rc"
pass "bench_platform refuses several boards and unknown arguments"
