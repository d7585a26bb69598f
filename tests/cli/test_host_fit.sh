# The host cost model's built-in scale (software/host/cost_model.hpp, kFittedScale) is the one that
# makes the model give the paper's 3120 s for configs/benchmark.ini at 100,000 particles and 1000
# steps: re-derive it and compare.
source "$(dirname "$0")/lib.sh"
out=$("$BUILD/platform/dem_fit_host" --config "$SRC/configs/benchmark.ini")
echo "$out"
fit=$(echo "$out" | sed -n 's/.*software_scale = \([0-9.e+-]*\).*/\1/p')
builtin=$(sed -n 's/.*kFittedScale = \([0-9.e+-]*\);.*/\1/p' "$SRC/software/host/cost_model.hpp")
[ -n "$fit" ] && [ -n "$builtin" ] || fail "could not read the scales ($fit, $builtin)"
awk -v a="$fit" -v b="$builtin" 'BEGIN {d = (a - b) / b; if (d < 0) d = -d; exit !(d < 1e-6)}' ||
  fail "built-in scale $builtin differs from the fit $fit: update kFittedScale"
pass "host cost model scale $builtin reproduces 3120 s"
