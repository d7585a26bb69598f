# dem_explore sweeps: a 2 x 2 sweep gives four rows with the right swept
# values in a fixed order; a rerun skips all four; a truncated report is redone; a failed point is
# recorded and makes the exit code non-zero while the others run.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
out="$WORK/sweep"
run() { "$EXPLORE" --config "$SRC/configs/small.ini" --set scenario.particles=400 --sweep fpga.ccus=1,2 --sweep run.steps=2..3 --out "$out" --jobs 2 "$@"; }
log=$(run) || fail "sweep failed: $log"
echo "$log"
echo "$log" | grep -q "4 run, 0 skipped, 0 failed" || fail "first run did not run four points"
[ "$(wc -l < "$out/results.csv")" -eq 5 ] || fail "results.csv should have a header and four rows"
got=$(awk -F, 'NR > 1 {print $2 "/" $3 "/" $4 "/" $8}' "$out/results.csv" | tr '\n' ' ')
[ "$got" = "1/2/ok/2 1/3/ok/3 2/2/ok/2 2/3/ok/3 " ] || fail "rows (ccus/steps/status/steps done): $got"
for f in "$out"/points/*/report.json; do
  grep -q '"particles": 400' "$f" || fail "$f: global --set not applied"
done
grep -q '"rows"' "$out/results.json" || fail "results.json has no rows"
cp "$out/results.csv" "$WORK/first.csv"
# Rerun: all four skipped, reports untouched.
stamp=$(stat -c %Y.%N "$out"/points/*/report.json | md5sum)
log=$(run) || fail "rerun failed"
echo "$log" | grep -q "0 run, 4 skipped" || fail "rerun did not skip the four points: $log"
[ "$stamp" = "$(stat -c %Y.%N "$out"/points/*/report.json | md5sum)" ] || fail "rerun touched the reports"
cmp -s "$out/results.csv" "$WORK/first.csv" || fail "rerun changed results.csv"
# Truncate one report: exactly that point is redone.
victim="$out/points/fpga.ccus-2_run.steps-2/report.json"
[ -f "$victim" ] || fail "point id not as documented: $(ls "$out/points")"
head -c 500 "$victim" > "$WORK/t" && cp "$WORK/t" "$victim"
log=$(run) || fail "run after truncation failed"
echo "$log" | grep -q "1 run, 3 skipped, 0 failed" || fail "truncated report not redone alone: $log"
tail -c 3 "$victim" | grep -q '}' || fail "redone report incomplete"
# A failing point: recorded, others run, exit code non-zero. (A key or value dem_platform would
# refuse is refused before any point runs, tests/cli/test_conventions.sh; here a stand-in
# dem_platform fails the fpga.ccus=2 point at run time.)
cat > "$WORK/failing_platform" <<SH
#!/bin/bash
case " \$* " in *" fpga.ccus=2 "*) echo "dem_platform: error: a failure of fpga.ccus=2" >&2; exit 1 ;; esac
exec "$BUILD/platform/dem_platform" "\$@"
SH
chmod +x "$WORK/failing_platform"
set +e
"$EXPLORE" --config "$SRC/configs/small.ini" --set scenario.particles=400 --steps 2 --sweep fpga.ccus=1,2 --out "$WORK/bad" -q \
  --platform "$WORK/failing_platform"
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "a failed point must make the exit code non-zero"
grep -q '^fpga.ccus-1,1,ok,0,' "$WORK/bad/results.csv" || fail "the good point did not run"
grep -q '^fpga.ccus-2,2,failed,1,.*fpga.ccus=2' "$WORK/bad/results.csv" || fail "failed point not recorded with its error: $(cat "$WORK/bad/results.csv")"
pass "2 x 2 sweep, resume, redo of a truncated point, failed point recorded"
