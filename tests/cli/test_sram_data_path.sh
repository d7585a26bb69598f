# The particles' bytes go through the modelled memories and buses (docs/architecture.md, "Where
# a particle's bytes are"): a bit flipped in a stored record changes the run from the next step on
# and not before; a bit flipped past a column's records changes nothing; a byte of an edge column
# corrupted on its way to the neighbour board changes the neighbour's particles first (the sender's
# own copy is intact), proving the boards compute on what the exchange delivered; the paper's
# 34-byte record carries the whole state: the full layout gives the same physics.
source "$(dirname "$0")/lib.sh"
run() { "$PLATFORM" --no-software --set scenario.particles=2000 "$@"; }

# 1. A stored bit: byte 13 of a record is a velocity's upper byte (vy in the paper record,
# docs/record-layout.md); column 0 is the first column area after the two halo areas (bank 0, one
# column area in).
col=$(run --set run.steps=1 --dump-sram 0:0:16 | sed -n 's/.*(paper record, \([0-9]*\) bytes).*/\1/p')
[ -n "$col" ] || fail "--dump-sram names no record layout"
area=$((128 * col))  # fpga.bram_capacity records
run --set run.steps=12 --debugger "$WORK/clean.csv" -q --state-out "$WORK/clean.txt"
run --set run.steps=12 --debugger "$WORK/fault.csv" --state-out "$WORK/fault.txt" \
  --inject-fault bank=0,offset=$((area + 13)),bit=6,step=5 > "$WORK/fault.out"
grep -q "^fault: board 0 bank 0 byte $((area + 13)) bit 6 after step 5: column 0 record 0 (particle [0-9]*), field vy bit 14" "$WORK/fault.out" ||
  fail "the fault's description: $(grep '^fault' "$WORK/fault.out")"
cmp -s "$WORK/clean.txt" "$WORK/fault.txt" && fail "a flipped vy bit in SRAM changed nothing"
# The debugger's rows (one per step, after the header) agree up to step 4. The row of step 5 is
# taken at the boundary where the bit flips, from the bytes the SRAM holds then (the debugger
# reads the memories, not the engine's copy): it shows the flip; step 6 computes with it.
for s in 1 2 3 4; do
  [ "$(sed -n "$((s + 1))p" "$WORK/clean.csv")" = "$(sed -n "$((s + 1))p" "$WORK/fault.csv")" ] ||
    fail "the run changed at step $s, before the fault (after step 5)"
done
[ "$(sed -n 6p "$WORK/clean.csv")" != "$(sed -n 6p "$WORK/fault.csv")" ] ||
  fail "the debugger's row of step 5 does not show the bit flipped in SRAM at that boundary (does it read the engine instead of the memory?)"
[ "$(sed -n 7p "$WORK/clean.csv")" != "$(sed -n 7p "$WORK/fault.csv")" ] || fail "step 6 did not see the flipped bit"
pass "a flipped vy bit of a stored record shows in the debugger at its boundary and changes the run from the next step on"

# 1b. A block-RAM bit: byte 1 of slot 2's first record is x's upper byte (16-bit words in the
# order of sc_models/engine/record.hpp), flipped when step 5 loads a column into the slot: the
# debugger's rows agree up to step 4 and part in step 5; an identity word changes nothing.
run --set run.steps=12 --debugger "$WORK/bram.csv" --state-out "$WORK/bram.txt" \
  --inject-fault bram=2,offset=1,bit=3,step=5 > "$WORK/bram.out"
grep -q "^fault: board 0 block RAM 2 byte 1 bit 3 in step 5: column [0-9]* record 0 (particle [0-9]*), field x bit 11" "$WORK/bram.out" ||
  fail "the block-RAM fault's description: $(grep '^fault' "$WORK/bram.out")"
for s in 1 2 3 4; do
  [ "$(sed -n "$((s + 1))p" "$WORK/clean.csv")" = "$(sed -n "$((s + 1))p" "$WORK/bram.csv")" ] ||
    fail "the run changed at step $s, before the block-RAM fault (step 5)"
done
[ "$(sed -n 6p "$WORK/clean.csv")" != "$(sed -n 6p "$WORK/bram.csv")" ] || fail "step 5 did not compute with the flipped block-RAM bit"
run --set run.steps=12 -q --state-out "$WORK/bram-id.txt" --inject-fault bram=1,offset=20,bit=0,step=5
cmp -s "$WORK/clean.txt" "$WORK/bram-id.txt" || fail "a flipped identity bit in block RAM changed the run"
out=$(run --set run.steps=12 --inject-fault bram=0,offset=99999,bit=0,step=5 2>&1) && fail "block-RAM offset 99999 accepted"
echo "$out" | grep -q "offset=99999 in a block RAM: allowed: 0 .. 8191 (fpga.bram_capacity records of 64 bytes)" || fail "message: $out"
out=$(run --set run.steps=12 --inject-fault bram=6,offset=0,bit=0,step=5 2>&1) && fail "bram=6 accepted"
echo "$out" | grep -q "bram= '6': allowed: 0 .. 5" || fail "message: $out"
pass "a flipped block-RAM bit changes the step it is loaded in; an identity word changes nothing; bad slots and offsets refused"

# 2. Past the column's records (the area's last record slot; the column holds fewer): no effect.
run --set run.steps=12 -q --state-out "$WORK/past.txt" --inject-fault bank=0,offset=$((2 * area - 1)),bit=0,step=5
cmp -s "$WORK/clean.txt" "$WORK/past.txt" || fail "a bit flipped past the column's records changed the run"
run --set run.steps=12 --inject-fault bank=0,offset=$((2 * area - 1)),bit=0,step=5 | grep -q "past its records (no effect)" ||
  fail "a fault past the records is not reported as without effect"
pass "a bit flipped past the records changes nothing, and the report says so"

# 3. In flight: board 0's right edge column on its way to board 1, step 5, on a dense packing
# (tests/configs/dense.ini: contacts across the board boundary from the start). Byte 5 of a
# record holds x's upper bits (paper record). Run to step 6: the neighbour's particles have
# changed, the hit particle (board 0's own copy) has not.
dense=(--config "$SRC/tests/configs/dense.ini" --no-software --set platform.boards=2 --set run.steps=6)
"$PLATFORM" "${dense[@]}" -q --state-out "$WORK/two.txt"
changed=0
for r in 0 3 6 9 12 15 18 21 24 27 30; do
  out=$("$PLATFORM" "${dense[@]}" --state-out "$WORK/hit.txt" --inject-fault exchange=0.right,offset=$((r * col + 5)),bit=0,step=5)
  id=$(echo "$out" | sed -n 's/^fault: edge column board 0 sends right in step 5.*record [0-9]* (particle \([0-9]*\)), field x bit.*/\1/p')
  [ -n "$id" ] || fail "in-flight fault not described: $(echo "$out" | grep '^fault')"
  [ "$(grep "^$id " "$WORK/two.txt")" = "$(grep "^$id " "$WORK/hit.txt")" ] ||
    fail "particle $id changed on its own board one step after its edge copy was corrupted in flight"
  if ! cmp -s "$WORK/two.txt" "$WORK/hit.txt"; then changed=1; break; fi
done
[ $changed = 1 ] || fail "corrupting an edge column in flight never changed the neighbour board's physics"
pass "an edge column corrupted in flight changes the neighbour's particles (record $r, particle $id intact)"
# Bad specifications are refused before the run, naming the key and the range.
out=$("$PLATFORM" "${dense[@]}" --inject-fault exchange=1.right,offset=0,bit=0,step=2 2>&1) && fail "exchange=1.right accepted with 2 boards"
echo "$out" | grep -q "no neighbour on that side; allowed: 0.right .. 0.right, 1.left .. 1.left" || fail "message: $out"
out=$(run --inject-fault bank=9,offset=0,bit=0,step=2 2>&1) && fail "bank=9 accepted"
echo "$out" | grep -q "bank= '9': allowed: 0 .. 3" || fail "message: $out"
out=$(run --inject-fault bank=0,offset=0,bit=8,step=2 2>&1) && fail "bit=8 accepted"
echo "$out" | grep -q "bit= '8': allowed: 0 .. 7" || fail "message: $out"
pass "bad fault specifications are refused with the key and its range"

# 4. The paper's record: 34 bytes that hold everything the next step reads. The full layout
# (every field, whole neighbour ids) under the same slot policy gives the same physics: positions,
# velocities, angles, spins, every slot's neighbour tag and shear force; only what the paper
# record does not carry (the force sums, each contact's normal force) reads back as zero.
run --set run.steps=12 -q --state-out "$WORK/paper.txt" --report "$WORK/paper.json"
run --set run.steps=12 -q --set fpga.record_layout=full --state-out "$WORK/full.txt" --report "$WORK/full.json"
[ "$(json_num "$WORK/paper.json" sram_record_bytes)" = 34 ] || fail "the paper record is not 34 bytes"
[ "$(json_num "$WORK/full.json" sram_record_bytes)" = 60 ] || fail "the full record of 2000 particles is not 60 bytes"
carried() {  # id type y theta vx vy w, then per slot the neighbour's tag and the shear force (a
  # slot of tag 0 and no shear force is the paper record's empty slot: the same to the next step)
  awk '$1 ~ /^[0-9]+$/ { l = $1 " " $2 " " $3 " " $4 " " $5 " " $6 " " $7
         for (i = 11; i <= NF; i++) { split(substr($i, 2), f, ":"); if (f[1] % 256 || f[4]) l = l " " (f[1] % 256) ":" f[4] }
         print l; next } $1 == "x" || $1 == "step" || $1 == "boundaries" { print }' "$1"
}
cmp -s <(carried "$WORK/paper.txt") <(carried "$WORK/full.txt") || fail "the paper record's physics differs from the full layout's"
awk '$1 ~ /^[0-9]+$/ { if ($8 != 0 || $9 != 0 || $10 != 0) bad = 1; for (i = 11; i <= NF; i++) { split($i, f, ":"); if (f[3] != 0) bad = 1 } }
     END { exit bad }' "$WORK/paper.txt" || fail "the paper record read back a force sum or a normal force"
awk '$1 ~ /^[0-9]+$/ && ($8 != 0 || $9 != 0) {n++} END {exit !(n > 0)}' "$WORK/full.txt" || fail "the full layout carries no force sum"
awk '$1 ~ /^[0-9]+$/ && NF > 10 {n++} END {exit !(n > 0)}' "$WORK/paper.txt" || fail "the paper record carried no contact"
cmp -s "$WORK/paper.txt" "$WORK/full.txt" && fail "the comparison cannot tell the layouts apart"
pass "paper: 34 bytes, the full layout's physics to the bit; force sums and normal forces not carried"
