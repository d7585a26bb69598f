# Job lines resume as the built-in runner does (docs/exploration.md, "Beyond one machine"): a
# line of dem_explore --emit-jobs stopped by SIGTERM (sent to its whole process group, as Slurm's
# scancel and GNU parallel's --termseq do) leaves the point's checkpoint; the line emitted again
# continues the point from that checkpoint (the report's run.restarted_from names a step > 0), and
# its final report equals an uninterrupted run's, the run object and wall times aside.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
cd "$WORK"
sweep=(--config "$SRC/configs/small.ini" --set scenario.particles=2000 --sweep run.steps=3000 --threads 1 -q)
# Uninterrupted, through its job line.
"$EXPLORE" "${sweep[@]}" --out whole --emit-jobs whole.jobs
[ "$(wc -l < whole.jobs)" -eq 1 ] || fail "whole.jobs has $(wc -l < whole.jobs) lines, want 1"
(cd / && sh -c "$(cat "$WORK/whole.jobs")") || fail "the uninterrupted job line failed: $(cat whole/points/*/stderr.txt)"
# Interrupted: the line in its own process group, SIGTERM to the group once the point's step log
# has passed step 10 (the simulation runs, its handlers are in place).
"$EXPLORE" "${sweep[@]}" --out sw --emit-jobs sw.jobs
(cd / && exec setsid sh -c "$(cat "$WORK/sw.jobs")") &
pid=$!
for _ in $(seq 1 30000); do
  [ "$(grep -c '^ *[1-9][0-9]* ' sw/points/*/log.txt 2>/dev/null)" -ge 1 ] 2>/dev/null && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.01
done
kill -TERM -- -$pid 2>/dev/null || kill -TERM $pid
set +e; wait $pid; rc=$?; set -e
# Until every process of the group has ended (a shell that dies first leaves its child running).
for _ in $(seq 1 6000); do kill -0 -- -$pid 2>/dev/null || break; sleep 0.01; done
[ $rc -eq 143 ] || fail "the stopped job line: exit $rc, want 143"
ck=$(ls sw/points/*/checkpoint-*.ckpt 2>/dev/null | tail -1 || true)
[ -n "$ck" ] || fail "no checkpoint in the stopped point's directory: $(ls sw/points/*)"
d=$(dirname "$ck")
[ ! -e "$d/report.sum" ] || fail "the stopped point has a report.sum"
# Emitted again: the one point not done, continued from its checkpoint.
"$EXPLORE" "${sweep[@]}" --out sw --emit-jobs sw2.jobs
[ "$(wc -l < sw2.jobs)" -eq 1 ] || fail "sw2.jobs has $(wc -l < sw2.jobs) lines, want the stopped point's"
(cd / && sh -c "$(cat "$WORK/sw2.jobs")") || fail "the resumed job line failed: $(cat "$d/stderr.txt")"
[ "$(cat "$d/exit_code")" = 0 ] || fail "the resumed point's exit_code: $(cat "$d/exit_code")"
step=$(python3 -c 'import json, sys; r = json.load(open(sys.argv[1]))["run"]; print(r.get("restarted_from", {}).get("step", 0))' "$d/report.json")
[ "$step" -gt 0 ] || fail "the resumed point's report does not say it restarted from a step > 0 (ran from step 0)"
grep -q "/$(basename "$ck")\"" "$d/report.json" || fail "the report does not name $(basename "$ck")"
grep -q '"complete": true' "$d/report.json" && [ "$(json_num "$d/report.json" steps)" = 3000 ] ||
  fail "the resumed point did not reach step 3000"
diff <(report_body whole/points/*/report.json) <(report_body "$d/report.json") >diff.txt ||
  fail "the resumed report differs from the uninterrupted one: $(head -20 diff.txt)"
# Done now: not emitted again; the line run once more leaves the point as it is.
"$EXPLORE" "${sweep[@]}" --out sw --emit-jobs sw3.jobs
[ ! -s sw3.jobs ] || fail "a done point emitted again: $(cat sw3.jobs)"
sum=$(cat "$d/report.sum")
(cd / && sh -c "$(cat "$WORK/sw2.jobs")") || fail "the job line of a done point failed"
[ "$(cat "$d/report.sum")" = "$sum" ] || fail "the job line of a done point ran it again"
pass "a stopped job line continued from step $step ($(basename "$ck")): the report equals the uninterrupted run's"
