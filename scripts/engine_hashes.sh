#!/usr/bin/env bash
# State hashes of the functional engine (bench_engine --hash) over cases that cover slot
# overflows, lost particles, reboxing, boundary moves, saturations, reflecting walls, the three
# movement roundings, 12-, 16- and 24-bit words, reference aliases and the benchmark
# configuration. A speed-only change of sc_models/engine or sc_models/datapath must leave every
# line unchanged:
#   scripts/engine_hashes.sh OLD_BUILD > /tmp/h-old; scripts/engine_hashes.sh NEW_BUILD > /tmp/h-new
#   diff /tmp/h-old /tmp/h-new     # no output: the same results, bit for bit
# With FULL=1 also the 200,000-particle benchmark itself (1000 steps, a few minutes).
set -euo pipefail
b=${1:?usage: engine_hashes.sh BUILD_DIR}
e="$b/bench/bench_engine"
run() {
  local name=$1; shift
  local h
  h=$("$e" "$@" --hash | grep -o 'state hash: [0-9a-f]*') || { echo "engine_hashes.sh: case $name gave no state hash" >&2; exit 1; }
  printf '%-14s %s\n' "$name" "$h"
}
# Slot counts other than six take the `first` policy (fpga.slot_policy = sector has six sectors)
# and the full record (docs/record-layout.md).
other=(--set fpga.slot_policy=first --set fpga.record_layout=full)
rnd=(--set scenario.kind=random)
run implosion --particles 20000 --steps 300
run random --particles 20000 --steps 300 "${rnd[@]}" --set scenario.packing=0.7 --set scenario.speed=1 --set physics.kn=100
run deposit --particles 10000 --steps 500 --set scenario.kind=deposit --set physics.kn=100
run reflect-near --particles 20000 --steps 200 "${rnd[@]}" --set fpga.slots=4 --set physics.walls=reflect --set fpga.movement_rounding=nearest "${other[@]}"
run slots8 --particles 70000 --steps 20 --set fpga.slots=8 --set sram.bank_bytes=4194304 "${other[@]}"
run word24 --particles 20000 --steps 200 "${rnd[@]}" --set scenario.packing=0.75 --set fpga.word_bits=24 --set fpga.pos_frac_bits=12 --set fpga.vel_frac_bits=22
run fast --particles 20000 --steps 200 "${rnd[@]}" --set scenario.packing=0.7 --set scenario.speed=3
run floor-lost --particles 10000 --steps 300 --set scenario.kind=deposit --set physics.kn=100 --set fpga.movement_rounding=floor --set fpga.slots=2 --set fpga.bram_capacity=100 --set fpga.col_high=90 --set fpga.col_low=30 --set fpga.col_target=60 "${other[@]}"
run word12 --particles 30000 --steps 100 "${rnd[@]}" --set physics.kn=max --set fpga.word_bits=12 --set fpga.pos_frac_bits=6 --set fpga.vel_frac_bits=12 --set scenario.height=20
run gravity --particles 20000 --steps 200 "${rnd[@]}" --set physics.kn=100 --set physics.gravity=9.81 --set physics.gamma_n=5 --set physics.local_damping=0
run alias8 --particles 140000 --steps 30 --shuffle-ids "${rnd[@]}" --set scenario.packing=0.75 --set physics.kn=100 --set fpga.slots=8 --set sram.bank_bytes=4194304 "${other[@]}"
run alias3 --particles 140000 --steps 30 --shuffle-ids "${rnd[@]}" --set scenario.packing=0.75 --set physics.kn=100 --set fpga.slots=3 "${other[@]}"
run lut8 --particles 20000 --steps 200 "${rnd[@]}" --set scenario.packing=0.75 --set fpga.lut_bits=8
run vel16 --particles 20000 --steps 200 "${rnd[@]}" --set scenario.packing=0.75 --set fpga.vel_frac_bits=16 --set fpga.pos_frac_bits=9
run bench --particles 20000 --steps 100 --config configs/benchmark.ini
run bench-near --particles 20000 --steps 100 --config configs/benchmark.ini --set fpga.movement_rounding=nearest
run bench-full --particles 20000 --steps 100 --config configs/benchmark.ini --set fpga.record_layout=full
run bench-nearest --particles 20000 --steps 100 --config configs/benchmark.ini --set fpga.record_layout=full --set fpga.slot_policy=nearest
run bench-ccus16 --particles 20000 --steps 100 --config configs/whatif-ccus16.ini
if [[ ${FULL:-0} == 1 ]]; then
  run bench-200k --particles 200000 --steps 1000 --config configs/benchmark.ini
  run default-200k --particles 200000 --steps 1000
fi
