# Hostile sizes and physics: each refused before anything runs, exit code 2, a message
# naming the key and the limit, and no output file of any kind written (report, state, VCD,
# debugger CSV, timeline, PNG directory, nor their .tmp).
source "$(dirname "$0")/lib.sh"
outputs=(--report "$WORK/r.json" --state-out "$WORK/s.txt" --vcd "$WORK/t.vcd" --debugger "$WORK/d.csv"
         --timeline "$WORK/t.json" --png-every 1 --png-dir "$WORK/png")
refuse() {  # refuse "what" "expected text" args...
  local what=$1 want=$2; shift 2
  set +e
  local out; out=$("$PLATFORM" -q "$@" "${outputs[@]}" 2>&1); local rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$what: exit code $rc, want 2: $out"
  echo "$out" | grep -qF -- "$want" || fail "$what: message lacks '$want': $out"
  local left; left=$(ls -A "$WORK" | grep -v '\.ini$' || true)
  [ -z "$left" ] || fail "$what: files written for a refused run: $left"
  pass "$what: $(echo "$out" | grep -m1 dem_platform | cut -c1-150)"
}
refuse "particles beyond the SRAM" "but the SRAM holds 1922" --set scenario.particles=300000
refuse "particles beyond the SRAM of 2 boards" "but the SRAM holds 3844" \
  --set platform.boards=2 --set scenario.particles=500000
refuse "the full record's column areas" "68 bytes of the full record" \
  --set fpga.record_layout=full --set fpga.slot_policy=first --set scenario.particles=125000
refuse "the paper record with more particles than its id names" "allowed: scenario.particles <= 16777216" \
  --set scenario.particles=17000000 --set platform.boards=1000
refuse "particle count past the table" "integer 2..20000000" --set scenario.particles=1000000000000
refuse "absurd step count" "integer 0..100000000" --set run.steps=1000000000000
refuse "zero radius" "physics.radius' = 0 is out of range" --set physics.radius=0
refuse "negative radius" "number in (0, 1000000]" --set physics.radius=-1
refuse "time step past stability" "number in (0, 0.5]" --set physics.dt_fraction=0.7
refuse "stiffness past the datapath" "is stiffer than the 16-bit datapath" --set physics.kn=1e6
refuse "kn = max without a speed" "not a positive finite stiffness" --set scenario.speed=0
refuse "time step underflow" "time step" --set physics.mass=1e-320 --set physics.kn=1e15
for v in nan inf -inf 1e999; do
  refuse "--set physics.mass=$v" "physics.mass" --set physics.mass=$v
done
printf '[scenario]\nheight = nan\n' > "$WORK/nan.ini"
refuse "nan in a file" "nan.ini:2" --config "$WORK/nan.ini"
printf '[pci]\nbus_bandwidth = inf\n' > "$WORK/inf.ini"
refuse "inf in a file" "inf.ini:2" --config "$WORK/inf.ini"
refuse "random packing too dense" "scenario.packing < 0.8" \
  --set scenario.kind=random --set scenario.packing=0.9
refuse "domain too tall for the position word" "scenario.height < 64" --set scenario.height=64
refuse "domain lower than a lattice row" "one lattice row" --set scenario.spacing=50
refuse "columns wider than the position word" "fpga.col_target = 100" \
  --set scenario.height=1.01 --set scenario.particles=1000
refuse "box of infinite width" "scenario.packing" \
  --set scenario.kind=deposit --set scenario.packing=0.51e-320
