# Particle output for ParaView (issue 6, section 4): --vtk-every N --vtk-dir DIR writes the
# initial state and every N-th step as legacy-VTK poly data plus a .pvd collection; read back:
# the point count is the particle count, every data array has one value per point, the
# positions lie in the domain, and the collection lists every file with increasing times.
source "$(dirname "$0")/lib.sh"
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=10 --vtk-every 5 --vtk-dir "$WORK/vtk" \
  -q --no-software --report "$WORK/r.json" >/dev/null
n=$(json_num "$WORK/r.json" particles)
for s in 0 5 10; do
  f=$(printf "$WORK/vtk/step_%08d.vtk" $s)
  [ -f "$f" ] || fail "missing $f"
  awk -v n="$n" '
    /^POINTS/ { if ($2 != n) { print "POINTS " $2 " != " n; bad = 1 }; mode = "p"; left = n; next }
    /^VERTICES/ { mode = "v"; left = n; next }
    /^POINT_DATA/ { if ($2 != n) { print "POINT_DATA " $2; bad = 1 }; next }
    /^(VECTORS|SCALARS)/ { if (mode != "" && left != 0) { print "short block before " $2; bad = 1 }; mode = "d"; left = n; arrays++; next }
    /^LOOKUP_TABLE/ { next }
    mode == "p" && left > 0 { left--; if ($1 < 0 || $1 > 1e4 || $2 < 0 || $2 > 1e4) { print "point outside: " $0; bad = 1 }; next }
    mode != "" && left > 0 { left--; next }
    END { if (left != 0) { print "short last block"; bad = 1 }
          if (arrays != 7) { print arrays " arrays, want 7"; bad = 1 }; exit bad }' "$f" || fail "$f is malformed"
done
[ "$(grep -c '<DataSet' "$WORK/vtk/particles.pvd")" -eq 3 ] || fail "the collection should list 3 files"
awk -F'"' '/<DataSet/ { if ($2 + 0 < last) exit 1; last = $2 + 0 }' "$WORK/vtk/particles.pvd" || fail "times not increasing"
ls "$WORK/vtk" | grep -q '\.tmp$' && fail "a .tmp file was left"
pass "VTK output: 3 files of $n particles and a collection"
