# The section-5 reproduction, shortened: dem_explore --reproduce section5 on
# two particle counts and 2 steps gives one row per count, in order, with positive times and
# speedups, the two-board hardware time below the one-board time, the software time from the
# one-board run, the banner of a shortened run, the plot, and a rerun that skips every point.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
out="$WORK/s5"
"$EXPLORE" --reproduce section5 --particles 5000,10000 --steps 2 --out "$out" --jobs 2 -q || fail "reproduce failed"
csv="$out/table.csv"
[ "$(wc -l < "$csv")" -eq 3 ] || fail "table.csv should have two rows: $(cat "$csv")"
[ "$(cut -d, -f1 "$csv" | tail -n +2 | tr '\n' ' ')" = "5000 10000 " ] || fail "rows: $(cut -d, -f1 "$csv")"
awk -F, 'NR > 1 { for (c = 2; c <= 10; c++) if (!($c + 0 > 0)) exit 1
                  if (!($8 < $4)) exit 2            # two boards faster than one
                  if (!($5 < $4)) exit 3            # compute is a part of the hardware time
                  if ($6 - $3 / $4 > 1e-3 * $6 || $3 / $4 - $6 > 1e-3 * $6) exit 4
                  if ($10 - $4 / $8 > 1e-3 * $10 || $4 / $8 - $10 > 1e-3 * $10) exit 5 }' "$csv" ||
  fail "bad numbers (rule $?): $(cat "$csv")"
# The one-board points ran the software reference, the two-board points did not.
grep -q -- '--no-software' "$out/points/particles-5000_boards-1/args.txt" && fail "one-board point ran --no-software"
grep -q -- '--no-software' "$out/points/particles-5000_boards-2/args.txt" || fail "two-board point ran the reference"
grep -q 'SHORTENED RUN: 2 steps' "$out/table.md" || fail "table.md does not say the run is shortened"
[ "$(grep -c '^| [0-9]' "$out/table.md")" -eq 2 ] || fail "table.md rows: $(cat "$out/table.md")"
if command -v gnuplot > /dev/null; then
  [ -s "$out/section5.png" ] && [ -s "$out/section5.svg" ] || fail "no plot"
fi
# Resumable: a rerun skips all four points and writes the same table.
cp "$csv" "$WORK/first.csv"
got=$("$EXPLORE" --reproduce section5 --particles 5000,10000 --steps 2 --out "$out" --jobs 2 | grep 'points:')
echo "$got" | grep -q '4 points: 0 run, 4 skipped, 0 failed' || fail "rerun did not skip: $got"
cmp -s "$csv" "$WORK/first.csv" || fail "rerun changed the table"
# Bad lists are bad input.
set +e
"$EXPLORE" --reproduce section5 --particles 5000,x --out "$WORK/bad" -q 2> /dev/null; rc=$?
set -e
[ "$rc" -eq 2 ] || fail "--particles 5000,x: exit code $rc, expected 2"
pass "section-5 reproduction: rows, numbers, two boards faster, resume"
