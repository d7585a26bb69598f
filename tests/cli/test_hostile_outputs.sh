# Unwritable output paths and a full disk: a clear error, a non-zero exit (2 before the run when
# the path is wrong), and no
# report presented as complete: neither FILE nor FILE.tmp remains after a failure.
source "$(dirname "$0")/lib.sh"
run=(-q --no-software --set scenario.particles=200 --set run.steps=2)
expect_fail() {  # expect_fail "what" "expected text" FILE args...
  local what=$1 want=$2 file=$3; shift 3
  set +e
  local out; out=$("$PLATFORM" "${run[@]}" "$@" 2>&1); local rc=$?
  set -e
  [ $rc -ne 0 ] || fail "$what: exit code 0"
  echo "$out" | grep -qF -- "$want" || fail "$what: message lacks '$want': $out"
  [ ! -e "$file" ] || fail "$what: $file exists after the failure"
  [ ! -e "$file.tmp" ] || fail "$what: $file.tmp left behind"
  pass "$what (exit $rc): $(echo "$out" | grep -m1 dem_platform | cut -c1-150)"
}
expect_fail "--report into a missing directory" "No such file or directory" \
  /nonexistent/x.json --report /nonexistent/x.json
expect_fail "--state-out into a missing directory" "No such file or directory" \
  /nonexistent/s.txt --state-out /nonexistent/s.txt
expect_fail "--vcd into a missing directory" "No such file or directory" \
  /nonexistent/t.vcd --vcd /nonexistent/t.vcd
expect_fail "--debugger into a missing directory" "No such file or directory" \
  /nonexistent/d.csv --debugger /nonexistent/d.csv
mkdir "$WORK/ro"
if [ "$(id -u)" -ne 0 ]; then  # root writes through directory permissions
  chmod 555 "$WORK/ro"
  expect_fail "--report into a read-only directory" "Permission denied" \
    "$WORK/ro/r.json" --report "$WORK/ro/r.json"
fi
expect_fail "--report onto a directory" "is a directory" "$WORK/ro/none" --report "$WORK/ro"
[ -d "$WORK/ro" ] && [ ! -e "$WORK/ro.tmp" ] || fail "--report onto a directory: left $WORK/ro.tmp"

# A full disk: a file size limit of 1 block (1 KiB in bash) with SIGXFSZ ignored, so that writes fail
# with EFBIG instead of killing the process. The report (several KiB) cannot be written.
full() {  # full "what" "expected text" FILE args...
  local what=$1 want=$2 file=$3; shift 3
  set +e
  local out; out=$( (trap '' XFSZ; ulimit -f 1; exec "$PLATFORM" "${run[@]}" "$@") 2>&1); local rc=$?
  set -e
  [ $rc -ne 0 ] || fail "$what: exit code 0 although the file cannot be written"
  echo "$out" | grep -qF -- "$want" || fail "$what: message lacks '$want': $out"
  [ ! -e "$file" ] || fail "$what: $file presented after a failed write ($(wc -c < "$file") bytes)"
  [ ! -e "$file.tmp" ] || fail "$what: $file.tmp left behind"
  pass "$what (exit $rc): $(echo "$out" | grep -m1 dem_platform | cut -c1-150)"
}
full "--report on a full disk" "File too large" "$WORK/big.json" --report "$WORK/big.json"
full "--state-out on a full disk" "File too large" "$WORK/big.txt" --state-out "$WORK/big.txt"
full "--vcd on a full disk" "File too large" "$WORK/big.vcd" --vcd "$WORK/big.vcd"

# The same runs succeed without the limit (the failures above are the disk's, not the run's).
"$PLATFORM" "${run[@]}" --report "$WORK/ok.json" --state-out "$WORK/ok.txt" --vcd "$WORK/ok.vcd" \
  > /dev/null 2>&1 || fail "the unlimited run failed"
[ -s "$WORK/ok.json" ] && [ -s "$WORK/ok.txt" ] && [ -s "$WORK/ok.vcd" ] || fail "outputs missing"
[ "$(wc -c < "$WORK/ok.json")" -gt 2048 ] || fail "the report is too small to test a full disk"
pass "outputs written without the limit"
