# Checkpoint and restart. A run of 2K steps and a run of K steps, checkpoint,
# restart, K more steps give bit-identical final states and identical reports (times included;
# only wall_time_s and the run object may differ), for one board (one start for all steps), two boards (one start
# per step, the host's barrier) and the debugger's per-step mode; a run of K steps extended by a
# restart with --set run.steps=2K too. SIGINT stops at a step boundary with a checkpoint that
# continues the run exactly. Truncated, corrupted and foreign checkpoints and forbidden
# overrides are refused with a clear error and nothing written; a full disk fails cleanly.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
CFG="$SRC/configs/small.ini"
same_run() {  # name, reference prefix, restarted prefix
  cmp -s "$2.state" "$3.state" || fail "$1: final states differ"
  # The report's "run" object (command line, date, folder) is the run's own.
  diff <(report_body "$2.json") <(report_body "$3.json") >"$WORK/diff" ||
    fail "$1: reports differ: $(head -5 "$WORK/diff")"
}
run() { "$PLATFORM" -q "$@" 2>>"$WORK/stderr"; }

# One board: 40 steps straight, checkpoints every 20; restart from 20.
run --config "$CFG" --set run.steps=40 --checkpoint-every 20 --checkpoint-dir c1 --report a.json --state-out a.state
[ -f c1/checkpoint-000000020.ckpt ] && [ -f c1/checkpoint-000000040.ckpt ] || fail "checkpoints missing: $(ls c1)"
ls c1 | grep -q tmp && fail "temporary checkpoint left behind"
run --restart c1/checkpoint-000000020.ckpt --report b.json --state-out b.state
same_run "one board" a b
[ "$(json_num b.json steps)" = 40 ] || fail "restarted run reports $(json_num b.json steps) steps"
pass "one board: 40 steps = 20 + checkpoint + restart + 20 (state and report)"

# A 20-step run extended to 40 by a restart.
run --config "$CFG" --set run.steps=20 --checkpoint-every 20 --checkpoint-dir c2 --no-software
run --restart c2/checkpoint-000000020.ckpt --set run.steps=40 --report e.json --state-out e.state
same_run "extension" a e
pass "a 20-step run extended to 40 by --restart --set run.steps=40 equals the 40-step run"

# Two boards: the host's per-step barrier and edge exchange.
run --config "$CFG" --set run.steps=30 --set platform.boards=2 --checkpoint-every 10 --checkpoint-dir c3 \
  --report m.json --state-out m.state
run --restart c3/checkpoint-000000010.ckpt --report n.json --state-out n.state
same_run "two boards" m n
pass "two boards: restart from step 10 of 30 (state and report)"

# Several boards through host memory, a restart from every step boundary. The last edge column's
# DMA interrupt often comes just before the barrier: a handler is then in its wake-up latency,
# and the restarted host reads the causes when the run did (sc_models/modules/host_cpu.cpp, isr).
for spec in "2 1500" "3 2000"; do
  set -- $spec
  dir="e$1-$2"
  run --config "$CFG" --set run.steps=6 --set platform.boards=$1 --set scenario.particles=$2 --no-software \
    --checkpoint-every 1 --checkpoint-dir "$dir" --report "$dir.json" --state-out "$dir.state"
  for k in 1 2 3 4 5 6; do
    run --restart "$dir/$(printf 'checkpoint-%09d.ckpt' $k)" --no-software --report "$dir.r.json" --state-out "$dir.r.state"
    same_run "$1 boards, $2 particles, restart from step $k" "$dir" "$dir.r"
  done
done
pass "two and three boards: a restart from every step boundary of 6 (state and report)"

# A deposit whose soft floor lets particles through, in column slots of 60 particles: lost
# particles and domain exits (each counted once, from the records' positions) go on exactly.
run --config "$SRC/configs/deposit.ini" --set scenario.particles=2000 --set run.steps=600 --no-software \
  --set fpga.bram_capacity=60 --set fpga.col_high=55 --set fpga.col_target=50 --set fpga.col_low=20 \
  --checkpoint-every 300 --checkpoint-dir c7 --report p1.json --state-out p1.state
run --restart c7/checkpoint-000000300.ckpt --no-software --report p2.json --state-out p2.state
same_run "deposit" p1 p2
[ "$(json_num p1.json domain_exits)" -gt 0 ] && [ "$(json_num p1.json lost_particles)" -gt 0 ] ||
  fail "the deposit case should have domain exits and lost particles"
pass "deposit with $(json_num p1.json domain_exits) domain exits and $(json_num p1.json lost_particles) lost particles: restart from 300 of 600"

# The debugger's per-step mode: the CSV rows after the checkpoint are the same too.
run --config "$CFG" --set run.steps=30 --debugger d1.csv --checkpoint-every 15 --checkpoint-dir c4 \
  --report d1.json --state-out d1.state
run --restart c4/checkpoint-000000015.ckpt --debugger d2.csv --report d2.json --state-out d2.state
same_run "debugger" d1 d2
diff <(tail -n 15 d1.csv) <(tail -n +2 d2.csv) >/dev/null || fail "debugger rows after the restart differ"
pass "debugger mode: restart from step 15 (state, report, CSV rows 16-30)"

# A trace window after the checkpoint works in the restarted run.
run --restart c1/checkpoint-000000020.ckpt --vcd r.vcd --trace-steps 25:25 --no-software
grep -q '^\$enddefinitions' r.vcd && [ "$(grep -c '^#' r.vcd)" -gt 10 ] || fail "VCD of a restarted run is empty"
pass "VCD window 25:25 of a run restarted at 20"

# Refusals: exit 2, a message naming the file and what is wrong, no report written.
refuse() {  # expected message, arguments...
  local want=$1; shift
  set +e; "$PLATFORM" -q --report refused.json "$@" >/dev/null 2>err.txt; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "$*: exit $rc, want 2 ($(cat err.txt))"
  grep -q -- "$want" err.txt || fail "$*: message '$(cat err.txt)' lacks '$want'"
  [ ! -e refused.json ] || fail "$*: a report was written"
}
good=c1/checkpoint-000000020.ckpt
size=$(stat -c %s $good)
head -c $((size / 2)) $good > trunc.ckpt
refuse "truncated" --restart trunc.ckpt
cp $good flip.ckpt
printf '\x55' | dd of=flip.ckpt bs=1 seek=$((size / 2)) conv=notrunc status=none
cmp -s $good flip.ckpt && printf '\xaa' | dd of=flip.ckpt bs=1 seek=$((size / 2)) conv=notrunc status=none
refuse "checksum mismatch" --restart flip.ckpt
cp $good ver.ckpt
printf '\x07' | dd of=ver.ckpt bs=1 seek=8 conv=notrunc status=none
refuse "format version 7" --restart ver.ckpt
refuse "not a demvp checkpoint" --restart "$CFG"
refuse "cannot read" --restart missing.ckpt
refuse "only run.steps" --restart $good --set fpga.ccus=2
refuse "allowed: run.steps >= 20" --restart $good --set run.steps=10
refuse "--config is not allowed" --restart $good --config "$CFG"
refuse "allowed: 1 .. " --config "$CFG" --checkpoint-every -3
pass "truncated, corrupted, foreign-version and missing checkpoints and bad overrides refused"

# SIGINT: stops at the next step boundary, writes a checkpoint there and an incomplete report.
"$PLATFORM" --config "$CFG" --set run.steps=3000 --no-software -q --checkpoint-every 500 \
  --checkpoint-dir c5 --report int.json >/dev/null 2>int.err &
pid=$!
for i in $(seq 1 200); do [ -f c5/checkpoint-000000500.ckpt ] && break; sleep 0.05; done
kill -INT $pid
set +e; wait $pid; rc=$?; set -e
[ $rc -eq 130 ] || fail "SIGINT: exit $rc, want 130 ($(cat int.err))"
steps=$(json_num int.json steps)
[ "$(json_num int.json complete)" = false ] || fail "report not marked incomplete"
[ "$steps" -lt 3000 ] || fail "SIGINT: the run finished before the signal (steps $steps)"
last=c5/$(printf 'checkpoint-%09d.ckpt' "$steps")
[ -f "$last" ] || fail "no checkpoint at the stop step $steps: $(ls c5)"
grep -q "continue with --restart" int.err || fail "no checkpoint message: $(cat int.err)"
run --restart "$last" --report ri.json --state-out ri.state --no-software
run --config "$CFG" --set run.steps=3000 --no-software --report fi.json --state-out fi.state
same_run "SIGINT + restart" fi ri
pass "SIGINT after $steps steps: checkpoint, incomplete report, exit 130; the restart equals the uninterrupted run"

# A full disk while writing a checkpoint: clear error, no checkpoint or temporary file left.
set +e
( trap '' XFSZ; ulimit -f 64; exec "$PLATFORM" --config "$CFG" --set run.steps=4 --checkpoint-every 2 --checkpoint-dir c6 \
  --no-software -q ) >/dev/null 2>full.err; rc=$?
set -e
[ $rc -eq 1 ] || fail "full disk: exit $rc, want 1 ($(cat full.err))"
grep -q "checkpoint after step 2" full.err || fail "full disk: message '$(cat full.err)'"
[ -z "$(ls c6)" ] || fail "full disk left files: $(ls c6)"
pass "a full disk while checkpointing: clear error, nothing left"
