# One board holds the section-5 benchmark at every size the paper ran (section 5.1: 50,000 to
# 200,000 particles in steps of 25,000) with the default configuration: the paper's 34-byte record
# gives 481 column areas of 128 records a 2 MiB bank (Eq. 9), 1,924 on the board, and 200,000
# particles take 1,905 columns and the two halo areas. Two steps each. Past the areas the run is
# refused before it starts, saying how many columns and particles fit and which keys to change;
# the full record (68 bytes) holds fewer.
source "$(dirname "$0")/lib.sh"
CFG="$SRC/configs/benchmark.ini"
for n in 50000 75000 100000 125000 150000 175000 200000; do
  "$PLATFORM" --config "$CFG" --set scenario.particles=$n --set run.steps=2 --no-software -q \
    --report "$WORK/b$n.json" >/dev/null 2>"$WORK/b$n.err" || fail "$n particles on one board: $(cat "$WORK/b$n.err")"
  [ "$(json_num "$WORK/b$n.json" boards)" = 1 ] || fail "$n: not one board"
  [ "$(json_num "$WORK/b$n.json" sram_record_bytes)" = 34 ] || fail "$n: the record is not 34 bytes"
  [ "$(json_num "$WORK/b$n.json" particles)" = "$n" ] || fail "$n: particles lost in two steps"
done
[ "$(json_num "$WORK/b200000.json" columns)" = 1905 ] || fail "200,000 particles: $(json_num "$WORK/b200000.json" columns) columns, want 1905"
pass "the benchmark at 50,000 .. 200,000 particles runs on one board (1905 columns at 200,000)"
if "$PLATFORM" --config "$CFG" --set scenario.particles=202000 --set run.steps=2 --no-software -q \
  >/dev/null 2>"$WORK/over.err"; then fail "202,000 particles accepted on one board"; fi
grep -q "need about 1924 columns" "$WORK/over.err" && grep -q "the SRAM holds 1922" "$WORK/over.err" &&
  grep -q "about 201810 particles fit" "$WORK/over.err" && grep -q "more platform.boards" "$WORK/over.err" ||
  fail "the refusal does not say what fits and which key to change: $(cat "$WORK/over.err")"
if "$PLATFORM" --config "$CFG" --set scenario.particles=125000 --set fpga.record_layout=full \
  --set fpga.slot_policy=first --set run.steps=2 --no-software -q >/dev/null 2>"$WORK/full.err"; then
  fail "125,000 particles of the full record accepted on one board"
fi
grep -q "68 bytes of the full record" "$WORK/full.err" || fail "message: $(cat "$WORK/full.err")"
pass "past the SRAM's column areas refused before the run: $(head -c 160 "$WORK/over.err")..."
