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
# The word keys of the contact check's pairs and the board exchange (section 4.3.2, 6.1).
printf '[scenario]\nparticles = 100\n[fpga]\ncc_pairs = both\n' > "$WORK/pairs.ini"
set +e
out=$("$PLATFORM" --config "$WORK/pairs.ini" 2>&1); rc=$?
set -e
[ $rc -eq 2 ] && echo "$out" | grep -q "pairs.ini:4" && echo "$out" | grep -q "fpga.cc_pairs" &&
  echo "$out" | grep -q "ordered, unordered" || fail "bad fpga.cc_pairs not reported: $out"
set +e
out=$("$PLATFORM" --set platform.exchange=dma 2>&1); rc=$?
set -e
[ $rc -eq 2 ] && echo "$out" | grep -q "platform.exchange" && echo "$out" | grep -q "host, peer" ||
  fail "bad platform.exchange not reported: $out"
pass "bad input refused with a clear message"
