#!/usr/bin/env bash
# A GTKWave save file for one VCD of dem_platform: traces/demvp.gtkw with the dump file set to
# the VCD and the view's start at the VCD's first time stamp (the start of its --trace-steps
# window; traces/demvp.gtkw opens at its own [timestart], in step 0 of configs/benchmark.ini, which another
# run's window need not contain). Written beside the VCD as VCD.gtkw; open with
#   gtkwave VCD VCD.gtkw            (from the repository root: the filter files are traces/...)
# Usage: scripts/gtkw_for_vcd.sh out/first-step.vcd
set -euo pipefail
vcd=${1:?usage: scripts/gtkw_for_vcd.sh FILE.vcd}
src=$(cd "$(dirname "$0")/.." && pwd)
[ -f "$vcd" ] || { echo "gtkw_for_vcd.sh: no VCD '$vcd'" >&2; exit 2; }
grep -q '^\$timescale 1ps \$end' "$vcd" || { echo "gtkw_for_vcd.sh: '$vcd' is not a 1 ps VCD of dem_platform" >&2; exit 2; }
start=$(awk '/^\$enddefinitions/ { d = 1; next } d && /^#[0-9]+/ { print substr($1, 2); exit }' "$vcd")
[ -n "$start" ] || { echo "gtkw_for_vcd.sh: '$vcd' has no time stamp" >&2; exit 2; }
awk -v dump="$vcd" -v start="$start" '
  /^\[dumpfile\]/ { print "[dumpfile] \"" dump "\""; next }
  /^\[timestart\]/ { print "[timestart] " start; next }
  { print }' "$src/traces/demvp.gtkw" > "$vcd.gtkw"
echo "$vcd.gtkw: view from ${start} ps; open with: gtkwave $vcd $vcd.gtkw"
