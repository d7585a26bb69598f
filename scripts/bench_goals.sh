#!/usr/bin/env bash
# The performance goals of docs/performance.md, each figure beside its goal, measured in one run
# of this script on this machine (the first lines name it):
#   memory   peak resident memory over particles, the benchmark at 10,000,000 particles on 100
#            boards, 20 steps (scripts/scale_run.sh's largest run)          goal <= 100 bytes
#   speed    dem_platform --threads 1 against the float reference (dem_reference) on the same
#            scenario and steps, 200,000 particles x STEPS, wall time          goal <= 1.5
#   threads  dem_platform --threads 2 against --threads 1, the same run      goal <= 0.6
# The three speed runs go in turn REPEAT times; each ratio is the median of its REPEAT pairs
# (this machine's speed changes from one minute to the next).
# Usage: scripts/bench_goals.sh [BUILD_DIR] [STEPS] [REPEAT]   (default build/release 1000 3)
set -euo pipefail
b=${1:-build/release}
steps=${2:-1000}
repeat=${3:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
timed() {  # file, command...: wall seconds and peak KB into file
  local f=$1
  shift
  /usr/bin/time -f "%e %M" -o "$f" "$@" >/dev/null
}
big=(--config configs/benchmark.ini --set scenario.particles=200000 --set sram.bank_bytes=4194304 --set run.steps="$steps")
same() {  # a report without its run object (command line, date, threads) and wall time
  sed '/^  "run": {/,/^  },/d' "$1" | grep -v '"wall_time_s"'
}
: > "$tmp/runs"
for i in $(seq "$repeat"); do
  timed "$tmp/ref" "$b/platform/dem_reference" "${big[@]}" --every "$steps"
  timed "$tmp/t1" "$b/platform/dem_platform" "${big[@]}" --no-software -q --threads 1 --outdir "$tmp/run1-$i" --report "$tmp/r1.json"
  timed "$tmp/t2" "$b/platform/dem_platform" "${big[@]}" --no-software -q --threads 2 --outdir "$tmp/run2-$i" --report "$tmp/r2.json"
  cmp -s <(same "$tmp/r1.json") <(same "$tmp/r2.json") ||
    { echo "FAIL: the reports of --threads 1 and --threads 2 differ" >&2; exit 1; }
  read -r ref _ < "$tmp/ref"
  read -r w1 _ < "$tmp/t1"
  read -r w2 _ < "$tmp/t2"
  echo "$ref $w1 $w2" >> "$tmp/runs"
  echo "speed run $i: float reference $ref s, --threads 1 $w1 s, --threads 2 $w2 s"
done
med() {  # the median of column $1's ratio to column $2 over the runs
  awk -v a="$1" -v b="$2" '{print $a / $b}' "$tmp/runs" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'
}
speed=$(med 2 1)
threads=$(med 3 2)
timed "$tmp/mem" "$b/platform/dem_platform" --config configs/benchmark.ini --set scenario.particles=10000000 \
  --set platform.boards=100 --set run.steps=20 --no-software -q --threads 1 --outdir "$tmp/runm" --report "$tmp/rm.json"
read -r wm kb < "$tmp/mem"
awk -v s="$speed" -v t="$threads" -v wm="$wm" -v kb="$kb" -v steps="$steps" -v rep="$repeat" 'BEGIN {
  printf "%-58s %12s %8s %s\n", "goal", "figure", "goal", "met"
  m = kb * 1024 / 1e7
  printf "%-58s %12.0f %8s %s\n", "memory: bytes per particle, 10,000,000 on 100 boards, 20 steps", m, "<= 100", (m <= 100 ? "yes" : "no")
  printf "%-58s %12.2f %8s %s\n", "speed: --threads 1 / float reference, 200,000 x " steps, s, "<= 1.5", (s <= 1.5 ? "yes" : "no")
  printf "%-58s %12.2f %8s %s\n", "threads: --threads 2 / --threads 1, 200,000 x " steps, t, "<= 0.6", (t <= 0.6 ? "yes" : "no")
  printf "(speed and threads: medians of %d runs each; the 100-board run: %.1f s, %d KB peak)\n", rep, wm, kb
}'
