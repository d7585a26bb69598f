# --threads N: the boards' functional work on worker threads, ahead of the timed units
# (sc_models/engine/work_ahead.hpp). The report (all but wall_time_s), the final state, the
# periodic outputs and the fault descriptions are identical for N = 1 (the units call the engine
# themselves), 2 and 3, on 1 and 4 boards, with both schedules; a fault in SRAM or in an edge
# column in flight lands the same; a bad count is refused before the run.
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
same() {  # name, run a, run b: reports without the wall time, states, printed fault lines
  cmp -s <(report_body "$WORK/$2.json") <(report_body "$WORK/$3.json") ||
    { diff <(report_body "$WORK/$2.json") <(report_body "$WORK/$3.json") | head -20 >&2
      fail "$1: the reports of $2 and $3 differ"; }
  cmp -s "$WORK/$2.state" "$WORK/$3.state" || fail "$1: the final states of $2 and $3 differ"
  cmp -s <(grep '^fault' "$WORK/$2.out" || true) <(grep '^fault' "$WORK/$3.out" || true) ||
    fail "$1: the fault descriptions of $2 and $3 differ"
}
run() {  # name, threads, args...
  local name=$1 n=$2
  shift 2
  "$PLATFORM" --config "$cfg" --set run.steps=12 --no-software --threads "$n" "$@" \
    --report "$WORK/$name.json" --state-out "$WORK/$name.state" >"$WORK/$name.out" 2>"$WORK/$name.err" ||
    { cat "$WORK/$name.err" >&2; fail "$name: the run failed"; }
}
for sched in paper dataflow; do
  for boards in 1 4; do
    for n in 1 2 3; do run "s$sched-b$boards-t$n" $n --set fpga.schedule=$sched --set platform.boards=$boards; done
    for n in 2 3; do same "schedule $sched, $boards boards" "s$sched-b$boards-t1" "s$sched-b$boards-t$n"; done
    pass "schedule $sched, $boards board(s): --threads 1, 2, 3 give identical reports and states"
  done
done
# With more workers than boards a board's step runs in two halves (sc_models/engine/
# work_ahead.hpp), with more columns per board than its front half decodes ahead of its back half
# (kLookahead = 64): 30,000 particles are about 375 columns, so both halves wait for each other.
# One board: halves from 2 threads on; four boards: whole steps at 2 and 3 threads, halves at 5.
for boards in 1 4; do
  for n in 1 2 3 5; do
    run "wide-b$boards-t$n" $n --set scenario.particles=30000 --set run.steps=4 --set platform.boards=$boards
  done
  for n in 2 3 5; do same "30,000 particles, $boards boards" "wide-b$boards-t1" "wide-b$boards-t$n"; done
  lt 300 "$(json_num "$WORK/wide-b$boards-t2.json" columns)" || fail "the 30,000-particle run has too few columns"
  pass "30,000 particles, $boards board(s): --threads 1, 2, 3, 5 give identical reports and states"
done

# The runs did compute: a step took simulated time and contacts were found.
lt 0 "$(json_num "$WORK/spaper-b4-t2.json" contacts_evaluated)" || fail "the 4-board run found no contacts"

# Faults: a bit flipped in SRAM at a step boundary (one board: a velocity's upper byte in column
# 0's first record, one column area past the two halo areas; board 2 of four), and an edge column
# corrupted in flight between boards 1 and 2.
col=$("$PLATFORM" --config "$cfg" --set run.steps=1 --no-software --dump-sram 0:0:16 |
  sed -n 's/.*(paper record, \([0-9]*\) bytes).*/\1/p')
[ -n "$col" ] || fail "--dump-sram names no record layout"
area=$((128 * col))  # fpga.bram_capacity records
for n in 1 2; do
  run "bank-b1-t$n" $n --inject-fault bank=0,offset=$((area + 13)),bit=6,step=4
  run "bank-b4-t$n" $n --set platform.boards=4 --inject-fault bank=1,offset=6,bit=2,step=5,board=2
  run "exch-t$n" $n --set platform.boards=4 --inject-fault exchange=1.right,offset=4,bit=6,step=3
done
for f in bank-b1 bank-b4 exch; do
  same "fault $f" "$f-t1" "$f-t2"
  grep -q '^fault' "$WORK/$f-t2.out" || fail "fault $f: no description printed"
done
cmp -s "$WORK/bank-b1-t2.state" "$WORK/spaper-b1-t2.state" && fail "the SRAM fault changed nothing (it should move a particle)"
pass "SRAM and in-flight faults land the same with 1 and 2 threads"

# A block-RAM fault: its slot is the FSM's choice at its time, so the run stays on one thread.
for n in 1 3; do run "bram-t$n" $n --inject-fault bram=2,offset=0,bit=4,step=3; done
same "block-RAM fault" bram-t1 bram-t3
pass "a block-RAM fault gives the same run with --threads 3 (one thread)"

# Periodic outputs read the memories at every step boundary: identical files.
for n in 1 2; do
  "$PLATFORM" --config "$cfg" --set run.steps=6 --no-software -q --threads $n \
    --vtk-every 2 --vtk-dir "$WORK/vtk$n" >/dev/null || fail "vtk run, $n threads"
done
diff -r "$WORK/vtk1" "$WORK/vtk2" >/dev/null || fail "the VTK files differ between 1 and 2 threads"
pass "VTK output identical with 1 and 2 threads"

# Bad counts are refused before the run.
for bad in 0 -1 257; do
  if "$PLATFORM" --config "$cfg" --threads=$bad -q >"$WORK/bad.out" 2>&1; then fail "--threads $bad accepted"; fi
  grep -q "allowed: 1 .. 256" "$WORK/bad.out" || fail "--threads $bad: no allowed range in '$(cat "$WORK/bad.out")'"
done
pass "--threads outside 1 .. 256 refused with the allowed range"
