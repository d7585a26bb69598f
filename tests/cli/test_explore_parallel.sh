# dem_explore --emit-jobs through real GNU parallel, then --collect: the merged results equal the
# built-in runner's (same rows and values; wall times aside).
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
command -v parallel >/dev/null || fail "GNU parallel not installed (Debian package 'parallel', scripts/debian-packages.txt)"
args=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --sweep fpga.ccus=1,2 --sweep run.steps=2,3)
"$EXPLORE" "${args[@]}" --out "$WORK/builtin" --jobs 2 -q || fail "built-in run failed"
"$EXPLORE" "${args[@]}" --out "$WORK/gnu" --emit-jobs "$WORK/gnu/jobs.txt" -q || fail "--emit-jobs failed"
[ "$(wc -l < "$WORK/gnu/jobs.txt")" -eq 4 ] || fail "jobs.txt should have four lines"
[ "$(grep -c "^/[^ ]*/dem_explore --out /[^ ]* --run-point " "$WORK/gnu/jobs.txt")" -eq 4 ] ||
  fail "jobs.txt lines must call dem_explore --run-point with absolute paths: $(head -1 "$WORK/gnu/jobs.txt")"
(cd / && parallel --will-cite -j 2 < "$WORK/gnu/jobs.txt") || fail "GNU parallel failed"
"$EXPLORE" --collect "$WORK/gnu" -q || fail "--collect failed"
strip() {  # results.csv without the wall_time_s column
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "wall_time_s") w = i} {s = ""; for (i = 1; i <= NF; i++) if (i != w) s = s (s == "" ? "" : ",") $i; print s}' "$1"
}
strip "$WORK/builtin/results.csv" > "$WORK/a.csv"
strip "$WORK/gnu/results.csv" > "$WORK/b.csv"
[ "$(wc -l < "$WORK/a.csv")" -eq 5 ] || fail "expected four rows"
diff "$WORK/a.csv" "$WORK/b.csv" || fail "GNU parallel results differ from the built-in runner's"
pass "GNU parallel + --collect equals the built-in runner"
# Each point runs dem_platform --threads 1 unless told (so that --jobs points use --jobs cores);
# the count is not part of a point's identity: a sweep run again with --threads 2 finds its
# points done, and a fresh one gives the same results.
grep -q -- "'--threads' '1'" "$WORK/gnu/jobs.txt" || grep -q -- "--threads 1" "$WORK/gnu/jobs.txt" ||
  fail "jobs.txt does not run the points with --threads 1: $(head -1 "$WORK/gnu/jobs.txt")"
sleep 1.1  # file times: a re-run point's report would be newer than the mark
touch "$WORK/mark"
"$EXPLORE" "${args[@]}" --out "$WORK/builtin" --jobs 1 --threads 2 -q || fail "--threads 2 run failed"
[ -z "$(find "$WORK/builtin/points" -newer "$WORK/mark" -name report.json)" ] ||
  fail "--threads 2 re-ran points that were done"
"$EXPLORE" "${args[@]}" --out "$WORK/threads2" --jobs 1 --threads 2 -q || fail "fresh --threads 2 run failed"
strip "$WORK/threads2/results.csv" > "$WORK/c.csv"
diff "$WORK/a.csv" "$WORK/c.csv" || fail "--threads 2 results differ from --threads 1"
for bad in 0 257; do
  if "$EXPLORE" "${args[@]}" --out "$WORK/bad" --threads $bad -q 2>"$WORK/bad.err"; then fail "--threads $bad accepted"; fi
  grep -q "allowed: 1 .. 256" "$WORK/bad.err" || fail "--threads $bad: $(cat "$WORK/bad.err")"
done
pass "points run with --threads 1 by default; --threads 2 gives the same results and keeps done points"
