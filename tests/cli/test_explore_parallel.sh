# dem_explore --emit-jobs through real GNU parallel, then --collect: the merged results equal the
# built-in runner's (same rows and values; wall times aside).
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
command -v parallel >/dev/null || fail "GNU parallel not installed (Debian package 'parallel', scripts/debian-packages.txt)"
args=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --sweep fpga.ccus=1,2 --sweep run.steps=2,3)
"$EXPLORE" "${args[@]}" --out "$WORK/builtin" --jobs 2 -q || fail "built-in run failed"
"$EXPLORE" "${args[@]}" --out "$WORK/gnu" --emit-jobs "$WORK/gnu/jobs.txt" -q || fail "--emit-jobs failed"
[ "$(wc -l < "$WORK/gnu/jobs.txt")" -eq 4 ] || fail "jobs.txt should have four lines"
grep -q "^mkdir -p /" "$WORK/gnu/jobs.txt" || fail "jobs.txt lines must use absolute paths"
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
