#!/usr/bin/env bash
# Scale: the benchmark at 100,000 particles per board on 1 .. 100 boards (10,000,000 particles),
# 20 steps, --no-software; prints boards, particles, wall time (s), peak memory (KB), bytes per
# particle, simulated time per step (docs/performance.md, "Scale"). THREADS: dem_platform --threads
# (default 1, as the figures in the doc were measured). Usage:
#   [THREADS=N] scripts/scale_run.sh [BUILD_DIR] [boards...]     defaults: build/release 1 2 5 10 20 50 100
set -euo pipefail
SRC=$(cd "$(dirname "$0")/.." && pwd)
b=${1:-build/release}; shift $(( $# > 0 ? 1 : 0 )) || true
boards=${*:-1 2 5 10 20 50 100}
[ -x "$b/platform/dem_platform" ] || { echo "scale_run.sh: no $b/platform/dem_platform (build first)" >&2; exit 2; }
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
printf "%8s %10s %10s %12s %10s %14s\n" boards particles wall_s peak_kb bytes_pp time_per_step
for n in $boards; do
  p=$((n * 100000))
  /usr/bin/time -f "%e %M" -o "$out/t" "$b/platform/dem_platform" --config "$SRC/configs/benchmark.ini" \
    --set scenario.particles=$p --set platform.boards=$n --set run.steps=20 --no-software -q --threads "${THREADS:-1}" --outdir "$out/run" --force --report "$out/r.json" >/dev/null
  read -r wall kb < "$out/t"
  t=$(grep -m1 '"time_per_step_s"' "$out/r.json" | sed 's/.*: //; s/,$//')
  printf "%8d %10d %10s %12s %10.0f %14s\n" "$n" "$p" "$wall" "$kb" "$(awk -v k="$kb" -v p="$p" 'BEGIN {print k * 1024 / p}')" "$t"
done
