# One convention for every executable (software/cli/front_end.hpp): --help prints a usage line,
# examples and exit codes and exits 0; --version names the program, the project's version and
# the git commit; a positional argument is refused (exit 2) with "did you mean '--config FILE'?"
# where the program reads a configuration; an unknown option is refused with the nearest one;
# a sweep's keys and values are checked before any point runs (exit 2, no point directory).
source "$(dirname "$0")/lib.sh"
exes=(platform/dem_platform platform/dem_functional platform/dem_fit_host platform/dem_reference
      platform/dem_explore bench/bench_engine bench/bench_platform bench/bench_reference
      bench/bench_sram_record software/gen_config_doc sc_models/sram_record_table sc_models/gen_register_table)
with_config="dem_platform dem_functional dem_fit_host dem_reference dem_explore bench_engine bench_platform"
expect() {  # expect CODE PATTERN command...: the exit code and a pattern of stdout + stderr
  local code=$1 pattern=$2; shift 2
  set +e; "$@" >"$WORK/out" 2>&1; local rc=$?; set -e
  [ "$rc" -eq "$code" ] || fail "$*: exit $rc, want $code: $(head -5 "$WORK/out")"
  grep -qE -- "$pattern" "$WORK/out" || fail "$*: no '$pattern' in: $(head -5 "$WORK/out")"
}
for e in "${exes[@]}"; do
  x="$BUILD/$e"; name=$(basename "$e")
  [ -x "$x" ] || fail "no $x"
  expect 0 "^usage: $name" "$x" --help
  for part in '^examples:$' '^exit codes:$' '^  0 +' '^  2 +' '--version'; do
    grep -qE -- "$part" "$WORK/out" || fail "$name --help lacks '$part'"
  done
  ! grep -qi "nan\|copyright" "$WORK/out" || fail "$name --help: $(grep -i "nan\|copyright" "$WORK/out")"
  expect 0 "^$name [0-9]+\.[0-9]+ \(git ([0-9a-f]{40}(-dirty)?|unknown)\)$" "$x" --version
  if [[ " $with_config " == *" $name "* ]]; then
    expect 2 "unexpected argument 'configs/small.ini'.*did you mean '--config configs/small.ini'" "$x" configs/small.ini
  else
    expect 2 "unexpected argument 'extra'" "$x" extra
  fi
  expect 2 "unknown option '--verzion' \(did you mean '--version'\?\)" "$x" --verzion
  [ ! -e "$WORK/out.json" ]
done
pass "${#exes[@]} executables: --help (usage, examples, exit codes), --version, positional arguments and unknown options refused"
expect 2 "unknown option '--jobz' \(did you mean '--jobs'\?\)" "$BUILD/platform/dem_explore" --jobz 2
expect 2 "unknown option '--reprot' \(did you mean '--report'\?\)" "$PLATFORM" --reprot r.json
small=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --steps 3)
expect 2 "--sweep point fpga.ccu=1: unknown key 'fpga.ccu' \(did you mean 'fpga.ccus'\?\) \(nothing was run\)" \
  "$BUILD/platform/dem_explore" "${small[@]}" --sweep fpga.ccu=1..2 --out "$WORK/sweep"
[ ! -e "$WORK/sweep" ] || fail "a sweep with an unknown key made $WORK/sweep"
expect 2 "--sweep point fpga.ccus=0: key 'fpga.ccus' = 0 is out of range; allowed: integer 1..64" \
  "$BUILD/platform/dem_explore" "${small[@]}" --sweep fpga.ccus=0..2 --out "$WORK/sweep"
expect 2 "--set 'fpga.ccu=2': unknown key" \
  "$BUILD/platform/dem_explore" "${small[@]}" --set fpga.ccu=2 --sweep fpga.ccus=1..2 --out "$WORK/sweep"
[ ! -e "$WORK/sweep" ] || fail "a sweep with a value out of range made $WORK/sweep"
pass "sweep keys and values checked before any point runs"
