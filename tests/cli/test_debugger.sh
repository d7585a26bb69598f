# The paper's debugger (section 4.3.10): float reference and platform side by
# side on a 5,000-particle implosion for 500 steps; the per-step differences stay bounded.
# Bounds (measured values in docs/physics.md, "The 34-byte record against the full one"):
# centroid difference < 0.5 % of the domain width at every step, the mean speeds' relative
# difference below 5 % averaged over the steps and below 10 % at every step, mean position
# difference < 0.5 d, no particle lost.
source "$(dirname "$0")/lib.sh"
"$PLATFORM" --set scenario.particles=5000 --set run.steps=500 --no-software -q \
  --debugger "$WORK/diff.csv" --report "$WORK/r.json" >/dev/null
[ -f "$WORK/diff.csv" ] && [ ! -e "$WORK/diff.csv.tmp" ] || fail "no debugger CSV"
head -1 "$WORK/diff.csv" | grep -q '^step,mean_position_diff_m,max_position_diff_m,mean_velocity_diff_mps,centroid_diff_m,hw_mean_speed_mps,sw_mean_speed_mps,hw_particles,sw_particles,hw_kinetic_energy_J,sw_kinetic_energy_J,hw_gyration_radius_m,sw_gyration_radius_m,hw_centroid_y_m,sw_centroid_y_m,hw_contacts,sw_contacts$' ||
  fail "unexpected CSV header: $(head -1 "$WORK/diff.csv")"
rows=$(($(wc -l < "$WORK/diff.csv") - 1))
[ "$rows" -eq 500 ] || fail "$rows rows, want 500"
# Domain width of the default implosion: ceil(5000 / 39 rows) lattice columns of 1.01 d, d = 1 m.
width=$(awk 'BEGIN {print int((5000 + 38) / 39) * 1.01}')
awk -F, -v w="$width" 'NR > 1 {
    if ($5 > 0.005 * w) { print "step " $1 ": centroid difference " $5 " m > 0.5 % of " w; bad = 1 }
    if ($2 > 0.5) { print "step " $1 ": mean position difference " $2 " m"; bad = 1 }
    if ($8 != 5000 || $9 != 5000) { print "step " $1 ": particles " $8 "/" $9; bad = 1 }
    r = ($6 - $7) / $7; if (r < 0) r = -r; sum += r; n++
    if (r > 0.10) { print "step " $1 ": mean speeds " $6 " / " $7 " differ by more than 10 %"; bad = 1 }
    last = $0 }
  END { printf "last step: %s\nmean speeds %.2f %% apart on average over %d steps\n", last, 100 * sum / n, n
        if (sum / n > 0.05) { print "mean speeds differ by more than 5 % on average"; bad = 1 }
        exit bad }' "$WORK/diff.csv" || fail "debugger differences out of bounds"
pass "debugger differences bounded over 500 steps"
