# --timeline FILE writes a Chrome trace-event JSON (Perfetto UI) of the --trace-steps window:
# parsed back with python3's json module, every unit, RAM, bank and the bus appear as tracks,
# slices never overlap within a track, times lie inside the run's simulated time, the FSM
# states are named, the units' busy slices add up to the report's busy time, several boards
# are processes of their own, two runs give the same bytes; the byte cap, an unwritable path
# and a full disk fail with a clear message and leave no file.
source "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null || { echo "python3 missing: skipped"; exit 77; }
CFG=(--config "$SRC/configs/small.ini" --set run.steps=3 --set fpga.ccus=3 --no-software -q)

"$PLATFORM" "${CFG[@]}" --timeline "$WORK/all.json" --trace-steps 0:2 --report "$WORK/r.json" \
  2> "$WORK/log" || fail "run with --timeline failed: $(tail -3 "$WORK/log")"
[ ! -e "$WORK/all.json.tmp" ] || fail "the .tmp file was left behind"
sim=$(json_num "$WORK/r.json" simulated_time_s)
busy=""
for u in contact_check_unit0 force_update_unit movement_update_unit interface_unit write_back_unit; do
  busy="$busy $u=$(json_in "$WORK/r.json" "$u" busy_s)"
done

python3 - "$WORK/all.json" "$sim" "$busy" <<'PY' || fail "the timeline's events are wrong (above)"
import json, sys
d = json.load(open(sys.argv[1]))
sim_us = float(sys.argv[2]) * 1e6
busy = dict(kv.split("=") for kv in sys.argv[3].split())
ev = d["traceEvents"]
procs = {e["pid"]: e["args"]["name"] for e in ev if e["ph"] == "M" and e["name"] == "process_name"}
names = {(e["pid"], e["tid"]): e["args"]["name"] for e in ev if e["ph"] == "M" and e["name"] == "thread_name"}
bad = []
def check(c, msg):
    if not c: bad.append(msg)
check(procs == {0: "PCI bus", 1: "board 0"}, "processes %s" % procs)
want = ["control_unit", "contact_check_unit0", "contact_check_unit1", "contact_check_unit2",
        "force_update_unit", "movement_update_unit", "interface_unit", "write_back_unit", "dma"]
want += ["bram%d" % i for i in range(6)] + ["sram_bank%d" % i for i in range(4)]
board0 = {n: k for k, n in names.items() if k[0] == 1}
for w in want: check(w in board0, "no track " + w)
check("contact_check_unit3" not in board0, "a 4th CCU with fpga.ccus=3")
check((0, next((k[1] for k, n in names.items() if n == "pci_bus"), -1)) in names, "no pci_bus track")
slices = {}
for e in ev:
    if e["ph"] == "X":
        slices.setdefault((e["pid"], e["tid"]), []).append(e)
        check(0 <= e["ts"] and e["ts"] + e["dur"] <= sim_us + 1e-6,
              "slice outside 0..%g us: %s" % (sim_us, e))
    if e["ph"] == "C":
        check(0 <= e["ts"] <= sim_us + 1e-6, "counter outside the run: %s" % e)
for k, s in slices.items():
    s.sort(key=lambda e: e["ts"])
    for a, b in zip(s, s[1:]):
        check(a["ts"] + a["dur"] <= b["ts"] + 1e-6, "overlap on %s: %s / %s" % (names[k], a, b))
# Every unit works on named columns; its busy slices add up to the report's busy time.
for u in ["contact_check_unit0", "contact_check_unit1", "force_update_unit", "movement_update_unit",
          "interface_unit", "write_back_unit"]:
    s = slices.get(board0.get(u), [])
    check(s and all(e["name"].startswith("column ") for e in s), u + ": no column slices")
    if u in busy:
        total = sum(e["dur"] for e in s) * 1e-6
        check(abs(total - float(busy[u])) <= 1e-9 + 1e-9 * float(busy[u]),
              "%s busy %.12g s in the timeline, %s s in the report" % (u, total, busy[u]))
fsm = {e["name"] for e in slices.get(board0["control_unit"], [])}
check({"PRIME", "STREAM", "DRAIN"} <= fsm <= {"IDLE", "PRIME", "STREAM", "DRAIN", "STEP_END", "DONE"},
      "FSM states %s" % fsm)
owners = {e["name"] for k, s in slices.items() if names[k].startswith("sram_bank") for e in s}
check(owners <= {"host", "fpga"} and "fpga" in owners, "bank owners %s" % owners)
bus = {e["name"] for k, s in slices.items() if names[k] == "pci_bus" for e in s}
check(bus == {"board0.dma", "host_cpu"}, "bus owners %s" % bus)
counters = {e["name"] for e in ev if e["ph"] == "C"}
check({"pci_bus.burst_bytes", "control_unit.step", "bram0.ports"} <= counters, "counters %s" % counters)
check(max(e["args"]["value"] for e in ev if e["ph"] == "C" and e["name"] == "pci_bus.burst_bytes") > 0,
      "no burst bytes")
for b in bad: print("  " + b)
print("%d events, %d tracks with slices" % (len(ev), len(slices)))
sys.exit(1 if bad else 0)
PY
pass "timeline of steps 0..2: every track, no overlap, inside ${sim} s, FSM named, busy = report"

# The window: 1:1 starts where 0:0 ends; the same run twice gives the same bytes.
"$PLATFORM" "${CFG[@]}" --timeline "$WORK/s0.json" 2>/dev/null || fail "run 0:0 failed"
"$PLATFORM" "${CFG[@]}" --timeline "$WORK/s1.json" --trace-steps 1:1 2>/dev/null || fail "run 1:1 failed"
"$PLATFORM" "${CFG[@]}" --timeline "$WORK/s1b.json" --trace-steps 1:1 2>/dev/null || fail "run 1:1 failed"
cmp -s "$WORK/s1.json" "$WORK/s1b.json" || fail "two runs gave different timelines"
python3 - "$WORK/s0.json" "$WORK/s1.json" <<'PY' || fail "window 1:1 does not follow 0:0"
import json, sys
def span(f):
    ev = [e for e in json.load(open(f))["traceEvents"] if e["ph"] == "X"]
    return min(e["ts"] for e in ev), max(e["ts"] + e["dur"] for e in ev)
a, b = span(sys.argv[1]), span(sys.argv[2])
print("0:0 %.3f..%.3f us, 1:1 %.3f..%.3f us" % (a + b))
sys.exit(0 if abs(b[0] - a[1]) < 1e-6 and b[1] > b[0] else 1)
PY
pass "window 1:1 opens where 0:0 closes; identical bytes from two runs"

# Several boards: one process each, every board's units present.
"$PLATFORM" "${CFG[@]}" --set platform.boards=2 --timeline "$WORK/mb.json" 2>/dev/null || fail "2-board run failed"
python3 - "$WORK/mb.json" <<'PY' || fail "2-board timeline lacks a board"
import json, sys
ev = json.load(open(sys.argv[1]))["traceEvents"]
procs = {e["pid"]: e["args"]["name"] for e in ev if e["ph"] == "M" and e["name"] == "process_name"}
busy = {e["pid"] for e in ev if e["ph"] == "X" and e["name"].startswith("column ")}
print(procs, sorted(busy))
sys.exit(0 if procs == {0: "PCI bus", 1: "board 0", 2: "board 1"} and busy == {1, 2} else 1)
PY
pass "two boards: processes board 0 and board 1, both with unit slices"

# Refusals: the cap, a missing directory, a full disk (SIGXFSZ ignored: EFBIG instead of a kill).
refuse() {  # refuse "what" "expected text" FILE cmd...
  local what=$1 want=$2 file=$3; shift 3
  set +e
  local out; out=$("$@" 2>&1); local rc=$?
  set -e
  [ $rc -ne 0 ] || fail "$what: exit code 0"
  echo "$out" | grep -qF -- "$want" || fail "$what: message lacks '$want': $out"
  [ ! -e "$file" ] && [ ! -e "$file.tmp" ] || fail "$what: $file or $file.tmp left behind"
  pass "$what (exit $rc): $(echo "$out" | grep -m1 dem_platform | cut -c1-150)"
}
refuse "--timeline-max-bytes 1000" "cap of 1000 bytes (--timeline-max-bytes)" "$WORK/cap.json" \
  "$PLATFORM" "${CFG[@]}" --timeline "$WORK/cap.json" --timeline-max-bytes 1000
refuse "--timeline into a missing directory" "--timeline '/nonexistent/t.json': cannot write into its directory '/nonexistent': No such file or directory" \
  /nonexistent/t.json "$PLATFORM" "${CFG[@]}" --timeline /nonexistent/t.json
refuse "--timeline on a full disk" "File too large" "$WORK/full.json" \
  bash -c 'trap "" XFSZ; ulimit -f 1; exec "$0" "$@"' "$PLATFORM" "${CFG[@]}" --timeline "$WORK/full.json"
refuse "--trace-steps past the run" "--trace-steps '0:3': allowed: A:B (steps A to B) or A (step A alone), plain digits, 0 <= A <= B < run.steps = 3" \
  "$WORK/late.json" "$PLATFORM" "${CFG[@]}" --timeline "$WORK/late.json" --trace-steps 0:3
