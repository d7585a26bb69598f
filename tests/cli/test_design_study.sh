# The design search (dem_explore --study design, docs/results.md "The best design that fits") on a
# tiny grid and a 500-particle benchmark of 2 steps: the CSV's columns; every point that fits the
# part was run and has a positive simulated time per step, no point that does not fit was run;
# the fit flag is the resource model's; the Pareto front is non-dominated and complete; the
# paper's design is a point, marked, and ran; the same output with --jobs 1 and --jobs 2; the
# present-day part; a bad --part or --grid is refused with the allowed values.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
grid=(--grid ccus=1,4 --grid fast=1 --grid slow=0.5,1 --grid capacity=128,256 --grid word=16,20
      --grid schedule=paper,dataflow --grid pairs=ordered)
args=(--study design "${grid[@]}" --particles 500 --steps 2 -q)
"$EXPLORE" "${args[@]}" --jobs 1 --out "$WORK/a" || fail "study failed (--jobs 1)"
"$EXPLORE" "${args[@]}" --jobs 2 --out "$WORK/b" || fail "study failed (--jobs 2)"
f="$WORK/a/design.csv"
want='point,paper,ccus,fast_clock_hz,slow_clock_hz,bram_capacity,word_bits,schedule,cc_pairs,slices,brams,bram_bits,fits,status,time_per_step_s,binding_unit,lost_particles,slot_overflows,pareto,fastest,fast_clock_limit_hz,slow_clock_limit_hz,note'
[ "$(head -1 "$f")" = "$want" ] || fail "unexpected header: $(head -1 "$f")"
[ "$(head -1 "$WORK/a/design_pareto.csv")" = "$want" ] || fail "unexpected Pareto header"
# 2 CCU counts x 2 slow clocks x 2 capacities x 2 words x 2 schedules = 32 points, the paper's among them.
[ "$(tail -n +2 "$f" | wc -l)" -eq 32 ] || fail "want 32 points: $(cat "$f")"
# The fit flag is the resource model's against the XCV2000E (19,200 slices, 160 block RAMs of 4,096 bits).
awk -F, 'NR > 1 && ($13 != (($10 <= 19200 && $11 <= 160) ? 1 : 0) || $12 != $11 * 4096) {exit 1}' "$f" ||
  fail "fit flag or block-RAM bits not the resource model's"
# Fitting points ran (ok, time > 0); the others did not (not_run, no time, a reason).
awk -F, 'NR > 1 && $13 == 1 && !($14 == "ok" && $15 > 0) {exit 1}' "$f" || fail "a fitting point without a positive time"
awk -F, 'NR > 1 && $13 == 0 && !($14 == "not_run" && $15 == "" && $23 ~ /does not fit the XCV2000E/) {exit 1}' "$f" ||
  fail "a point that does not fit has a time or no reason"
nfit=$(awk -F, 'NR > 1 && $13 == 1' "$f" | wc -l)
[ "$nfit" -eq 8 ] || fail "want 8 fitting points (16 bits, 128-particle columns), got $nfit"
[ "$(awk -F, 'NR > 1 && $13 == 0' "$f" | wc -l)" -eq 24 ] || fail "want 24 points that do not fit"
[ "$(ls "$WORK/a/points" | wc -l)" -eq "$nfit" ] || fail "runs: $(ls "$WORK/a/points" | wc -l), fitting points: $nfit"
[ "$(tail -n +2 "$WORK/a/results.csv" | wc -l)" -eq "$nfit" ] || fail "results.csv does not hold exactly the fitting points"
# The clocks at the limit: 30 / 7.5 MHz x 16 / word; a fast clock at fraction 1, slow at 0.5 and 1.
awk -F, 'NR > 1 && ($21 != int(30e6 * 16 / $7) || $22 != int(7.5e6 * 16 / $7) || $4 != $21 ||
                    ($5 != $22 && $5 != int($22 * 0.5))) {exit 1}' "$f" || fail "clocks not at the scaled limits"
# The paper's design: one point, marked, run.
paper=$(awk -F, 'NR > 1 && $2 == 1' "$f")
[ "$(echo "$paper" | wc -l)" -eq 1 ] || fail "want one paper point: $paper"
echo "$paper" | awk -F, '{exit !($3 == 4 && $4 == 30000000 && $5 == 7500000 && $6 == 128 && $7 == 16 &&
                               $8 == "paper" && $9 == "ordered" && $14 == "ok" && $15 > 0)}' ||
  fail "the paper's point is not 4 CCUs, 30 / 7.5 MHz, 128, 16 bits, paper, ordered, run: $paper"
# Pareto front: no run point beats a front point in one of slices, time and equals or beats it in
# the other; every run point off the front is so beaten by a front point (or equals one).
p="$WORK/a/design_pareto.csv"
[ "$(tail -n +2 "$p" | wc -l)" -ge 1 ] || fail "empty Pareto front"
[ "$(tail -n +2 "$p" | wc -l)" -eq "$(awk -F, 'NR > 1 && $19 == 1' "$f" | wc -l)" ] || fail "pareto flags and file disagree"
awk -F, 'FNR == 1 {next} NR == FNR {s[FNR] = $10; t[FNR] = $15; ok[FNR] = ($14 == "ok"); n = FNR; next}
  {for (i = 2; i <= n; ++i) if (ok[i] && s[i] <= $10 && t[i] <= $15 && (s[i] < $10 || t[i] < $15)) exit 1}' "$f" "$p" ||
  fail "a Pareto point is dominated"
awk -F, 'FNR == 1 {next} NR == FNR {s[FNR] = $10; t[FNR] = $15; n = FNR; next}
  $14 == "ok" && $19 == 0 {d = 0; for (i = 2; i <= n; ++i) if (s[i] <= $10 && t[i] <= $15) d = 1; if (!d) exit 1}' "$p" "$f" ||
  fail "a point off the front is not dominated by the front"
awk -F, 'NR > 2 && $10 <= prev {exit 1} NR > 1 {prev = $10}' "$p" || fail "front not in increasing slices"
# The fastest fitting point: one, the shortest time of the run points, and in the summary.
fast=$(awk -F, 'NR > 1 && $20 == 1 {print $15}' "$f")
min=$(awk -F, 'NR > 1 && $14 == "ok" && (m == "" || $15 < m) {m = $15} END {print m}' "$f")
[ -n "$fast" ] && [ "$fast" = "$min" ] || fail "fastest flag on $fast, shortest time $min"
fast_us=$(awk -v t="$fast" 'BEGIN {printf "%.4f", t * 1e6}')  # design.csv in s, the summary in us
grep -q "^fastest that fits: point .*: $fast_us us per step" "$WORK/a/design_summary.txt" || fail "summary: $(cat "$WORK/a/design_summary.txt")"
grep -q "^points: 32 in the grid; 8 run" "$WORK/a/design_summary.txt" || fail "summary does not say 8 of 32 were run"
# Deterministic: --jobs 1 and --jobs 2 give the same files.
for x in design.csv design_pareto.csv design_summary.txt; do
  cmp "$WORK/a/$x" "$WORK/b/$x" || fail "$x differs between --jobs 1 and --jobs 2"
done
if command -v gnuplot > /dev/null; then
  [ -s "$WORK/a/design.png" ] && [ -s "$WORK/a/design.svg" ] || fail "no plot"
fi
# The present-day part: a 20-bit word with 256-particle columns fits; its clock limits are 10 x
# the XCV2000E's, scaled by 16 / 20; the paper's design (not in this grid) is appended and marked.
"$EXPLORE" --study design --part xcvu9p --grid ccus=8 --grid fast=1 --grid slow=1 --grid capacity=256 \
  --grid word=20 --grid schedule=dataflow --grid pairs=unordered --particles 500 --steps 2 -q --jobs 2 \
  --out "$WORK/vu" || fail "study failed on the XCVU9P"
v="$WORK/vu/design.csv"
[ "$(tail -n +2 "$v" | wc -l)" -eq 2 ] || fail "XCVU9P: want the grid's point and the paper's: $(cat "$v")"
awk -F, 'NR == 2 && !($13 == 1 && $14 == "ok" && $4 == 240000000 && $5 == 60000000 && $2 == 0) {exit 1}
         NR == 3 && !($2 == 1 && $4 == 30000000 && $14 == "ok") {exit 1}' "$v" || fail "XCVU9P rows: $(cat "$v")"
grep -q "^part: XCVU9P (591120 slices, 2160 block RAMs of 36864 bits" "$WORK/vu/design_summary.txt" ||
  fail "XCVU9P summary: $(head -1 "$WORK/vu/design_summary.txt")"
# Bad input: a clear error (exit 2) before anything runs, with the allowed values.
set +e
err=$("$EXPLORE" --study design --part XC7Z020 --out "$WORK/bad" 2>&1); rc=$?
set -e
[ $rc -eq 2 ] || fail "bad --part: exit $rc"
echo "$err" | grep -q "XC7Z020.*allowed: XCV2000E, XCVU9P" || fail "bad --part message: $err"
[ ! -e "$WORK/bad/points" ] || fail "bad --part ran points"
set +e
err=$("$EXPLORE" --study design --grid clocks=1 --out "$WORK/bad" 2>&1); rc=$?
err2=$("$EXPLORE" --study design --grid fast=1.5 --out "$WORK/bad" 2>&1); rc2=$?
set -e
[ $rc -eq 2 ] && echo "$err" | grep -q "ccus.*fast.*slow.*capacity.*word.*schedule.*pairs" || fail "bad --grid name: $rc $err"
[ $rc2 -eq 2 ] && echo "$err2" | grep -q "(0, 1\]" || fail "bad --grid fraction: $rc2 $err2"
pass "design study: columns, pruning, times, fit flag, Pareto front, paper's point, determinism, XCVU9P, bad input"
