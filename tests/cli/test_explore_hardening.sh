# dem_explore against hostile sweeps, tampered results and signals (docs/robustness.md,
# "Sweeps"): ranges at the int64 edges expand without overflow and are capped, the number of
# points is capped before anything is allocated, a resumed sweep trusts only reports whose
# checksum and configuration match the point's arguments, and SIGTERM stops the running
# simulations (their checkpoints in their point directories), writes results.csv and leaves no
# process behind.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
small=(--config "$SRC/configs/small.ini" --set scenario.particles=300)
# An overflow would loop or exhaust memory: a time limit, and (but under AddressSanitizer, which
# reserves terabytes of shadow address space) a 4 GB address-space limit.
if grep -q __asan_init "$EXPLORE"; then vlimit=unlimited; else vlimit=4000000; fi
bounded() { (ulimit -v $vlimit; timeout 120 "$@"); }
# Ranges at the int64 edges.
bounded "$EXPLORE" "${small[@]}" --sweep scenario.seed=9223372036854775806..9223372036854775807 \
  --out "$WORK/edge" --emit-jobs "$WORK/edge.jobs" -q || fail "a range ending at INT64_MAX: exit $?"
[ "$(wc -l < "$WORK/edge.jobs")" -eq 2 ] || fail "a range ending at INT64_MAX gives $(wc -l < "$WORK/edge.jobs") points, want 2"
set +e
bounded "$EXPLORE" "${small[@]}" --sweep scenario.seed=-9223372036854775808..9223372036854775807 --out "$WORK/e2" 2>"$WORK/err"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "has 2^64 values; allowed: at most 100000" "$WORK/err" || fail "the full int64 range: exit $rc: $(cat "$WORK/err")"
set +e
bounded "$EXPLORE" "${small[@]}" --sweep run.steps=1..1000 --sweep fpga.ccus=1..1000 --sweep scenario.seed=1..1000 \
  --out "$WORK/e3" 2>"$WORK/err"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "the sweeps give 1000 x 1000 x 1000 = 1000000000 points; allowed: at most 100000" "$WORK/err" ||
  fail "10^9 points: exit $rc: $(cat "$WORK/err")"
[ ! -e "$WORK/e3" ] || fail "10^9 points: the output directory was made"
pass "int64-edge ranges expand without overflow; 2^64 values and 10^9 points refused before allocation"
# Resume: a report changed after its run, or copied from another point, is not trusted.
out="$WORK/resume"
sweep() { "$EXPLORE" "${small[@]}" --sweep run.steps=2,3 --out "$out" --jobs 2 "$@"; }
sweep >/dev/null || fail "the first sweep"
a="$out/points/run.steps-2" b="$out/points/run.steps-3"
[ -f "$a/report.sum" ] && [ -f "$b/report.sum" ] || fail "no report.sum beside the reports"
sed -i 's/"particles": 300/"particles": 301/' "$a/report.json"   # parses, complete, but changed
log=$(sweep) || fail "the sweep after the change"
echo "$log" | grep -q "1 run, 1 skipped" || fail "a changed report was trusted: $log"
grep -q '"particles": 300' "$a/report.json" || fail "the changed point was not redone"
cp "$b/report.json" "$a/report.json"; cp "$b/report.sum" "$a/report.sum"  # a valid report of another point
log=$(sweep) || fail "the sweep after the copy"
echo "$log" | grep -q "1 run, 1 skipped" || fail "a report copied from another point was trusted: $log"
pass "resume: a changed report and another point's report are redone"
# A damaged plan: --collect refuses it, naming the file and the place (platform/outputs/json.cpp).
collect_bad() {  # collect_bad "expected text"
  set +e; "$EXPLORE" --collect "$WORK/bad" -q 2>"$WORK/err"; local rc=$?; set -e
  [ $rc -eq 2 ] && grep -qF -- "$WORK/bad/sweep.json: $1" "$WORK/err" || fail "damaged sweep.json: exit $rc: $(cat "$WORK/err")"
}
mkdir -p "$WORK/bad"
head -n 5 "$out/sweep.json" > "$WORK/bad/sweep.json"  # cut at a line end, outside any string
collect_bad "parse error at line"
grep -q "unexpected end of input" "$WORK/err" || fail "truncated sweep.json: $(cat "$WORK/err")"
printf '{"platform": "\377"}\n' > "$WORK/bad/sweep.json"
collect_bad "parse error at line 1, column"
printf '%*s' 1000 '' | tr ' ' '[' > "$WORK/bad/sweep.json"
collect_bad "nesting deeper than 64 levels"
pass "a truncated, a non-UTF-8 and a 1000-deep sweep.json refused: $(cut -c1-140 "$WORK/err")"
# SIGTERM while two long points run.
out="$WORK/sig"
"$EXPLORE" "${small[@]}" --sweep fpga.ccus=1,2,3 --set run.steps=10000000 --out "$out" --jobs 2 -q \
  >"$WORK/sig.out" 2>"$WORK/sig.err" &
pid=$!
for i in $(seq 1 100); do
  [ "$(ls "$out/points" 2>/dev/null | wc -l)" -ge 2 ] && break; sleep 0.1
done
sleep 2
kill -TERM $pid
set +e; timeout 60 tail --pid=$pid -f /dev/null; wait $pid; rc=$?; set -e
[ $rc -eq 143 ] || fail "SIGTERM: dem_explore exit $rc, want 143: $(cat "$WORK/sig.err")"
grep -q "stopped by signal 15" "$WORK/sig.err" || fail "no message: $(cat "$WORK/sig.err")"
[ -f "$out/results.csv" ] || fail "no results.csv after SIGTERM"
n=$(ls "$out"/points/*/checkpoint-*.ckpt 2>/dev/null | wc -l)
[ "$n" -eq 2 ] || fail "$n checkpoints in the point directories, want 2: $(ls -R "$out/points")"
! ls "$WORK"/checkpoint-*.ckpt >/dev/null 2>&1 || fail "a checkpoint in the caller's directory"
sleep 0.5
! pgrep -f -- "$out/points" >/dev/null || fail "simulations left running: $(pgrep -af -- "$out/points")"
pass "SIGTERM: exit 143, results.csv, the two running points checkpointed in their directories, no process left"
