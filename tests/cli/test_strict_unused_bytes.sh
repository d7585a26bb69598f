# --strict refuses an SRAM fault on the unused bytes of a column area before the run
# (docs/robustness.md, "Faults in the data path"): a byte past the records the column holds when
# the fault lands is never read. For the faults that land first (the earliest SRAM fault step, no
# exchange or block-RAM fault up to it) the count is known before the run: the functional engine
# runs to that step first. Later faults, and a restarted run's, are reported after the run as past
# their column's records.
source "$(dirname "$0")/lib.sh"
S=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --no-software -q)
# Column 0's area and its record count after step 3 (the dump reads the SRAM after the run).
"$PLATFORM" "${S[@]}" --set run.steps=3 --outdir dump --dump-column 0:0 >dump.txt
line=$(head -1 dump.txt)
read -r n bank start < <(echo "$line" | sed -n 's/.*: \([0-9]*\) records at bank \([0-9]*\) bytes \([0-9]*\) .*/\1 \2 \3/p')
[ -n "$n" ] || fail "no column dump: $line"
rb=34  # the paper record (docs/record-layout.md)
past=$((start + n * rb + 5))  # a byte of record n: past the column's records
live=$((start + (n - 1) * rb + 5))  # a byte of its last record
# The byte past the records, --strict: refused before the run, nothing written.
set +e; "$PLATFORM" "${S[@]}" --set run.steps=6 --strict --inject-fault bank=$bank,offset=$past,bit=2,step=3 \
  --report r.json 2>err; rc=$?; set -e
[ $rc -eq 2 ] || fail "a fault past column 0's $n records with --strict: exit $rc, want 2: $(cat err)"
grep -q "record $n of column 0's area, which holds $n records after step 3" err ||
  fail "the refusal does not name the record and the count: $(cat err)"
[ ! -e r.json ] && [ ! -e runs ] || fail "a refused run wrote files"
pass "past the records, --strict: $(cat err)"
# Without --strict: run and reported as past its records.
"$PLATFORM" "${S[@]}" --set run.steps=6 --inject-fault bank=$bank,offset=$past,bit=2,step=3 --report r.json
grep -q '"record": null' r.json || fail "the report does not say the fault hit no record"
# The last record's byte: not refused, and read by the hardware.
set +e; "$PLATFORM" "${S[@]}" --set run.steps=6 --strict --inject-fault bank=$bank,offset=$live,bit=2,step=3 \
  --report r2.json 2>err; rc=$?; set -e
[ $rc -eq 0 ] || [ $rc -eq 3 ] || fail "a fault on column 0's last record with --strict: exit $rc: $(cat err)"
grep -q "\"record\": $((n - 1))," r2.json || fail "the fault on the last record: $(grep -A12 '"faults"' r2.json)"
pass "a byte of the last record, --strict: run (exit $rc)"
# A later fault (after an earlier one, which may have changed the run): not known before the
# run; reported after it.
set +e; "$PLATFORM" "${S[@]}" --set run.steps=6 --strict --inject-fault bank=$bank,offset=$live,bit=2,step=2 \
  --inject-fault bank=$bank,offset=$((start + 127 * rb)),bit=2,step=4 --report r3.json 2>err; rc=$?; set -e
[ $rc -eq 0 ] || [ $rc -eq 3 ] || fail "a later fault past the records: exit $rc: $(cat err)"
[ "$(grep -c '"record": null' r3.json)" -eq 1 ] || fail "the later fault is not reported as hitting no record"
pass "a later fault past the records, --strict: run, reported as past them"
# A restarted run: its engine state is the checkpoint's, so the count is not known before the run;
# reported after it.
"$PLATFORM" "${S[@]}" --set run.steps=6 --checkpoint-every 2 --checkpoint-dir ck --outdir first
set +e; "$PLATFORM" --restart ck/checkpoint-000000002.ckpt --no-software -q --strict \
  --inject-fault bank=$bank,offset=$((start + 127 * rb)),bit=2,step=3 --report r4.json 2>err; rc=$?; set -e
[ $rc -eq 0 ] || [ $rc -eq 3 ] || fail "a restarted run's fault past the records: exit $rc: $(cat err)"
grep -q '"record": null' r4.json || fail "the restarted run's fault is not reported as hitting no record"
pass "a restarted run's fault past the records, --strict: run, reported as past them"
