# Runs one libFuzzer target for the CTest test fuzz.TARGET (tests/fuzz/CMakeLists.txt):
#   bash run_fuzzer.sh FUZZER_EXE tests/fuzz TARGET SECONDS
# 1. replays every file of tests/fuzz/regressions/TARGET/ (each once: earlier findings),
# 2. fuzzes for SECONDS from a scratch copy of tests/fuzz/corpus/TARGET/ (the source tree is
#    never written), with a 10 s per-input timeout, a 2 GiB RSS limit and leak detection.
# Any crash, timeout, sanitizer report, leak or out-of-memory exits non-zero: the test fails and
# the input is left in the build tree (path printed) to be added to regressions/TARGET/.
set -euo pipefail
exe=${1:?fuzzer} dir=${2:?tests/fuzz} target=${3:?config|override} seconds=${4:-30}
out=$(dirname "$exe")/fuzz-$target-out
rm -rf "$out"
mkdir -p "$out/corpus" "$out/artifacts"
common=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -detect_leaks=1
        -error_exitcode=77 -timeout_exitcode=78 -dict="$dir/config.dict"
        -artifact_prefix="$out/artifacts/")
shopt -s nullglob
regressions=("$dir/regressions/$target"/*)
if [ ${#regressions[@]} -gt 0 ]; then
  echo "replaying ${#regressions[@]} regression input(s) of $dir/regressions/$target"
  "$exe" "${common[@]}" "${regressions[@]}" > "$out/replay.log" 2>&1 || {
    tail -40 "$out/replay.log"; echo "FAIL: a regression input of $target fails again" >&2; exit 1; }
fi
cp "$dir/corpus/$target"/* "$out/corpus/"
echo "fuzzing $target for $seconds s from $(ls "$out/corpus" | wc -l) seed input(s)"
set +e
"$exe" "${common[@]}" -max_total_time="$seconds" -print_final_stats=1 "$out/corpus" \
  > "$out/fuzz.log" 2>&1
rc=$?
set -e
grep -E "^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)" \
  "$out/fuzz.log" || true
if [ $rc -ne 0 ]; then
  grep -v -E "^#[0-9]+" "$out/fuzz.log" | tail -60
  echo "FAIL: fuzz_$target exited $rc; input(s): $(ls "$out/artifacts")" >&2
  echo "      in $out/artifacts: reproduce with $exe FILE, then copy FILE to" \
       "$dir/regressions/$target/" >&2
  exit 1
fi
echo "ok: fuzz_$target: no crash, hang, leak or sanitizer report in $seconds s"
