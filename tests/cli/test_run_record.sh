# What a dem_platform run leaves (platform/outputs/run_record.hpp, README "What a run leaves"):
# a new numbered folder under runs/ per run (never an earlier one's), or --outdir (one holding a
# run needs --force); report.json with its run object, config.ini that re-runs the same run,
# log.txt (a row at the start, every --log-every steps and the last), summary.txt; no folder for
# --print-config or refused input. The summary's warnings are the report's. Checkpoints:
# --checkpoint-dir alone writes one at the end, --checkpoint-keep N keeps the newest N. Trace
# options need their trace; the VCD of two boards has both boards' scopes; --dump-column decodes a
# column's records, under -q too.
source "$(dirname "$0")/lib.sh"
small=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=3 --no-software)
expect_refused() {  # pattern, arguments...: exit 2 with the pattern on stderr
  local pattern=$1; shift
  set +e; "$PLATFORM" "$@" >"$WORK/out" 2>"$WORK/err"; local rc=$?; set -e
  [ $rc -eq 2 ] && grep -qE -- "$pattern" "$WORK/err" || fail "$*: exit $rc: $(cat "$WORK/err")"
}
mkdir run && cd run
"$PLATFORM" "${small[@]}" --log-every 2 >out1 || fail "first run"
"$PLATFORM" "${small[@]}" -q || fail "second run"
[ -d runs/0001 ] && [ -d runs/0002 ] && [ "$(ls runs)" = "$(printf '0001\n0002')" ] || fail "runs/: $(ls runs)"
for f in report.json config.ini log.txt summary.txt; do [ -s "runs/0001/$f" ] || fail "runs/0001 has no $f"; done
grep -q "^run folder: runs/0001 " out1 || fail "the summary does not name the folder: $(tail -2 out1)"
cmp -s runs/0001/summary.txt <(grep -v '^run folder: ' out1) || fail "summary.txt is not the printed summary"
for k in program version git_commit command_line date_utc host threads folder; do
  grep -q "^    \"$k\": " runs/0001/report.json || fail "the run object lacks $k"
done
grep -q '"date_utc": "[0-9]\{4\}-[0-9][0-9]-[0-9][0-9]T[0-9:]\{8\}Z"' runs/0001/report.json || fail "date_utc"
# The step log: rows at steps 0, 2 and 3 (the last); columns step time_s kinetic_J contacts lost wall_s.
[ "$(grep -v '^#' runs/0001/log.txt | awk '{print $1}' | tr '\n' ' ')" = "0 2 3 " ] ||
  fail "log rows: $(cat runs/0001/log.txt)"
awk '!/^#/ && (NF != 6 || $2 < 0 || $3 <= 0) {exit 1}' runs/0001/log.txt || fail "log columns: $(cat runs/0001/log.txt)"
# config.ini re-runs the same run: the same report, run object and wall time aside.
"$PLATFORM" --config runs/0001/config.ini --no-software -q --outdir again || fail "re-run from config.ini"
# (The configuration's first line names where it came from.)
body() { report_body "$1" | grep -v '^  "config": '; }
diff <(body runs/0001/report.json) <(body again/report.json) >/dev/null ||
  fail "config.ini does not re-run the run: $(diff <(body runs/0001/report.json) <(body again/report.json) | head -5)"
diff <(tail -n +2 runs/0001/config.ini) <(tail -n +2 again/config.ini) >/dev/null || fail "the re-run's configuration differs"
pass "numbered folders runs/0001, runs/0002; report with its run object, config.ini re-runs the run, log.txt rows 0 2 3"
cp again/report.json before.json
expect_refused "--outdir 'again' already holds a run" "${small[@]}" --outdir again
cmp -s before.json again/report.json || fail "a refused run changed the folder"
"$PLATFORM" "${small[@]}" -q --outdir again --force || fail "--force"
"$PLATFORM" "${small[@]}" --print-config >/dev/null
expect_refused "unknown key" "${small[@]}" --set fpga.ccu=2
expect_refused "--log-every '0': allowed: 1 .. " "${small[@]}" --log-every 0
[ "$(ls runs)" = "$(printf '0001\n0002')" ] || fail "--print-config or a refused run made a folder: $(ls runs)"
pass "--outdir holding a run refused without --force (nothing changed); no folder for --print-config or refused input"
# The summary's warnings are the report's (tests/configs/dense.ini refuses four true contacts).
"$PLATFORM" --config "$SRC/tests/configs/dense.ini" --no-software --outdir warn >warn.out || fail "dense.ini"
python3 - warn/report.json warn.out <<'PY' || fail "warnings differ between the summary and the report"
import json, sys
r = json.load(open(sys.argv[1]))
printed = [l[len("warning: "):].rstrip("\n") for l in open(sys.argv[2]) if l.startswith("warning: ")]
assert printed and printed == r["warnings"], (printed, r["warnings"])
PY
pass "the summary's warnings are the report's: $(grep -c '^warning: ' warn.out)"
# Checkpoints: --checkpoint-dir alone, one at the end; --checkpoint-keep.
"$PLATFORM" "${small[@]}" -q --checkpoint-dir ck1 || fail "--checkpoint-dir alone"
[ "$(ls ck1)" = "checkpoint-000000003.ckpt" ] || fail "--checkpoint-dir alone: $(ls ck1)"
"$PLATFORM" --config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=5 --no-software -q --checkpoint-every 1 --checkpoint-dir ck2 --checkpoint-keep 2 || fail "--checkpoint-keep"
[ "$(ls ck2 | tr '\n' ' ')" = "checkpoint-000000004.ckpt checkpoint-000000005.ckpt " ] || fail "--checkpoint-keep 2: $(ls ck2)"
expect_refused "--checkpoint-keep shapes an output that is not asked for" "${small[@]}" --checkpoint-keep 2
pass "--checkpoint-dir alone: a checkpoint at the end; --checkpoint-keep 2 keeps the newest two"
# Trace options without their trace.
expect_refused "--trace-steps shapes an output that is not asked for; it needs --vcd FILE or --timeline FILE" "${small[@]}" --trace-steps 0:1
expect_refused "--vcd-max-bytes .* needs --vcd FILE" "${small[@]}" --vcd-max-bytes 1000
expect_refused "--png-size .* needs --png-every" "${small[@]}" --png-size 64
"$PLATFORM" "${small[@]}" -q --set platform.boards=2 --vcd two.vcd --trace-steps 0:0 || fail "two boards' VCD"
grep -q '^\$scope module board0 \$end' two.vcd && grep -q '^\$scope module board1 \$end' two.vcd ||
  fail "the VCD of two boards lacks a board's scope: $(grep '^\$scope' two.vcd | head -5)"
pass "trace options need their trace; the VCD of two boards has both boards"
# --dump-column under -q.
"$PLATFORM" "${small[@]}" -q --dump-column 0:2 >dump.out || fail "--dump-column"
head -1 dump.out | grep -q "^SRAM board 0 column 2: [1-9][0-9]* records at bank [0-9] bytes" || fail "--dump-column: $(head -2 dump.out)"
n=$(head -1 dump.out | sed 's/.*column 2: \([0-9]*\) records.*/\1/')
[ "$(grep -c '^  column 2 record [0-9]* @[0-9]*: id=' dump.out)" -eq "$n" ] || fail "--dump-column: not $n decoded records: $(sed -n 2,3p dump.out)"
expect_refused "board 1 does not compute column 0; allowed: board 0" "${small[@]}" --set platform.boards=2 --dump-column 1:0
pass "--dump-column 0:2 under -q: $n records decoded"
