# The float reference against LAMMPS (docs/reference.md, "Against LAMMPS"): the 2,000-disc
# implosion of tests/configs/lammps.ini, 400 steps, run by the reference (dem_reference) and by
# LAMMPS's gran/hooke/history on the deck dem_reference writes (same initial state, kn, kt, normal
# damping, mu, dt, reflecting walls). Every 50 steps the mean speed and the kinetic energy must
# agree to 1e-4 relative and the contact count to 0.1 % (measured: 2.1e-5, 1.3e-5, identical
# counts). The same deck with kn and kt 0.1 % too stiff must fail the same comparison.
source "$(dirname "$0")/lib.sh"
REF=$(cd "$BUILD" && pwd)/platform/dem_reference
SRC=$(cd "$SRC" && pwd)
LMP=$(command -v lmp) || fail "LAMMPS (lmp) not found (Debian package lammps, scripts/debian-packages.txt)"
CFG="$SRC/tests/configs/lammps.ini"
STEPS=400

# compare REF.csv LAMMPS.txt: exit 0 when every row agrees within the tolerances; prints the
# worst relative differences either way.
compare() {
  awk -v tol_v=1e-4 -v tol_e=1e-4 -v tol_c=1e-3 '
    function rel(a, b) { return (a - b < 0 ? b - a : a - b) / (b < 0 ? -b : (b > 0 ? b : 1)) }
    NR == FNR { if (FNR > 1) { split($0, f, ","); v[f[1]] = f[2]; e[f[1]] = f[3]; c[f[1]] = f[4]; n++ } next }
    FNR > 1 {
      if (!($1 in v)) { print "step " $1 " missing from the reference"; bad = 1; next }
      m++
      dv = rel(v[$1], $2); de = rel(e[$1], $3); dc = rel(c[$1], $4)
      if (dv > wv) wv = dv; if (de > we) we = de; if (dc > wc) wc = dc
      if (dv > tol_v || de > tol_e || dc > tol_c) {
        printf "step %d: mean speed %.9g / %.9g, kinetic %.9g / %.9g, contacts %d / %d\n", $1, v[$1], $2, e[$1], $3, c[$1], $4
        bad = 1
      }
    }
    END {
      if (m != n || m == 0) { print "rows: reference " n ", LAMMPS " m; bad = 1 }
      printf "worst relative difference over %d rows: mean speed %.2e, kinetic %.2e, contacts %.2e\n", m, wv, we, wc
      exit bad
    }' "$1" "$2"
}

cd "$WORK"
"$REF" --config "$CFG" --steps $STEPS --every 50 --measures ref.csv \
  --lammps-data assembly.data --lammps-in in.lammps --lammps-out lammps.txt >/dev/null ||
  fail "dem_reference failed"
[ "$(wc -l <ref.csv)" -eq $((STEPS / 50 + 2)) ] || fail "ref.csv should have $((STEPS / 50 + 1)) rows"
[ "$(grep -c ' 1 1 ' assembly.data)" -eq 2000 ] || fail "assembly.data should hold 2000 discs"
"$LMP" -in in.lammps -log lammps.log -screen none || { tail -n 20 lammps.log >&2; fail "LAMMPS failed"; }
compare ref.csv lammps.txt || fail "the float reference and LAMMPS differ beyond the tolerances"
pass "float reference = LAMMPS gran/hooke/history over $STEPS steps (mean speed, kinetic energy, contacts)"

# Negative control: a stiffness 0.1 % off must be caught by the same comparison.
"$REF" --config "$CFG" --steps $STEPS --every 50 --lammps-data wrong.data --lammps-in wrong.lammps \
  --lammps-out wrong.txt --lammps-kn-factor 1.001 >/dev/null || fail "dem_reference (wrong kn) failed"
grep -q "deliberately wrong" wrong.lammps || fail "the wrong-stiffness deck does not say so"
"$LMP" -in wrong.lammps -log wrong.log -screen none || { tail -n 20 wrong.log >&2; fail "LAMMPS (wrong kn) failed"; }
if compare ref.csv wrong.txt >wrong.cmp; then
  cat wrong.cmp
  fail "a 0.1 % stiffer LAMMPS run passed the comparison: the tolerances cannot tell"
fi
pass "a 0.1 % stiffer LAMMPS run fails it ($(tail -n 1 wrong.cmp))"

# What LAMMPS cannot represent is refused before the run, naming the key.
if "$REF" --config "$CFG" --set physics.local_damping=0.1 --lammps-data x.data --lammps-in x.lammps \
  >/dev/null 2>err.txt; then fail "local damping accepted for the LAMMPS deck"; fi
grep -q "physics.local_damping" err.txt || fail "the refusal does not name physics.local_damping: $(cat err.txt)"
pass "local damping is refused for the LAMMPS deck"
