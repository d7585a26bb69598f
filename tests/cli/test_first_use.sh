# First use (docs/user-guide.md): the summary comes first (the configuration only with --verbose
# or --print-config, always in the report), times read in s, ms or us, one legend line for the
# binding unit and resource, board lines name their board, --software-on-host has a summary of
# its own, and `make build` off a terminal shows "building (n/N)" progress.
source "$(dirname "$0")/lib.sh"
run=(--config "$SRC/configs/small.ini" --set run.steps=3 --no-software)
"$PLATFORM" "${run[@]}" --report "$WORK/r.json" >"$WORK/out" 2>"$WORK/err" || fail "a run: $(cat "$WORK/err")"
head -1 "$WORK/out" | grep -q "^demvp platform: 2000 particles, 3 steps" || fail "the summary is not first: $(head -3 "$WORK/out")"
! grep -q "effective configuration\|^\[scenario\]" "$WORK/out" || fail "the configuration is printed without --verbose"
grep -q '"config": "# demvp configuration' "$WORK/r.json" || fail "the report lacks the configuration"
[ "$(wc -l < "$WORK/out")" -lt 30 ] || fail "the summary has $(wc -l < "$WORK/out") lines"
grep -q "^simulated hardware time: [0-9.]* ms (download [0-9.]* ms" "$WORK/out" || fail "times not in ms: $(grep simulated "$WORK/out")"
grep -q "^(binding unit: on board 0, the unit or path that ended the most column periods" "$WORK/out" && grep -q "binding resource: board_compute when" "$WORK/out" ||
  fail "no legend for binding unit and resource"
"$PLATFORM" "${run[@]}" --verbose >"$WORK/v" || fail "--verbose"
grep -q "^effective configuration:" "$WORK/v" && grep -q "^\[scenario\]" "$WORK/v" || fail "--verbose does not print the configuration"
pass "summary first ($(wc -l < "$WORK/out") lines), times in ms, legend, configuration with --verbose"
"$PLATFORM" "${run[@]}" --set platform.boards=2 >"$WORK/b" || fail "two boards"
grep -q "^  board 0: columns" "$WORK/b" && grep -q "^  board 1: columns" "$WORK/b" || fail "board lines unnamed: $(grep board "$WORK/b")"
pass "board lines name their board"
"$PLATFORM" --config "$SRC/configs/small.ini" --set run.steps=3 --software-on-host >"$WORK/h" || fail "--software-on-host"
head -1 "$WORK/h" | grep -q "^demvp host software: 2000 particles, 3 steps on the host CPU" || fail "host mode header: $(head -1 "$WORK/h")"
grep -q "^simulated host time: .* per step)" "$WORK/h" && grep -q "^host work: [1-9]" "$WORK/h" || fail "host mode: $(cat "$WORK/h")"
! grep -q "units (busy\|block RAM\|speedup" "$WORK/h" || fail "host mode prints the boards' figures: $(cat "$WORK/h")"
pass "--software-on-host: its own summary"
# make build off a terminal, with a stand-in cmake that prints ninja's lines.
mkdir -p "$WORK/bin"
cat > "$WORK/bin/cmake" <<'SH'
#!/bin/sh
for i in $(seq 1 40); do echo "[$i/40] Building CXX object x$i.o"; done
SH
chmod +x "$WORK/bin/cmake"
PATH="$WORK/bin:$PATH" make -s -C "$SRC" -o configure build BUILD="$WORK/b" >"$WORK/make.out" 2>&1 || fail "make build: $(cat "$WORK/make.out")"
grep -q "^building (1/40)" "$WORK/make.out" && grep -q "^building (40/40)" "$WORK/make.out" ||
  fail "make build shows no progress: $(cat "$WORK/make.out")"
[ "$(wc -l < "$WORK/make.out")" -le 12 ] || fail "make build prints every step: $(wc -l < "$WORK/make.out") lines"
pass "make build: $(tr '\n' ' ' < "$WORK/make.out")"
