# Checkpoints checked before they are read (docs/robustness.md, "Checkpoints"): the checksum over
# the whole file comes before its contents, so a corrupted configuration text is reported as a
# corrupted file, not as a configuration error; a resumed sweep continues the points a signal
# stopped from their checkpoints instead of from step 0.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
cd "$WORK"
"$PLATFORM" --config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=4 --no-software -q \
  --checkpoint-every 2 --checkpoint-dir ck
# One byte of the configuration text ("particles = 400" becomes "particles = 4x0").
python3 - ck/checkpoint-000000002.ckpt bad.ckpt <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read())
i = b.find(b"particles = 400")
assert i > 0
b[i + len("particles = 4")] = ord("x")
open(sys.argv[2], "wb").write(b)
PY
set +e; "$PLATFORM" --restart bad.ckpt --no-software -q 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "checksum mismatch (the file is corrupted)" err || fail "corrupted configuration text: exit $rc: $(cat err)"
pass "a corrupted configuration text: $(cut -c1-120 err)"
# A sweep stopped by SIGTERM, then resumed: the stopped point goes on from its checkpoint (the
# command it ran is in its run_args.txt).
sweep=(--config "$SRC/configs/small.ini" --set scenario.particles=2000 --sweep run.steps=3000 --out sw --jobs 1 --threads 1 -q)
"$EXPLORE" "${sweep[@]}" 2>err &
pid=$!
# Once the point's step log has passed step 10 (the simulation runs, its handlers are in place).
for _ in $(seq 1 30000); do
  [ "$(grep -c '^ *[1-9][0-9]* ' sw/points/*/log.txt 2>/dev/null)" -ge 1 ] 2>/dev/null && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.01
done
kill -TERM $pid
set +e; wait $pid; rc=$?; set -e
[ $rc -eq 143 ] || fail "the stopped sweep: exit $rc: $(cat err)"
ck=$(ls sw/points/*/checkpoint-*.ckpt 2>/dev/null | tail -1)
[ -n "$ck" ] || fail "no checkpoint in the stopped point's directory"
d=$(dirname "$ck")
"$EXPLORE" "${sweep[@]}"
grep -qx -- "--restart" "$d/run_args.txt" && grep -q "/$(basename "$ck")$" "$d/run_args.txt" ||
  fail "the point was not continued from $ck: $(tr '\n' ' ' < "$d/run_args.txt")"
[ "$(json_num "$d/report.json" steps)" = 3000 ] && grep -q '"complete": true' "$d/report.json" ||
  fail "the resumed point did not reach step 3000"
pass "a stopped sweep resumed from $(basename "$ck")"
