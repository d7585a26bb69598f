# Values each in range that together make the physics meaningless although the run would
# complete with exit 0 (docs/robustness.md, "Silent wrong results"): refused before the run, exit
# 2, the message naming the formula, the keys and where each came from (here --set).
source "$(dirname "$0")/lib.sh"
small=(--config "$SRC/configs/small.ini" --set run.steps=2 --no-software -q --report "$WORK/r.json")
refuse() {  # refuse WHAT PATTERN ARGS...: exit 2, the pattern in the message, nothing written
  local what=$1 pattern=$2; shift 2
  set +e; "$PLATFORM" "$@" >"$WORK/out" 2>"$WORK/err"; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2 ($(head -c 300 "$WORK/err"))"
  grep -q -- "$pattern" "$WORK/err" || fail "$what: message lacks '$pattern': $(cat "$WORK/err")"
  [ ! -e "$WORK/r.json" ] || fail "$what: a report was written"
  pass "$what: $(head -c 160 "$WORK/err")..."
}
# A tiny mass: kn (derived, proportional to the mass) is 0 in the float reference's 32-bit
# constants, whose contacts then vanish (its work and the speedup change eightfold).
refuse "physics.mass = 1e-100" "32-bit float range" "${small[@]}" --set physics.mass=1e-100
grep -q "physics.mass (--set 'physics.mass=1e-100')" "$WORK/err" || fail "the origin of physics.mass is not named"
# A mass of 1e-40: the shear stiffness kt = 4.7e-39 N/m is below the smallest normal float.
refuse "physics.mass = 1e-40" "32-bit float range" "${small[@]}" --set physics.mass=1e-40
# Too few velocity fraction bits: speed dt / d = 2^-7 diameters per step, LSB 2^-5.
refuse "fpga.vel_frac_bits = 5" "below one velocity LSB" "${small[@]}" --set fpga.vel_frac_bits=5
# Too many: the initial speed saturates.
refuse "scenario.speed beyond the velocity format" "would saturate" "${small[@]}" --set fpga.vel_frac_bits=24 --set physics.kn=1e-2
# Gravity that rounds to zero per step: the deposit would not fall.
refuse "gravity below one velocity LSB" "rounds to 0" --config "$SRC/configs/deposit.ini" --set run.steps=2 \
  --set scenario.particles=200 --no-software -q --report "$WORK/r.json" --set fpga.vel_frac_bits=9
# A dashpot past one step's relative velocity: with gamma_n = 110 configs/small.ini gains 17 %
# energy in 20 steps with no saturation.
refuse "physics.gamma_n = 110" "dashpot" "${small[@]}" --set physics.gamma_n=110
refuse "physics.gamma_n = 60 (tangential, gamma_t_ratio 0.5)" "tangential dashpot" "${small[@]}" --set physics.gamma_n=60
# Position format with no fraction bit: the radius is half an LSB.
refuse "fpga.pos_frac_bits = 0" "rounds to 0" "${small[@]}" --set fpga.pos_frac_bits=0 --set scenario.height=10
# The same checks with the value from a file name the file and line.
printf '[physics]\nmass = 1e-100\n' > "$WORK/tiny.ini"
refuse "physics.mass from a file" "physics.mass ($WORK/tiny.ini:2)" --config "$WORK/tiny.ini" -q --report "$WORK/r.json"
# Not refused: the shipped small configuration and a damped one inside the bound.
"$PLATFORM" "${small[@]}" >/dev/null || fail "configs/small.ini refused"
"$PLATFORM" "${small[@]}" --set physics.gamma_n=40 >/dev/null || fail "gamma_n = 40 refused"
pass "configs/small.ini and physics.gamma_n = 40 run"
