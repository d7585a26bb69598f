# One number parser (software/io/numbers.hpp, docs/robustness.md "Numbers"): decimal digits only
# (no octal, no 0x, no leading zero), the whole string, range-checked, and each key of the
# --inject-fault spec once, for every numeric option; --set twice for one key is last-wins,
# shown by --print-config.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
REFERENCE="$BUILD/platform/dem_reference"
cd "$WORK"
S=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=6 --no-software -q)
refused() {  # refused WHAT PATTERN CMD...: exit 2 before the run, the pattern in the message
  local what=$1 pattern=$2; shift 2
  set +e; timeout 60 "$@" >out 2>err; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2 ($(cat err))"
  grep -qF -- "$pattern" err || fail "$what: message lacks '$pattern': $(cat err)"
  pass "$what: $(cut -c1-140 err)"
}
F=bank=0,bit=3,step=5
refused "offset=010 (octal before)" "offset= '010': allowed: 0 .. " "$PLATFORM" "${S[@]}" --inject-fault $F,offset=010
refused "bank=0x1" "bank= '0x1': allowed: 0 .. 3" "$PLATFORM" "${S[@]}" --inject-fault bank=0x1,offset=10,bit=3,step=5
refused "offset=+8" "offset= '+8'" "$PLATFORM" "${S[@]}" --inject-fault $F,offset=+8
refused "a repeated key" "offset= is given twice" "$PLATFORM" "${S[@]}" --inject-fault $F,offset=8,offset=9
refused "--vcd-max-bytes -1" "--vcd-max-bytes '-1': allowed: 1 .. " "$PLATFORM" "${S[@]}" --vcd v.vcd --vcd-max-bytes -1
refused "--threads 2x" "--threads '2x': allowed: 1 .. 256" "$PLATFORM" "${S[@]}" --threads 2x
refused "--png-size 0x100" "--png-size '0x100'" "$PLATFORM" "${S[@]}" --png-dir p --png-every 1 --png-size 0x100
refused "--png-speed-max nan" "--png-speed-max 'nan'" "$PLATFORM" "${S[@]}" --png-dir p --png-every 1 --png-speed-max nan
refused "dem_explore --steps -3" "--steps '-3': allowed: 1 .. " "$EXPLORE" --config "$SRC/configs/small.ini" --sweep fpga.ccus=1,2 --out e --steps -3
refused "dem_explore --jobs 1e3" "--jobs '1e3'" "$EXPLORE" --config "$SRC/configs/small.ini" --sweep fpga.ccus=1,2 --out e --jobs 1e3
[ ! -e e ] || fail "dem_explore made its --out before refusing"
refused "dem_reference --every 0x10" "--every '0x10'" "$REFERENCE" "${S[@]:0:6}" --every 0x10
# --set twice for one key: the last wins, and --print-config says so.
"$PLATFORM" "${S[@]}" --set run.steps=4 --print-config >pc.txt
grep -qx "# --set run.steps given 2 times (6, 4): the last, 4, wins" pc.txt && grep -qx "steps = 4 *# --set 'run.steps=4'" pc.txt ||
  fail "--set twice: $(head -3 pc.txt)"
pass "--set twice: $(head -1 pc.txt)"
# The forms that are numbers still are.
"$PLATFORM" "${S[@]}" --inject-fault bank=0,offset=7804,bit=3,step=5 --threads 1 --report r.json
grep -q '"offset": 7804' r.json || fail "a decimal offset not taken"
pass "decimal numbers are taken"
