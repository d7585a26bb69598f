#!/usr/bin/env bash
# Weak-scaling board sweep (section 6): a fixed load per board (default 20,000 particles of the
# section-5 benchmark), boards = 1, 2, 4, ... on one PCI bus; prints boards, time per step,
# efficiency against one board (t1 / tN at N times the load on N boards), PCI utilisation, the
# binding resource and the exposed exchange per step. Usage:
#   scripts/board_sweep.sh [BUILD_DIR] [per_board] [steps] [boards...]
#   defaults: build/release 20000 3 "1 2 4 8 16 32 64 128"; scaled down: build/release 2000 2 1 2 4
# SWEEP_SET adds arguments to every run, e.g. SWEEP_SET="--set platform.exchange=peer".
set -euo pipefail
SRC=$(cd "$(dirname "$0")/.." && pwd)
read -r -a extra <<< "${SWEEP_SET:-}"
b=${1:-build/release}; per=${2:-20000}; steps=${3:-3}; shift $(( $# > 3 ? 3 : $# )) || true
boards=${*:-1 2 4 8 16 32 64 128}
[ -x "$b/platform/dem_platform" ] || { echo "board_sweep.sh: no $b/platform/dem_platform (build first)" >&2; exit 2; }
echo "board sweep: $b, $per particles per board of configs/benchmark.ini, $steps steps, boards $boards"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf "%8s %14s %10s %8s %14s %12s %10s\n" boards time_per_step efficiency pci binding exposed_s wall_s
t1=""
knee=""
for n in $boards; do
  "$b/platform/dem_platform" --config "$SRC/configs/benchmark.ini" --set scenario.particles=$((per * n)) \
    --set platform.boards=$n --set run.steps=$steps --no-software -q --report "$out/r$n.json" "${extra[@]}" >/dev/null ||
    { echo "board_sweep.sh: the run with $n boards failed" >&2; exit 1; }
  t=$(grep -m1 '"time_per_step_s"' "$out/r$n.json" | sed 's/.*: //; s/,$//')
  u=$(awk '/"pci": {/ {f=1} f && /"utilisation"/ {sub(/,$/, "", $2); print $2; exit}' "$out/r$n.json")
  bind=$(grep -m1 '"binding_resource"' "$out/r$n.json" | sed 's/.*: "//; s/".*//')
  ex=$(awk '/"exposed_s"/ {sub(/,$/, "", $2); print $2; exit}' "$out/r$n.json"); ex=${ex:-0}
  w=$(grep -m1 '"wall_time_s"' "$out/r$n.json" | sed 's/.*: //; s/,$//')
  [ -n "$t1" ] || t1=$t
  eff=$(awk -v a="$t1" -v b="$t" 'BEGIN {print a / b}')
  if [ -z "$knee" ] && awk -v e="$eff" 'BEGIN {exit !(e < 0.9)}'; then knee=$n; fi
  printf "%8d %14.6g %10.3f %8.3f %14s %12.4g %10.2f\n" "$n" "$t" "$(awk -v a="$t1" -v b="$t" 'BEGIN {print a / b}')" \
    "$u" "$bind" "$(awk -v e="$ex" -v s="$steps" 'BEGIN {print e / s}')" "$w"
done
# The knee, from the data: the first board count whose efficiency is below 90 %.
echo "knee: ${knee:-beyond the sweep} boards (first efficiency below 0.9)"
