# The contact-slot study (dem_explore --study slots, docs/results.md "Contact slots") on a shrunken
# run: 60 discs, 60 steps, 16-bit words, slots 2 and 10 (two slots overflow on the deposit).
# Checks the CSV's columns, that every configuration (scenario x slots x policy) is present with
# three runs, that `first` displaces nothing, that ten slots overflow less than two, that without
# overflows both policies give the same figures (but the cost), that the fit flag is the resource
# model's, and that --jobs 1 and --jobs 2 give byte-identical results.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
args=(--study slots --slots 2,10 --bits 16 --particles 60 --steps 60 -q)
"$EXPLORE" "${args[@]}" --jobs 2 --out "$WORK/s2" || fail "study failed (--jobs 2)"
"$EXPLORE" "${args[@]}" --jobs 1 --out "$WORK/s1" || fail "study failed (--jobs 1)"
f="$WORK/s2/slots.csv"
head -1 "$f" | grep -q '^scenario,bits,slots,policy,runs,mean_pos_diff_d,max_pos_diff_d,contacts_ratio,slot_overflows,touching_overflows,slot_replacements,touching_replacements,touching_lost,lost_particles,saturations,time_per_step_s,slices,slices_ccus,entries_per_particle,brams,bram_bits,fits,priced_capacity,hw_compression_step,sw_compression_step,hw_compression_depth,sw_compression_depth,hw_rebound_ke,sw_rebound_ke,hw_pile_height_d,sw_pile_height_d,bulk_max_rel_diff_pct,bulk_within_1pct$' ||
  fail "unexpected header: $(head -1 "$f")"
[ "$(wc -l < "$f")" -eq 9 ] || fail "want 8 rows (2 scenarios x 2 slot counts x 2 policies): $(cat "$f")"
got=$(awk -F, 'NR > 1 {printf "%s:%s:%s:%s ", $1, $2, $3, $4}' "$f")
want="implosion:16:2:first implosion:16:2:nearest implosion:16:10:first implosion:16:10:nearest deposit:16:2:first deposit:16:2:nearest deposit:16:10:first deposit:16:10:nearest "
[ "$got" = "$want" ] || fail "configurations: $got"
awk -F, 'NR > 1 && ($5 != 3 || $32 == "" || $16 <= 0) {exit 1}' "$f" || fail "every row: three runs, a bulk difference, a time per step"
awk -F, 'NR > 1 && $4 == "first" && ($11 != 0 || $12 != 0) {exit 1}' "$f" || fail "the first policy displaced contacts"
awk -F, 'NR > 1 && $13 != $10 + $12 {exit 1}' "$f" || fail "touching_lost is not refused + displaced true contacts"
awk -F, 'NR > 1 && $22 != (($17 <= 19200 && $20 <= 160) ? 1 : 0) {exit 1}' "$f" || fail "fit flag is not the resource model's"
# The deposit overflows two slots within the run: ten overflow less, and `nearest` displaces. The
# implosion's discs have not met yet (no overflow): there both policies give the same results.
o2=$(awk -F, '$1 == "deposit" && $3 == 2 && $4 == "first" {print $9}' "$f")
o10=$(awk -F, '$1 == "deposit" && $3 == 10 && $4 == "first" {print $9}' "$f")
r2=$(awk -F, '$1 == "deposit" && $3 == 2 && $4 == "nearest" {print $11}' "$f")
lt 0 "$o2" && lt "$o10" "$o2" || fail "deposit: overflows with 2 slots ($o2) not above 10 slots ($o10)"
lt 0 "$r2" || fail "deposit: nearest with 2 slots displaced nothing"
echo "deposit: overflows 2 slots $o2, 10 slots $o10; displaced with nearest, 2 slots: $r2"
for n in 2 10; do
  a=$(awk -F, -v n=$n '$1 == "implosion" && $3 == n && $4 == "first" {$4 = ""; $19 = ""; $20 = ""; $21 = ""; $22 = ""; $17 = ""; $18 = ""; print}' "$f")
  b=$(awk -F, -v n=$n '$1 == "implosion" && $3 == n && $4 == "nearest" {$4 = ""; $19 = ""; $20 = ""; $21 = ""; $22 = ""; $17 = ""; $18 = ""; print}' "$f")
  [ -n "$a" ] && [ "$a" = "$b" ] || fail "implosion, $n slots, no overflow: first and nearest differ: $a / $b"
  [ "$(awk -F, -v n=$n '$1 == "implosion" && $3 == n {s += $9} END {print s}' "$f")" = 0 ] ||
    fail "implosion, $n slots: overflows (the comparison assumes none)"
done
# Entries per particle (sc_models/engine/record.hpp): 2 slots 2 (first and nearest); 10 slots 3
# (first) and 4 (nearest, 42 words + 10 x 11 distance bits > 768 bits).
e=$(awk -F, '$1 == "deposit" {printf "%s:%s:%s ", $3, $4, $19}' "$f")
[ "$e" = "2:first:2 2:nearest:2 10:first:3 10:nearest:4 " ] || fail "entries per particle: $e"
cmp "$WORK/s1/slots.csv" "$WORK/s2/slots.csv" || fail "slots.csv differs between --jobs 1 and --jobs 2"
for d in "$WORK"/s2/points/*/; do
  id=$(basename "$d")
  cmp "$d/debugger.csv" "$WORK/s1/points/$id/debugger.csv" || fail "$id: debugger.csv differs between --jobs 1 and 2"
done
[ -s "$WORK/s2/slots.png" ] && [ -s "$WORK/s2/slots.svg" ] || fail "no plot"
pass "slot study: columns, configurations, counters, fit flag, determinism across --jobs"
