# Bad input is refused before anything runs, with file, line, key and the allowed range.
source "$(dirname "$0")/lib.sh"
printf '[fpga]\nccus = 0\n' > "$WORK/bad.ini"
set +e
out=$("$PLATFORM" --config "$WORK/bad.ini" --report "$WORK/r.json" 2>&1); rc=$?
set -e
[ $rc -eq 2 ] || fail "exit code $rc, want 2"
echo "$out" | grep -q "bad.ini:2" || fail "message lacks file:line: $out"
echo "$out" | grep -q "fpga.ccus" || fail "message lacks the key: $out"
echo "$out" | grep -q "1..64" || fail "message lacks the range: $out"
[ ! -e "$WORK/r.json" ] || fail "a report was written for a refused run"
set +e
out=$("$PLATFORM" --set nosuch.key=1 2>&1); rc=$?
set -e
[ $rc -eq 2 ] && echo "$out" | grep -q -- "--set" || fail "--set error not reported: $out"
set +e
out=$("$PLATFORM" --config "$WORK/missing.ini" 2>&1); rc=$?
set -e
[ $rc -eq 2 ] && echo "$out" | grep -q "missing.ini" || fail "missing file not reported: $out"
pass "bad input refused with a clear message"
