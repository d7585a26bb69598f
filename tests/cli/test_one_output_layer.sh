# The one output layer (software/io/output_set.hpp, docs/robustness.md "Output paths"): every
# executable declares the paths it reads and writes, and they are checked together before anything
# runs: an output's temporary name against the inputs, the files a directory output writes against
# the other outputs, dem_explore --emit-jobs, dem_reference's and dem_functional's outputs.
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
REFERENCE="$BUILD/platform/dem_reference"
cd "$WORK"
S=(--set scenario.particles=400 --set run.steps=3 --no-software -q)
refused() {  # refused WHAT PATTERN CMD...: exit 2, the pattern in the message
  local what=$1 pattern=$2; shift 2
  set +e; timeout 60 "$@" >out 2>err; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2 ($(cat err))"
  grep -qF -- "$pattern" err || fail "$what: message lacks '$pattern': $(cat err)"
  pass "$what: $(cut -c1-160 err)"
}
cp "$SRC/configs/small.ini" keep.ini
# An output's temporary file is an input: --config, and a checkpoint given to --restart.
cp keep.ini r.json.tmp
refused "--report r.json with --config r.json.tmp" "its temporary file is the --config input" \
  "$PLATFORM" --config r.json.tmp "${S[@]}" --report r.json
cmp -s r.json.tmp keep.ini || fail "the configuration was overwritten"
"$PLATFORM" --config keep.ini "${S[@]}" --checkpoint-every 2 --checkpoint-dir ck
cp ck/checkpoint-000000002.ckpt s.txt.tmp
refused "--state-out s.txt with --restart s.txt.tmp" "its temporary file is the --restart input" \
  "$PLATFORM" --restart s.txt.tmp --no-software -q --state-out s.txt
cmp -s s.txt.tmp ck/checkpoint-000000002.ckpt || fail "the checkpoint was overwritten"
# A file a directory output writes: the ParaView index, an image, a checkpoint this run reaches.
refused "--report onto --vtk-dir's particles.pvd" "is a file --vtk-dir 'd' writes" \
  "$PLATFORM" --config keep.ini "${S[@]}" --vtk-dir d --vtk-every 1 --report d/particles.pvd
[ ! -e d ] || fail "the refused run made its --vtk-dir"
refused "--state-out onto --png-dir's first image" "is a file --png-dir" \
  "$PLATFORM" --config keep.ini "${S[@]}" --png-dir p --png-every 1 --state-out p/step_00000000.png
refused "--report onto a checkpoint the run writes" "is a file --checkpoint-dir" \
  "$PLATFORM" --config keep.ini "${S[@]}" --checkpoint-every 1 --checkpoint-dir c2 --report c2/checkpoint-000000002.ckpt
# A directory output that would write over an input, and one holding a directory where it writes.
mkdir -p v && cp keep.ini v/contacts.pvd
refused "--vtk-dir whose contacts.pvd is the --config" "would write over the --config input" \
  "$PLATFORM" --config v/contacts.pvd "${S[@]}" --vtk-dir v --vtk-every 1
mkdir -p w/step_00000001.vtk
refused "--vtk-dir holding a directory of a VTK file's name" "it holds 'step_00000001.vtk', a directory" \
  "$PLATFORM" --config keep.ini "${S[@]}" --vtk-dir w --vtk-every 1
# dem_explore --emit-jobs onto its own --config, onto a device.
cp keep.ini sweep.ini
refused "dem_explore --emit-jobs onto the --config" "is the --config input" \
  "$EXPLORE" --config sweep.ini --sweep fpga.ccus=1,2 --out sw --emit-jobs sweep.ini
cmp -s sweep.ini keep.ini || fail "dem_explore overwrote its configuration"
if [ "$(id -u)" -eq 0 ] && mknod chr c 1 3 2>/dev/null; then
  refused "dem_explore --emit-jobs onto a character device" "is a character device" \
    "$EXPLORE" --config sweep.ini --sweep fpga.ccus=1,2 --out sw --emit-jobs chr
  [ -c chr ] || fail "the device was replaced by a file"
fi
# dem_reference and dem_functional: onto the config, through a symlink, into a missing folder,
# onto a full device.
R=(--config keep.ini --set scenario.particles=400 --set run.steps=3)
refused "dem_reference --measures onto its --config" "is the --config input" "$REFERENCE" "${R[@]}" --measures keep.ini
cmp -s keep.ini "$SRC/configs/small.ini" || fail "dem_reference overwrote its configuration"
echo target > target; ln -s target link
refused "dem_reference --lammps-in through a symlink" "is a symbolic link" \
  "$REFERENCE" "${R[@]}" --lammps-data a.data --lammps-in link
[ "$(cat target)" = target ] || fail "written through the symlink"
refused "dem_reference --measures into a missing folder" "cannot write into its directory 'missing'" \
  "$REFERENCE" "${R[@]}" --measures missing/m.csv
refused "dem_reference --measures onto /dev/full" "is a character device" "$REFERENCE" "${R[@]}" --measures /dev/full
refused "dem_functional --state-out onto its --config" "is the --config input" "$FUNCTIONAL" "${R[@]}" --state-out keep.ini
refused "dem_functional --state-out through a symlink" "is a symbolic link" "$FUNCTIONAL" "${R[@]}" --state-out link
refused "dem_functional --state-out into a missing folder" "cannot write into its directory" \
  "$FUNCTIONAL" "${R[@]}" --state-out missing/s.txt
refused "dem_functional --state-out onto /dev/full" "is a character device" "$FUNCTIONAL" "${R[@]}" --state-out /dev/full
cmp -s keep.ini "$SRC/configs/small.ini" || fail "a configuration was overwritten"
# A read-only output is kept unless --force.
echo old > ro.txt; chmod 444 ro.txt
refused "--state-out onto a read-only file" "is a read-only file" "$FUNCTIONAL" "${R[@]}" --state-out ro.txt
[ "$(cat ro.txt)" = old ] || fail "the read-only file was replaced"
"$FUNCTIONAL" "${R[@]}" --state-out ro.txt --force >/dev/null || fail "--force: the read-only file not replaced"
[ "$(cat ro.txt)" != old ] || fail "--force did not replace the read-only file"
pass "--force replaces a read-only output"
# The checks pass for an ordinary run of each, and its outputs are written.
"$REFERENCE" "${R[@]}" --measures m.csv >/dev/null
[ -s m.csv ] && [ ! -e m.csv.tmp ] || fail "dem_reference's outputs"
"$PLATFORM" --config keep.ini "${S[@]}" --vtk-dir d --vtk-every 1 --report d/r.json
[ -s d/r.json ] && [ -s d/particles.pvd ] || fail "a report inside --vtk-dir"
pass "ordinary runs write their outputs (a report beside the VTK files included)"
