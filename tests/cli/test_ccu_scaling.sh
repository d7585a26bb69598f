# With a contact-check-bound column, adding contact check units shortens the step until another
# unit binds, and never lengthens it.
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
prev=""
for n in 1 2 3 4 6 8; do
  "$PLATFORM" --config "$cfg" --set fpga.ccus=$n --set run.steps=10 --no-software -q --report "$WORK/r$n.json" >/dev/null
  t=$(json_num "$WORK/r$n.json" time_per_step_s)
  b=$(json_num "$WORK/r$n.json" binding_unit | tr -d '"')
  echo "ccus=$n time_per_step=$t binding=$b"
  if [ -n "$prev" ]; then le "$t" "$prev" || fail "ccus=$n lengthened the step ($t > $prev)"; fi
  prev=$t
  eval "t$n=$t; b$n=$b"
done
[ "$b1" = contact_check_unit ] || fail "one CCU should bind on this configuration, got $b1"
lt "$t8" "$(awk -v a="$t1" 'BEGIN {print a / 1.5}')" || fail "8 CCUs not clearly faster than 1 ($t8 vs $t1)"
[ "$b8" != contact_check_unit ] || fail "with 8 CCUs another unit should bind"
# Past the knee the step stops shortening: 6 and 8 CCUs within 2 %.
lt "$(awk -v a="$t6" -v b="$t8" 'BEGIN {print (a - b) / a}')" 0.02 || fail "6 -> 8 CCUs still shortens the step"
pass "CCU scaling monotone with a knee"
