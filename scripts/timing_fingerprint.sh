#!/usr/bin/env bash
# Runs the platform on a fixed set of configurations and keeps every report without its wall
# time, so that two versions of the platform can be compared figure by figure:
#   scripts/timing_fingerprint.sh build/release out/fp-old   (old tree)
#   scripts/timing_fingerprint.sh build/release out/fp-new   (new tree)
#   diff -r out/fp-old out/fp-new     # no output: same simulated times, same physics
# A speed-only change of the scheduling code must leave the reports identical to the last digit.
# FP_SET adds arguments to every run, e.g. to compare with a tree whose defaults differ:
#   FP_SET="--set fpga.cc_pairs=unordered --set platform.exchange=peer" scripts/timing_fingerprint.sh ...
# The reports are kept without the configuration text (the input, which names every key of the
# build that printed it) and without the wall time.
set -euo pipefail
b=${1:?usage: timing_fingerprint.sh BUILD_DIR OUT_DIR}
out=${2:?usage: timing_fingerprint.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
p="$b/platform/dem_platform"
read -r -a extra <<< "${FP_SET:-}"
runs=$(mktemp -d "${TMPDIR:-/tmp}/fingerprint.XXXXXX")
trap 'rm -rf "$runs"' EXIT
run() {
  local name=$1; shift
  # The run's folder outside OUT (its report holds the run object: command line, date, host).
  "$p" -q --outdir "$runs/$name" --force "$@" "${extra[@]}"
  sed '/^  "run": {/,/^  },/d' "$runs/$name/report.json" | grep -v -e '"wall_time_s"' -e '^  "config": ' > "$out/$name.json"
}
bm=(--config configs/benchmark.ini --set scenario.particles=20000 --set run.steps=20)
run small-1 --config configs/small.ini --set fpga.ccus=1
run small-3 --config configs/small.ini --set fpga.ccus=3
run small-7 --config configs/small.ini --set fpga.ccus=7
run bench-4 "${bm[@]}"
run bench-16 "${bm[@]}" --set fpga.ccus=16
run random --config configs/random.ini --set run.steps=50
run deposit --config configs/deposit.ini --set run.steps=100
run boards-4 --config configs/small.ini --set platform.boards=4
run boards-2-bench "${bm[@]}" --set platform.boards=2
run bram --config configs/whatif-bram.ini --set run.steps=20
run clocks-ddr --config configs/whatif-clocks300-ddr.ini --set run.steps=20
run pcie --config configs/whatif-pcie.ini --set run.steps=20 --set platform.boards=2
run debugger --config configs/small.ini --debugger "$out/debugger.csv"
run vcd --config configs/small.ini --vcd "$out/small.vcd.tmp"
rm -f "$out/small.vcd.tmp"
echo "reports in $out"
