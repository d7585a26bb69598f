# Output paths (docs/robustness.md, "Output paths"): checked before the simulation starts, in the
# user's words (never a .tmp name); nothing that is not a regular file is replaced (a symlink,
# a FIFO, a device, a directory); two outputs, or an output and an input, on one path are refused;
# a directory output is created, a file output's missing directory is refused before the run.
source "$(dirname "$0")/lib.sh"
steps=(--set run.steps=2)
run=(--config "$SRC/configs/small.ini" --no-software -q)
refuse() {  # refuse WHAT PATTERN ARGS...: exit 2 (before the run), the pattern in the message
  local what=$1 pattern=$2; shift 2
  set +e; "$PLATFORM" "${run[@]}" "${steps[@]}" "$@" >"$WORK/out" 2>"$WORK/err"; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2 ($(cat "$WORK/err"))"
  grep -qF -- "$pattern" "$WORK/err" || fail "$what: message lacks '$pattern': $(cat "$WORK/err")"
  [ "${ALLOW_TMP:-0}" = 1 ] || ! grep -q "\.tmp'" "$WORK/err" || fail "$what: the message names a .tmp file: $(cat "$WORK/err")"
  pass "$what: $(cut -c1-150 "$WORK/err")"
}
# A character device of our own (the same as /dev/full): not turned into a regular file.
if [ "$(id -u)" -eq 0 ] && mknod "$WORK/full" c 1 7 2>/dev/null; then
  refuse "--report onto a character device" "is a character device" --report "$WORK/full"
  [ -c "$WORK/full" ] || fail "the device was replaced"
else
  echo "not root (or no mknod): the device case is skipped"
fi
mkfifo "$WORK/fifo"
refuse "--state-out onto a FIFO" "is a FIFO" --state-out "$WORK/fifo"
[ -p "$WORK/fifo" ] || fail "the FIFO was replaced"
echo keep > "$WORK/target"; ln -s "$WORK/target" "$WORK/link"
refuse "--report onto a symlink" "is a symbolic link" --report "$WORK/link"
[ -L "$WORK/link" ] && [ "$(cat "$WORK/target")" = keep ] || fail "the symlink or its target changed"
mkdir "$WORK/dir"
refuse "--state-out onto a directory" "is a directory" --state-out "$WORK/dir"
refuse "--vtk-dir onto a regular file" "is a regular file" --vtk-every 1 --vtk-dir "$WORK/target"
ln -s "$WORK/target" "$WORK/report.json.tmp"
ALLOW_TMP=1 refuse "a symlink where the temporary file goes" "its temporary file" --report "$WORK/report.json"
[ "$(cat "$WORK/target")" = keep ] || fail "written through the .tmp symlink"
rm "$WORK/report.json.tmp"
# The same path twice, or an input as an output.
refuse "--report and --state-out on one path" "--report and --state-out name the same path" \
  --report "$WORK/same" --state-out "$WORK/./same"
refuse "--timeline and --vcd on one path" "name the same path" --timeline "$WORK/t" --vcd "$WORK/dir/../t" --trace-steps 0
cp "$SRC/configs/small.ini" "$WORK/in.ini"
set +e; "$PLATFORM" --config "$WORK/in.ini" --set run.steps=2 --no-software -q --report "$WORK/in.ini" 2>"$WORK/err"; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "is the --config input" "$WORK/err" || fail "--report onto the --config input: exit $rc: $(cat "$WORK/err")"
cmp -s "$WORK/in.ini" "$SRC/configs/small.ini" || fail "the configuration file was overwritten"
pass "--report onto the --config input refused, the file intact"
# A missing directory fails before the run (a run of 10^6 steps would take minutes), naming the
# user's path, for every file output.
for o in --report --state-out --vcd --timeline --debugger; do
  start=$(date +%s)
  set +e; "$PLATFORM" "${run[@]}" --set run.steps=1000000 $o "$WORK/missing/x" 2>"$WORK/err"; rc=$?; set -e
  [ $rc -eq 2 ] || fail "$o into a missing directory: exit $rc: $(cat "$WORK/err")"
  [ $(( $(date +%s) - start )) -lt 30 ] || fail "$o into a missing directory: refused only after the run"
  grep -qF -- "$o '$WORK/missing/x': cannot write into its directory '$WORK/missing'" "$WORK/err" ||
    fail "$o: $(cat "$WORK/err")"
done
[ ! -e "$WORK/missing" ] || fail "a file output's directory was created"
pass "a missing directory is refused before the run for --report, --state-out, --vcd, --timeline, --debugger"
# Directory outputs are created, with their parents.
"$PLATFORM" "${run[@]}" "${steps[@]}" --png-every 2 --png-dir "$WORK/o/png" --vtk-every 2 --vtk-dir "$WORK/o/vtk" \
  --checkpoint-every 2 --checkpoint-dir "$WORK/o/ckpt" >/dev/null || fail "directory outputs"
[ -d "$WORK/o/png" ] && [ -d "$WORK/o/vtk" ] && [ -f "$WORK/o/ckpt/checkpoint-000000002.ckpt" ] || fail "directories not created"
pass "directory outputs created"
# dem_functional --state-out follows the same rules: a symlink, a FIFO or a symlink where its
# temporary file goes is refused before the run (exit 2), a missing directory too; a new name is
# written whole.
echo keep > "$WORK/ftarget"; ln -s "$WORK/ftarget" "$WORK/flink"; mkfifo "$WORK/ffifo"
ln -s "$WORK/ftarget" "$WORK/fstate.txt.tmp"
for p in "$WORK/flink" "$WORK/ffifo" "$WORK/fstate.txt" "$WORK/fmissing/x"; do
  set +e; "$FUNCTIONAL" --config "$SRC/configs/small.ini" --set run.steps=2 --state-out "$p" 2>"$WORK/err" >/dev/null; rc=$?; set -e
  [ $rc -eq 2 ] || fail "dem_functional --state-out $p: exit $rc: $(cat "$WORK/err")"
  grep -qF -- "--state-out '$p'" "$WORK/err" || fail "dem_functional: message does not name the path: $(cat "$WORK/err")"
done
[ "$(cat "$WORK/ftarget")" = keep ] && [ -L "$WORK/flink" ] && [ -p "$WORK/ffifo" ] || fail "dem_functional replaced or wrote through an output"
rm -f "$WORK/fstate.txt.tmp"
"$FUNCTIONAL" --config "$SRC/configs/small.ini" --set run.steps=2 --state-out "$WORK/fstate.txt" >/dev/null ||
  fail "dem_functional --state-out a new name"
[ -s "$WORK/fstate.txt" ] && [ ! -e "$WORK/fstate.txt.tmp" ] || fail "dem_functional: state not written whole"
pass "dem_functional --state-out: symlink, FIFO, a .tmp symlink and a missing directory refused; a new name written"
