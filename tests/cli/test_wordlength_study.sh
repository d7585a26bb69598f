# The word-length study (dem_explore --study wordlength, docs/results.md "Word length") on a shrunken
# run: 100 discs, 120 steps, word lengths 12, 14 and 20. Checks the CSV's structure, that the
# 12-bit datapath refuses the common (16-bit) stiffness on the implosion (a disc at the benchmark
# speed would move less than one LSB per step, docs/fixed-point.md), that the particle positions
# agree better with the float reference at 20 bits than at 14 on both scenarios, that the fit
# flag is the resource model's (slices <= 19,200 and block RAMs <= 160), and that a second run
# resumes without running anything.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
args=(--study wordlength --bits 12,14,20 --particles 100 --steps 120 --jobs 2 --out "$WORK/wl")
"$EXPLORE" "${args[@]}" -q || fail "study failed"
f="$WORK/wl/wordlength.csv"
head -1 "$f" | grep -q '^scenario,stiffness,bits,pos_frac_bits,vel_frac_bits,lut_bits,kn_Npm,kn_max_Npm,kn_hard_Npm,status,runs,mean_pos_diff_d,max_pos_diff_d,speed_ratio,centroid_diff_d,contacts_ratio,saturations,slot_overflows,touching_overflows,lost_particles,time_per_step_s,slices,brams,bram_bits,fits,hw_compression_step,sw_compression_step,hw_compression_depth,sw_compression_depth,hw_rebound_ke,sw_rebound_ke,hw_pile_height_d,sw_pile_height_d,bulk_max_rel_diff_pct,bulk_within_1pct,note$' ||
  fail "unexpected header: $(head -1 "$f")"
[ "$(wc -l < "$f")" -eq 13 ] || fail "want 12 rows (2 scenarios x 2 stiffnesses x 3 word lengths): $(cat "$f")"
# Q formats scaled as docs/fixed-point.md: positions w-6, velocities w+2, LUT w-6 fraction bits.
awk -F, 'NR > 1 && ($4 != $3 - 6 || $5 != $3 + 2 || $6 != $3 - 6) {exit 1}' "$f" || fail "formats not scaled"
st=$(awk -F, '$1 == "implosion" && $2 == "common" {printf "%s:%s ", $3, $10}' "$f")
[ "$st" = "12:refused 14:ok 20:ok " ] || fail "implosion at the common stiffness: $st"
awk -F, 'NR > 1 && $10 == "ok" && ($11 != 3 || ($2 == "common" && $20 != 0)) {exit 1}' "$f" ||
  fail "every ok row averages three runs; none at the common stiffness loses a particle"
awk -F, 'NR > 1 && $25 != (($22 <= 19200 && $23 <= 160) ? 1 : 0) {exit 1}' "$f" || fail "fit flag is not the resource model's"
fits=$(awk -F, '$1 == "implosion" && $2 == "limit" {printf "%s:%s ", $3, $25}' "$f")
[ "$fits" = "12:1 14:1 20:0 " ] || fail "fits on the XCV2000E (20 bits: a 2^14-entry LUT, 80 block RAMs, too many): $fits"
for s in implosion deposit; do
  p14=$(awk -F, -v s=$s '$1 == s && $2 == "common" && $3 == 14 {print $12}' "$f")
  p20=$(awk -F, -v s=$s '$1 == s && $2 == "common" && $3 == 20 {print $12}' "$f")
  lt "$p20" "$p14" || fail "$s: mean position difference at 20 bits ($p20 d) not below 14 bits ($p14 d)"
  echo "$s: mean position difference 14 bits $p14 d, 20 bits $p20 d"
done
[ -s "$WORK/wl/wordlength.png" ] && [ -s "$WORK/wl/wordlength.svg" ] || fail "no plot"
out=$("$EXPLORE" "${args[@]}" 2>&1 | grep 'points:') || fail "second run failed"
n=$(echo "$out" | sed -n 's/.*: \([0-9]*\) points:.*/\1/p')
echo "$out" | grep -q " 0 run, $n skipped, 0 failed" && [ "${n:-0}" -gt 0 ] || fail "resume ran points again: $out"
pass "word-length study: structure, refusal, accuracy order, fit flag, resume"
