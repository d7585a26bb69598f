# Faults are results (docs/robustness.md, "Faults in the data path"): every injected fault (SRAM,
# exchange, block RAM) is in the JSON report's "faults" (with -q too) and in the summary: where,
# when, the column, record, particle and the field of the record layout's field table it hit,
# whether the hardware read the flipped bit before overwriting it; a fault that cannot fire is
# refused before the run.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
S=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --no-software)
# A byte of column 0's record 2 (column 0 is the first area after the two halo areas in bank 0,
# docs/architecture.md, "SRAM layout"), from the record's size.
"$PLATFORM" "${S[@]}" --set run.steps=1 -q --report size.json
REC=$(json_num size.json sram_record_bytes)
OFF=$((128 * REC + 2 * REC + 4))
field_of() {  # field_of REPORT INDEX KEY: one member of one fault, as JSON
  python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['faults'][int(sys.argv[2])]; print(json.dumps(f[sys.argv[3]]))" "$@"
}
"$PLATFORM" "${S[@]}" --set run.steps=6 -q --threads 1 --report r.json \
  --inject-fault bank=0,offset=$OFF,bit=3,step=5 --inject-fault bank=0,offset=100,bit=1,step=2
[ "$(field_of r.json 0 kind)" = '"sram"' ] && [ "$(field_of r.json 0 injected)" = true ] || fail "fault 0: $(cat r.json | grep -A30 faults)"
[ "$(field_of r.json 0 step)" = 5 ] && [ "$(field_of r.json 0 offset)" = "$OFF" ] || fail "fault 0: where and when"
[ "$(field_of r.json 0 record)" != null ] && [ "$(field_of r.json 0 particle)" != null ] || fail "fault 0: no record"
f=$(field_of r.json 0 field)
[ "$f" != null ] && [ "$(field_of r.json 0 field_bit)" != null ] || fail "fault 0: no field"
[ "$(field_of r.json 0 read_before_overwritten)" = true ] || fail "fault 0 in a live record was not read"
[ "$(field_of r.json 1 column)" = null ] && [ "$(field_of r.json 1 read_before_overwritten)" = false ] ||
  fail "fault 1 outside every column area: $(field_of r.json 1 effect)"
pass "SRAM faults in the report with -q: $f, read; outside every column, never read"
# The summary: one line per fault, and whether it was read.
"$PLATFORM" "${S[@]}" --set run.steps=6 --threads 1 --inject-fault bank=0,offset=$OFF,bit=3,step=5 >sum.txt
grep -q "^fault: board 0 bank 0 byte $OFF bit 3 after step 5: .*field ${f//\"/} .*; read by the hardware" sum.txt ||
  fail "summary: $(grep fault sum.txt)"
pass "summary: $(grep '^fault' sum.txt)"
# Two boards: a fault in flight, and a block-RAM fault.
"$PLATFORM" "${S[@]}" --set run.steps=6 --set platform.boards=2 -q --threads 1 --report x.json \
  --inject-fault exchange=0.right,offset=40,bit=2,step=3 --inject-fault bram=0,offset=2,bit=1,step=2
[ "$(field_of x.json 0 kind)" = '"exchange"' ] && [ "$(field_of x.json 0 injected)" = true ] || fail "exchange fault: $(field_of x.json 0 effect)"
[ "$(field_of x.json 0 read_before_overwritten)" = true ] || fail "the exchange's flipped bit was not read"
[ "$(field_of x.json 1 kind)" = '"bram"' ] && [ "$(field_of x.json 1 injected)" = true ] || fail "bram fault: $(field_of x.json 1 effect)"
pass "exchange and block-RAM faults in the report: $(field_of x.json 0 field), $(field_of x.json 1 field)"
# Faults that cannot fire: before a restart's step, beyond the run, on unused bytes with --strict.
"$PLATFORM" "${S[@]}" --set run.steps=8 -q --checkpoint-every 4 --checkpoint-dir ck
set +e; "$PLATFORM" --restart ck/checkpoint-000000004.ckpt --no-software -q --inject-fault bank=0,offset=$OFF,bit=3,step=2 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "the run restarts after step 4" err || fail "a fault before the restart's step: exit $rc: $(cat err)"
pass "before the restart's step: $(cut -c1-150 err)"
set +e; "$PLATFORM" "${S[@]}" --set run.steps=6 -q --inject-fault bank=0,offset=$OFF,bit=3,step=6 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "allowed: 1 .. 5" err || fail "a fault beyond the run: exit $rc: $(cat err)"
set +e; "$PLATFORM" "${S[@]}" --set run.steps=6 -q --strict --inject-fault bank=0,offset=100,bit=3,step=2 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "lies in no column's area" err || fail "--strict, unused bytes: exit $rc: $(cat err)"
pass "beyond the run and on unused bytes with --strict: refused"
