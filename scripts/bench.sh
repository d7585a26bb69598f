#!/usr/bin/env bash
# make bench: the benchmarks of docs/performance.md, one core each, in one run so that ratios
# are comparable. Usage: scripts/bench.sh BUILD_DIR
set -euo pipefail
b=${1:-build/release}
# 4 x 4 MiB banks: the default 4 x 2 MiB hold the 1,905 columns of 200,000 particles in the paper
# record (1,922 column areas) but not in the full record (docs/record-layout.md); the bank size
# changes no timing (docs/performance.md), and the commands run with either record.
big="--set sram.bank_bytes=4194304"
echo "== the goals of docs/performance.md, each figure beside its goal (scripts/bench_goals.sh)"
scripts/bench_goals.sh "$b" 1000 3
echo "== functional engine against the float reference, benchmark configuration, 200,000 particles x 1000 steps"
echo "-- one process, engine and reference back to back on the same assembly (the ratio to quote; goal <= 1.5)"
"$b/bench/bench_engine" --particles 200000 --steps 1000 --config configs/benchmark.ini $big --reference --repeat 3
echo "== functional engine, default configuration"
"$b/bench/bench_engine" --particles 50000 --steps 1000
"$b/bench/bench_engine" --particles 200000 --steps 1000 $big
echo "== SRAM record pack/unpack beside the engine's particle-step (docs/record-layout.md)"
"$b/bench/bench_sram_record" --particles 20000 --steps 200 --repeat 9
echo "== float reference, its own workload (docs/reference.md)"
"$b/bench/bench_reference"
echo "== platform vs functional engine, 200,000 particles x 1000 steps"
echo "-- one process, interleaved step by step (both sides see the same load: the ratio to quote)"
"$b/bench/bench_platform" --config configs/benchmark.ini --set scenario.particles=200000 $big
echo "-- the same without the data path's work (--no-bytes: what the timed simulation alone costs)"
"$b/bench/bench_platform" --config configs/benchmark.ini --set scenario.particles=200000 $big --no-bytes
echo "-- two processes, back to back (the 20 s goal; the ratio varies with the load)"
/usr/bin/time -f "functional engine: %e s wall, %M KB peak" "$b/platform/dem_functional" --config configs/benchmark.ini --set scenario.particles=200000 $big
/usr/bin/time -f "platform: %e s wall, %M KB peak" "$b/platform/dem_platform" --config configs/benchmark.ini --set scenario.particles=200000 $big --no-software -q --threads 1
echo "== every core: the platform with --threads 2 against --threads 1, wall time (docs/performance.md, \"Every core\")"
scripts/bench_threads.sh "$b" 2 3 1000
