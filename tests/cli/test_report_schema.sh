# The report against its documentation: every report of a one-board run (with the float
# reference), two boards through the host and board to board, --software-on-host and
# fpga.slot_policy = nearest, three --inject-fault kinds and a restart, validates against docs/report-schema.json (JSON Schema 2020-12:
# every member, its type and range, no member undocumented); and every report key the docs list
# between "<!-- report keys -->" and "<!-- end report keys -->" (docs/user-guide.md,
# docs/multiboard.md) is in a report: a dotted name as a path, a plain one as a member somewhere.
source "$(dirname "$0")/lib.sh"
python3 -c 'import jsonschema' 2>/dev/null || { echo "SKIP: python3-jsonschema is not installed (make test installs it)"; exit 77; }
small=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=3 -q)
"$PLATFORM" "${small[@]}" --outdir one || fail "one board"
"$PLATFORM" "${small[@]}" --no-software --set platform.boards=2 --outdir host2 || fail "two boards"
"$PLATFORM" "${small[@]}" --no-software --set platform.boards=2 --set platform.exchange=peer --outdir peer2 || fail "peer"
"$PLATFORM" "${small[@]}" --software-on-host --outdir sw || fail "--software-on-host"
"$PLATFORM" "${small[@]}" --no-software --set fpga.slot_policy=nearest --set fpga.record_layout=full --outdir near || fail "nearest"
"$PLATFORM" "${small[@]}" --no-software --set platform.boards=2 --outdir fault --inject-fault bank=0,offset=7804,bit=3,step=2 \
  --inject-fault exchange=0.right,offset=40,bit=2,step=1 --inject-fault bram=0,offset=2,bit=1,step=2 || fail "faults"
"$PLATFORM" "${small[@]}" --no-software --checkpoint-dir ck --outdir ckpt || fail "checkpoint"
"$PLATFORM" --restart ck/checkpoint-000000003.ckpt --set run.steps=4 --no-software -q --outdir restart || fail "restart"
"$PLATFORM" "${small[@]}" --print-config > config.txt
python3 - "$SRC" one host2 peer2 sw near fault restart <<'PY' || fail "the reports and their documentation disagree"
import json, re, sys, jsonschema
src, dirs = sys.argv[1], sys.argv[2:]
schema = json.load(open(src + "/docs/report-schema.json"))
jsonschema.Draft202012Validator.check_schema(schema)
paths, names = set(), set()
def walk(j, p):
    if isinstance(j, dict):
        for k, v in j.items():
            names.add(k); paths.add(p + k); walk(v, p + k + ".")
    elif isinstance(j, list):
        for v in j: walk(v, p)
for d in dirs:
    r = json.load(open(d + "/report.json"))
    jsonschema.validate(r, schema)
    walk(r, "")
config_keys, section = set(), ""
for l in open("config.txt"):
    if l.startswith("["): section = l.strip()[1:-1]
    elif " = " in l: config_keys.add(section + "." + l.split(" = ")[0].strip())
bad, listed = [], 0
for doc in ("docs/user-guide.md", "docs/multiboard.md"):
    text = open(src + "/" + doc).read()
    blocks = re.findall(r"<!-- report keys -->(.*?)<!-- end report keys -->", text, re.S)
    if not blocks: bad.append(doc + ": no report key list"); continue
    for block in blocks:
        for tok in re.findall(r"`([^`]+)`", block):
            key = tok.split(" ")[0].replace("[]", "")
            if not re.fullmatch(r"[a-z][a-z0-9_.]*", key): continue  # an option, a value in quotes
            if key in config_keys: continue  # a configuration key
            if key in ("pci_bus", "board_compute"): continue  # binding_resource's values
            listed += 1
            if not (key in paths if "." in key else key in names): bad.append(doc + ": `" + tok + "` is in no report")
if bad: sys.exit("\n".join(bad))
print(f"{len(dirs)} reports valid against docs/report-schema.json; {listed} documented keys present")
PY
pass "reports match docs/report-schema.json and the docs' key lists"
