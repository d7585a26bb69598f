#!/usr/bin/env bash
# The platform on worker threads against one thread (dem_platform --threads, docs/performance.md
# "Every core"), in one script run: each workload alternately with --threads 1 and --threads N,
# REPEAT times, wall time and CPU time of each, the wall-time ratio of each pair and the median.
# Checks that both give the same report (all but the run object and wall_time_s).
# Usage: scripts/bench_threads.sh BUILD_DIR [N] [REPEAT] [STEPS]
set -euo pipefail
b=${1:-build/release}
n=${2:-2}
repeat=${3:-3}
steps=${4:-1000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
one() {  # label, threads, args...: prints wall and CPU seconds
  local label=$1 t=$2
  shift 2
  /usr/bin/time -f "%e %U %S" -o "$tmp/time" "$b/platform/dem_platform" --config configs/benchmark.ini \
    --no-software -q --threads "$t" --outdir "$tmp/run-$label-$t" --force --report "$tmp/$label-$t.json" "$@"
  awk '{printf "%s %.2f\n", $1, $2 + $3}' "$tmp/time"
}
same() {  # a report without its run object (command line, date, threads) and wall time
  sed '/^  "run": {/,/^  },/d' "$1" | grep -v '"wall_time_s"'
}
workload() {  # label, goal, args...
  local label=$1 goal=$2
  shift 2
  echo "== $label: $*, run.steps=$steps (goal: --threads $n at most $goal of --threads 1)"
  local ratios=()
  for i in $(seq "$repeat"); do
    read -r w1 c1 < <(one "$label" 1 --set run.steps="$steps" "$@")
    read -r wn cn < <(one "$label" "$n" --set run.steps="$steps" "$@")
    cmp -s <(same "$tmp/$label-1.json") <(same "$tmp/$label-$n.json") ||
      { echo "FAIL: $label: the reports of --threads 1 and --threads $n differ" >&2; exit 1; }
    r=$(awk -v a="$wn" -v b="$w1" 'BEGIN {printf "%.3f", a / b}')
    ratios+=("$r")
    echo "run $i: --threads 1 ${w1} s wall (${c1} s CPU), --threads $n ${wn} s wall (${cn} s CPU): ratio $r"
  done
  printf '%s\n' "${ratios[@]}" | sort -n | awk -v l="$label" '{a[NR] = $1} END {printf "%s: median wall ratio %s\n", l, a[int((NR + 1) / 2)]}'
}
big="--set sram.bank_bytes=4194304"  # 200,000 records need 4 x 4 MiB (docs/performance.md)
workload "one board, 200,000 particles" 0.65 --set scenario.particles=200000 $big
workload "four boards, 50,000 particles each" 0.6 --set scenario.particles=200000 --set platform.boards=4
