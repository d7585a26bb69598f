# --restart at the edges (docs/robustness.md, "Checkpoints"): the final checkpoint of a finished
# run restarts on one board as on two (the report equals the uninterrupted run's); an endless or
# huge file is refused after reading at most what its configuration can need.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
for boards in 1 2; do
  run=(--set run.steps=4 --set platform.boards=$boards --no-software -q)
  "$PLATFORM" --config "$SRC/configs/small.ini" "${run[@]}" --checkpoint-every 2 --checkpoint-dir "c$boards" \
    --report "full$boards.json" || fail "$boards board(s): the first run"
  set +e; "$PLATFORM" --restart "c$boards/checkpoint-000000004.ckpt" --no-software -q --report "again$boards.json" 2>err; rc=$?; set -e
  [ $rc -eq 0 ] || fail "$boards board(s): restart from the final checkpoint: exit $rc: $(cat err)"
  diff <(report_body "full$boards.json") <(report_body "again$boards.json") >/dev/null ||
    fail "$boards board(s): the restarted report differs from the uninterrupted run's"
  pass "$boards board(s): restart from the final checkpoint, same report"
done
ck=c1/checkpoint-000000004.ckpt
# A header promising 2^40 bytes: refused from the file's own length, before its contents are read.
python3 - "$ck" huge.ckpt <<'PY'
import struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
b[16:24] = struct.pack("<Q", 1 << 40)
open(sys.argv[2], "wb").write(b)
PY
set +e; "$PLATFORM" --restart huge.ckpt -q 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "the file has [0-9]* bytes, the header promises 1099511627776 and more (truncated)" err ||
  fail "a header promising 2^40 bytes: exit $rc: $(cat err)"
pass "a huge promised payload: $(cut -c1-160 err)"
# An endless FIFO (a valid checkpoint followed by endless bytes) and a device: not regular files,
# refused before a byte is read.
mkfifo endless
( cat "$ck"; exec yes ) > endless 2>/dev/null &
writer=$!
set +e; timeout 60 "$PLATFORM" --restart endless -q 2>err; rc=$?; set -e
kill $writer 2>/dev/null || true; wait $writer 2>/dev/null || true
[ $rc -eq 2 ] && grep -q "not a regular file" err || fail "an endless FIFO: exit $rc: $(cat err)"
pass "an endless FIFO: refused as not a regular file"
set +e; timeout 60 "$PLATFORM" --restart /dev/zero -q 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "not a regular file" err || fail "/dev/zero: exit $rc: $(cat err)"
pass "/dev/zero refused"
