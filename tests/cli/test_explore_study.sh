# The balanced-CCU and knee searches: on a synthetic table where the
# answer is known by construction, on the CCU study's own measured table, and --binding's knee
# checked against its per-point results.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
# Synthetic: contact check C/n against a movement+interface time mi; balanced = ceil(C/mi).
cat > "$WORK/t.csv" <<'T'
M,population,mi_us,eq8_us,cc1_us,cc2_us,cc3_us,cc4_us,cc5_us,cc6_us,cc7_us,cc8_us,balanced
10,10,50,0,40,20,13.3,10,8,6.7,5.7,5,0
20,20,50,0,200,100,66.7,50,40,33.3,28.6,25,0
30,30,50,0,350,175,116.7,87.5,70,58.3,50,43.75,0
40,40,50,0,500,250,166.7,125,100,83.3,71.4,62.5,0
T
got=$("$EXPLORE" --balance-table "$WORK/t.csv" | tr '\n' ' ')
[ "$got" = "M=10 balanced_ccus=1 M=20 balanced_ccus=4 M=30 balanced_ccus=7 M=40 balanced_ccus=0 " ] ||
  fail "balanced counts on the synthetic table: $got"
# The study on a shortened run: ten column populations, measured populations equal M, balanced
# counts agree with the table's own columns and never fall as M grows (0, none of the eight
# counts balances, ranks above 8: with the N^2 checks of section 4.3.2, M = 250 needs nine units).
"$EXPLORE" --study ccu --out "$WORK/study" --steps 1 -q || fail "study failed"
f="$WORK/study/fig9.csv"
[ "$(wc -l < "$f")" -eq 11 ] || fail "fig9.csv should have ten rows"
awk -F, 'NR > 1 && ($1 != $2 + 0) {exit 1}' "$f" || fail "columns do not hold M particles: $(cut -d, -f1,2 "$f")"
awk -F, 'NR > 1 {b = 0; for (n = 1; n <= 8; n++) if ($(4 + n) <= $3) {b = n; break}
          if (b != $13) exit 1; if (b == 0) b = 9; if (b < prev) exit 2; prev = b}' "$f" ||
  fail "balanced column inconsistent (0: more than eight CCUs): $(cat "$f")"
[ -s "$WORK/study/fig9.png" ] && [ -s "$WORK/study/fig9.svg" ] || fail "no plot"
# Both pair counts of the contact check (fpga.cc_pairs, section 4.3.2) are measured: the
# configured one (the default, ordered) gives ccN_s; the ordered count takes longer everywhere.
head -1 "$f" | grep -q '^M,population,mi_s,eq8_s,cc1_s,.*,balanced,ordered_cc1_s,.*,ordered_cc8_s,unordered_cc1_s,.*,unordered_cc8_s$' ||
  fail "fig9.csv lacks the ordered and unordered columns: $(head -1 "$f")"
awk -F, 'NR > 1 {for (n = 1; n <= 8; n++) {if ($(4 + n) != $(13 + n)) exit 1; if (!($(13 + n) > $(21 + n))) exit 2}}' "$f" ||
  fail "ccN_s should be the ordered count's and exceed the unordered one's: $(cat "$f")"
"$EXPLORE" --study ccu --out "$WORK/study-u" --steps 1 -q --set fpga.cc_pairs=unordered || fail "study (unordered) failed"
awk -F, 'NR > 1 {for (n = 1; n <= 8; n++) if ($(4 + n) != $(21 + n)) exit 1}' "$WORK/study-u/fig9.csv" ||
  fail "with fpga.cc_pairs = unordered, ccN_s should be the unordered count's"
cmp -s <(cut -d, -f14- "$f") <(cut -d, -f14- "$WORK/study-u/fig9.csv") ||
  fail "the ordered and unordered columns should not depend on the configured count"
# --binding: the knee is the smallest n such that no larger count is 1 % faster.
"$EXPLORE" --config "$SRC/tests/configs/dense.ini" --binding --max-ccus 8 --steps 4 --out "$WORK/bind" > "$WORK/bind.txt" ||
  fail "--binding failed"
cat "$WORK/bind.txt"
knee=$(sed -n 's/^knee: \([0-9]*\) CCUs.*/\1/p' "$WORK/bind.txt")
want=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "time_per_step_s") c = i} NR > 1 {t[NR - 1] = $c; n = NR - 1} END {for (i = 1; i <= n; i++) {ok = 1; for (m = i + 1; m <= n; m++) if (t[m] < 0.99 * t[i]) ok = 0; if (ok) {print i; exit}}}' "$WORK/bind/results.csv")
[ -n "$knee" ] && [ "$knee" = "$want" ] || fail "knee $knee, results.csv says $want"
[ "$knee" -gt 1 ] || fail "dense.ini is contact-check bound with one CCU; the knee must be above 1"
grep -q "binding unit at fpga.ccus=" "$WORK/bind.txt" || fail "no binding unit for the configured count"
pass "balanced-CCU search, study table, binding knee"
