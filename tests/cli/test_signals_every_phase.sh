# Signals honoured in every phase (docs/robustness.md, "Signals"): SIGTERM while dem_platform runs
# the software reference after the platform stops it there, with the report marked incomplete
# (exit 143); a FIFO given as an input is refused, never waited on.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
# The platform's final state file appears when the platform part is done (finish_outputs): the
# float reference runs next, for about a tenth of the platform's time.
"$PLATFORM" --config "$SRC/configs/small.ini" --set scenario.particles=3000 --set run.steps=1500 --threads 1 \
  -q --state-out s.txt --report r.json 2>err &
pid=$!
for _ in $(seq 1 60000); do [ -e s.txt ] && break; kill -0 $pid 2>/dev/null || break; sleep 0.01; done
[ -e s.txt ] || fail "the platform part did not finish: $(cat err)"
kill -TERM $pid
set +e; wait $pid; rc=$?; set -e
[ $rc -eq 143 ] || fail "SIGTERM during the software reference: exit $rc, want 143: $(cat err)"
grep -q '"complete": false' r.json || fail "the report is not marked incomplete"
grep -q '"software_time_s": null' r.json || fail "a software time from a stopped reference"
pass "SIGTERM in the software reference: exit 143, report incomplete, $(cut -c1-120 err)"
# FIFOs as inputs: refused at once (timeout 20: a wait would hit it).
mkfifo cfg.fifo ck.fifo
for args in "--config cfg.fifo" "--restart ck.fifo"; do
  set +e; timeout 20 "$PLATFORM" $args -q --no-software 2>err; rc=$?; set -e
  [ $rc -eq 2 ] && grep -q "not a regular file" err || fail "$args: exit $rc: $(cat err)"
done
for exe in dem_reference dem_functional dem_fit_host; do
  set +e; timeout 20 "$BUILD/platform/$exe" --config cfg.fifo 2>err; rc=$?; set -e
  [ $rc -eq 2 ] && grep -q "not a regular file" err || fail "$exe --config FIFO: exit $rc: $(cat err)"
done
set +e; timeout 20 "$BUILD/platform/dem_explore" --config cfg.fifo --sweep fpga.ccus=1,2 --out e 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "a FIFO" err || fail "dem_explore --config FIFO: exit $rc: $(cat err)"
pass "a FIFO as --config or --restart refused by every executable"
