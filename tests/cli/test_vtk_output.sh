# Particle and contact output for ParaView: --vtk-every N --vtk-dir DIR
# writes the initial state and every N-th step as legacy-VTK poly data plus .pvd collections;
# read back: the point count is the particle count, every data array has one value per point,
# the positions lie in the domain, the collections list every file with increasing times. Each
# contacts file has the particles file's points, one line per touching contact (as many as the
# slots the particles file counts, halved: each contact is held by both discs; after one step
# as many as the force update found, the report's work.touching halved), the overlap of each
# line equals one diameter less the distance of its endpoints, and the forces are finite, the
# normal force positive where the discs overlap. With --debugger the float reference's
# particles and contacts are written beside them.
source "$(dirname "$0")/lib.sh"
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=10 --vtk-every 5 --vtk-dir "$WORK/vtk" \
  --debugger "$WORK/dbg.csv" -q --no-software --report "$WORK/r.json" >/dev/null
n=$(json_num "$WORK/r.json" particles)
# A touching candidate refused for want of a slot would leave a contact held by one disc only.
[ "$(json_num "$WORK/r.json" slot_overflows_touching)" = 0 ] || fail "this test assumes every contact in two slots"

# check_particles FILE ARRAYS: the particles file's structure.
check_particles() {
  awk -v n="$n" -v want="$2" '
    /^POINTS/ { if ($2 != n) { print "POINTS " $2 " != " n; bad = 1 }; mode = "p"; left = n; next }
    /^VERTICES/ { mode = "v"; left = n; next }
    /^POINT_DATA/ { if ($2 != n) { print "POINT_DATA " $2; bad = 1 }; next }
    /^(VECTORS|SCALARS)/ { if (mode != "" && left != 0) { print "short block before " $2; bad = 1 }; mode = "d"; left = n; arrays++; next }
    /^LOOKUP_TABLE/ { next }
    mode == "p" && left > 0 { left--; if ($1 < 0 || $1 > 1e4 || $2 < 0 || $2 > 1e4) { print "point outside: " $0; bad = 1 }; next }
    mode != "" && left > 0 { left--; next }
    END { if (left != 0) { print "short last block"; bad = 1 }
          if (arrays != want) { print arrays " arrays, want " want; bad = 1 }; exit bad }' "$1" || fail "$1 is malformed"
}
# check_contacts PARTICLES CONTACTS: prints the line count and the slot count of the particles
# file (0 if it has no contacts array); fails on a malformed file. The platform's normal force
# is the one its force update stored at the step's starting positions, the overlap is measured
# at the written ones: a contact that had just begun (an overlap too small to give a force in
# 16 bits) shows 0 N at the larger overlap one step later. So the force is required positive at
# every overlap only if $ALL_PUSH = 1, else on 99 % of them.
ALL_PUSH=1
check_contacts() {
  cmp -s <(sed -n '/^POINTS/,/^VERTICES/p' "$1" | sed '$d') <(sed -n '/^POINTS/,/^LINES/p' "$2" | sed '$d') ||
    fail "$2: its points are not the particles of $1"
  awk -v n="$n" -v all_push="$ALL_PUSH" '
    FNR == 1 { file++ }
    file == 1 && /^SCALARS/ { arr = $2; next }
    file == 1 && /^(VECTORS|POINT_DATA)/ { arr = ""; next }
    file == 1 && arr == "contacts" && $1 ~ /^[0-9]+$/ { slots += $1 }
    file == 1 && arr == "radius" && $1 ~ /^[0-9.e-]+$/ { d = 2 * $1 }
    file == 2 && /^POINTS/ { mode = "p"; i = 0; next }
    file == 2 && /^LINES/ { mode = "l"; lines = $2; if ($3 != 3 * $2) { print "LINES size"; bad = 1 }; j = 0; next }
    file == 2 && /^CELL_DATA/ { if ($2 != lines) { print "CELL_DATA " $2 " != " lines; bad = 1 }; mode = ""; next }
    file == 2 && /^SCALARS/ { mode = $2; k = 0; arrays++; next }
    file == 2 && /^LOOKUP_TABLE/ { next }
    file == 2 && mode == "p" { px[i] = $1; py[i] = $2; i++; next }
    file == 2 && mode == "l" { if ($1 != 2 || $2 >= n || $3 >= n || $2 == $3) { print "bad line " $0; bad = 1 }
                               a[j] = $2; b[j] = $3; j++; next }
    file == 2 && mode != "" { v[mode, k++] = $1 }
    END {
      if (arrays != 5) { print arrays " cell arrays, want 5"; bad = 1 }
      for (j = 0; j < lines; j++) {
        fn = v["normal_force", j]; fs = v["shear_force", j]; ov = v["overlap", j]
        if (fn !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || fs !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || ov !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) {
          print "not finite: " fn " " fs " " ov; bad = 1; continue }
        if (fn < 0 || (all_push && ov > 0 && fn <= 0)) { print "line " j ": normal force " fn " at overlap " ov; bad = 1 }
        if (ov > 0) { over++; push += fn > 0 }
        dist = sqrt((px[a[j]] - px[b[j]]) ^ 2 + (py[a[j]] - py[b[j]]) ^ 2)
        if ((d - dist - ov) ^ 2 > 1e-12) { print "line " j ": overlap " ov " but endpoints " dist " apart"; bad = 1 }
      }
      if (push < 0.99 * over) { print push " of " over " overlapping lines push"; bad = 1 }
      print lines, slots; exit bad }' "$1" "$2" || fail "$2 is malformed"
}

for s in 0 5 10; do
  p=$(printf "$WORK/vtk/step_%08d.vtk" $s)
  c=$(printf "$WORK/vtk/contacts_%08d.vtk" $s)
  rp=$(printf "$WORK/vtk/reference_step_%08d.vtk" $s)
  rc=$(printf "$WORK/vtk/reference_contacts_%08d.vtk" $s)
  for f in "$p" "$c" "$rp" "$rc"; do [ -f "$f" ] || fail "missing $f"; done
  check_particles "$p" 9
  check_particles "$rp" 5
  read -r lines slots <<<"$(check_contacts "$p" "$c")"
  [ $((2 * lines)) -eq "$slots" ] || fail "step $s: $lines lines, but the discs hold $slots slots"
  read -r rlines _ <<<"$(check_contacts "$rp" "$rc")"
  [ "$s" = 0 ] || [ "$lines" -gt 0 ] && [ "$rlines" -gt 0 ] || [ "$s" = 0 ] || fail "step $s: no contacts"
  echo "step $s: $lines platform contacts, $rlines reference contacts"
done
for c in particles contacts reference_particles reference_contacts; do
  [ "$(grep -c '<DataSet' "$WORK/vtk/$c.pvd")" -eq 3 ] || fail "$c.pvd should list 3 files"
  awk -F'"' '/<DataSet/ { if ($2 + 0 < last) exit 1; last = $2 + 0 }' "$WORK/vtk/$c.pvd" || fail "$c.pvd: times not increasing"
done
ls "$WORK/vtk" | grep -q '\.tmp$' && fail "a .tmp file was left"
pass "VTK output: 3 steps of $n particles and their contacts, platform and reference, and 4 collections"

# Step 20 of a busy assembly: the lines are the contacts its force update found (work.touching
# after 20 steps less after 19; each contact is evaluated from both sides).
for steps in 19 20; do
  "$PLATFORM" --config "$SRC/tests/configs/dense.ini" --set run.steps=$steps --vtk-every 20 --vtk-dir "$WORK/dense" \
    -q --no-software --report "$WORK/dense$steps.json" >/dev/null
done
n=$(json_num "$WORK/dense20.json" particles)
ALL_PUSH=0  # a few contacts just begun
touching=$(( $(json_in "$WORK/dense20.json" work touching) - $(json_in "$WORK/dense19.json" work touching) ))
[ "$(json_num "$WORK/dense20.json" slot_overflows_touching)" = 0 ] || fail "dense: touching slot overflows"
read -r lines slots <<<"$(check_contacts "$WORK/dense/step_00000020.vtk" "$WORK/dense/contacts_00000020.vtk")"
[ "$lines" -gt 100 ] && [ $((2 * lines)) -eq "$touching" ] ||
  fail "dense, step 20: $lines lines, the force update found $touching / 2"
pass "step 20 of tests/configs/dense.ini: $lines lines = its $touching touching evaluations / 2"

# Two boards with --debugger: the same files (the debugger used to replace the boards' VTK hook,
# leaving only step 0), and the platform's contacts as with one board.
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=10 --set platform.boards=2 --vtk-every 5 \
  --vtk-dir "$WORK/vtk2" --debugger "$WORK/dbg2.csv" -q --no-software >/dev/null
for f in step_00000010.vtk contacts_00000010.vtk reference_contacts_00000010.vtk; do
  cmp -s <(sed 1,2d "$WORK/vtk/$f") <(sed 1,2d "$WORK/vtk2/$f") || fail "two boards: $f differs from one board's"
done
pass "two boards with --debugger: the same particles and contacts as one board"
