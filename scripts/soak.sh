#!/usr/bin/env bash
# Soak: a long deposit of 5,000 discs must finish with every particle
# conserved, its energy bounded and its memory flat. Runs the deposit for each step count given
# (default 10,000 and 100,000), under /usr/bin/time -v for the peak RSS, and checks from each
# report: particles = particles_at_start, no lost particle, no domain exit, position clamp or
# missed-contact step, the mechanical energy at the end finite and not grown (the report's
# energy_gain: more than 1 % above the start in a damped system; a deposit starts at rest and
# only loses energy, but its per-step gravity increment is rounded to the velocity LSB, which
# over the first hundred steps can put the end up to a few tenths of a percent above the
# start), and the peak RSS of the last run within 5 % of the first's. Not part of the test
# suite: about 36 s per 10,000 steps on the 2-core machine (docs/robustness.md, "Soak").
#   scripts/soak.sh [BUILD_DIR] [STEPS ...]      defaults: build/release 10000 100000
#   scripts/soak.sh build/release 200 400        scaled down: a few seconds
# physics.kn = 10^4 N/m: configs/deposit.ini's kn = max (164 N/m at scenario.speed = 1)
# cannot hold a 60-diameter pile, whose bottom discs sink through the spring floor and are lost
# (1294 lost, 13358 domain exits in 2000 steps).
set -euo pipefail
BUILD=${1:-build/release}
shift || true
STEPS=("$@")
[ ${#STEPS[@]} -gt 0 ] || STEPS=(10000 100000)
SRC=$(cd "$(dirname "$0")/.." && pwd)
PLATFORM="$BUILD/platform/dem_platform"
[ -x "$PLATFORM" ] || { echo "soak.sh: no $PLATFORM (build first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "soak.sh: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
echo "soak: $PLATFORM, configs/deposit.ini with physics.kn = 10000, steps ${STEPS[*]}"
OUT=$(mktemp -d "${TMPDIR:-/tmp}/demvp-soak.XXXXXX")
trap 'rm -rf "$OUT"' EXIT
num() { grep -m1 "\"$2\":" "$1" | sed 's/.*: //; s/,$//'; }
energy() { awk -v part="\"$2\":" '$1 == part { f = 1 } f && $1 == "\"total_j\":" { v = $2; sub(/,$/, "", v); print v; exit }' "$1"; }
bad=0
first_rss=""
printf "%8s %10s %12s %10s %6s %6s %14s %14s\n" steps wall_s peak_rss_kb particles lost exits energy_start_J energy_end_J
for n in "${STEPS[@]}"; do
  r="$OUT/r$n.json"
  /usr/bin/time -v -o "$OUT/time$n" "$PLATFORM" --config "$SRC/configs/deposit.ini" \
    --set physics.kn=10000 --set run.steps="$n" --no-software -q --report "$r" >/dev/null
  rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$OUT/time$n")
  wall=$(num "$r" wall_time_s)
  p=$(num "$r" particles); p0=$(num "$r" particles_at_start); lost=$(num "$r" lost_particles)
  exits=$(num "$r" domain_exits); clamps=$(num "$r" position_clamps); missed=$(num "$r" missed_contact_steps)
  e0=$(energy "$r" start); e1=$(energy "$r" end)
  printf "%8d %10.1f %12d %10d %6d %6d %14.6g %14.6g\n" "$n" "$wall" "$rss" "$p" "$lost" "$exits" "$e0" "$e1"
  [ "$(num "$r" steps)" = "$n" ] || { echo "  FAIL: $(num "$r" steps) steps done of $n"; bad=1; }
  [ "$p" = "$p0" ] && [ "$lost" = 0 ] || { echo "  FAIL: particles $p of $p0, $lost lost"; bad=1; }
  [ "$exits" = 0 ] && [ "$clamps" = 0 ] && [ "$missed" = 0 ] ||
    { echo "  FAIL: $exits domain exits, $clamps position clamps, $missed missed-contact steps"; bad=1; }
  [ "$(num "$r" energy_gain)" = false ] && [ "$(num "$r" energy_finite)" = true ] ||
    { echo "  FAIL: energy grew from $e0 J to $e1 J (energy_gain), or is not finite"; bad=1; }
  [ -n "$first_rss" ] || first_rss=$rss
  last_rss=$rss
done
awk -v a="$first_rss" -v b="$last_rss" 'BEGIN { d = (b - a) / a; printf "peak RSS: %d KB first, %d KB last (%+.1f %%)\n", a, b, 100 * d; exit !(d <= 0.05 && d >= -0.05) }' ||
  { echo "  FAIL: peak RSS not within 5 %"; bad=1; }
[ $bad = 0 ] && echo "soak: ok" || { echo "soak: FAILED"; exit 1; }
