# Output folders against each other and against file outputs (docs/robustness.md, "Output
# paths"): a folder that is a file another folder writes, and a file output on a folder's path,
# are refused before the run (exit 2, both options named, nothing made); folders that share a
# directory are allowed when their files cannot clash (dem_platform's four: run folder, VTK, PNG,
# checkpoints), and every file lands.
source "$(dirname "$0")/lib.sh"
S=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=3 --no-software -q)
refused() {  # refused WHAT PATTERN NEW -- ARGS...: exit 2, the message matches PATTERN, NEW not made
  local what=$1 pattern=$2 new=$3; shift 4
  set +e; "$PLATFORM" "${S[@]}" "$@" 2>err; rc=$?; set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2: $(cat err)"
  grep -q -- "$pattern" err || fail "$what: the message does not say '$pattern': $(cat err)"
  [ ! -e "$new" ] || fail "$what: $new was made"
  pass "$what: $(cat err)"
}
refused "--png-dir on a file --vtk-dir writes" "--png-dir 'd/particles.pvd' is a file --vtk-dir 'd' writes" d -- \
  --vtk-dir d --vtk-every 1 --png-dir d/particles.pvd --png-every 1
refused "--checkpoint-dir inside a file --vtk-dir writes" "is on the path of 'contacts.pvd', a file --vtk-dir 'd' writes" d -- \
  --vtk-dir d --vtk-every 1 --checkpoint-dir d/contacts.pvd/ck
refused "--report on --outdir's path" "--report 'e' is the directory of --outdir 'e'" e -- --outdir e --report e
refused "--state-out on the path of --vtk-dir" "--state-out 'f' is on the path of --vtk-dir 'f/vtk'" f -- \
  --state-out f --vtk-dir f/vtk --vtk-every 1
refused "--vcd's temporary file on --png-dir" "--vcd 'g': its temporary file 'g.tmp' is the directory of --png-dir 'g.tmp'" g.tmp -- \
  --vcd g --png-dir g.tmp --png-every 1
# dem_explore: --emit-jobs on --out's path.
set +e; "$BUILD/platform/dem_explore" --config "$SRC/configs/small.ini" --sweep fpga.ccus=1,2 --out o --emit-jobs o 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q -- "--emit-jobs 'o' is the directory of --out 'o'" err && [ ! -e o ] ||
  fail "dem_explore --emit-jobs on --out: exit $rc: $(cat err)"
pass "dem_explore --emit-jobs on --out: $(cat err)"
# Four folders on one directory: no file name in common, every file written.
"$PLATFORM" "${S[@]}" --outdir all --vtk-dir all --vtk-every 1 --png-dir all --png-every 3 --checkpoint-dir all ||
  fail "four output folders on one directory"
for f in report.json config.ini log.txt summary.txt particles.pvd contacts.pvd step_00000003.vtk step_00000003.png \
  checkpoint-000000003.ckpt; do
  [ -f "all/$f" ] || fail "all/$f missing: $(ls all)"
done
[ -z "$(ls all | grep '\.tmp$')" ] || fail "temporary files left: $(ls all)"
pass "--outdir, --vtk-dir, --png-dir and --checkpoint-dir on one directory: every file written"
