# The default run folder (runs/NNNN, taken when no --outdir is given) is checked before the run
# like every other output (docs/robustness.md, "Output paths"): the folder the run will take, its
# files against every input and other output, and nothing else inside it; a path on it that is
# not a directory refused. Each refusal exits 2 before the run, naming the path, and leaves
# nothing behind.
source "$(dirname "$0")/lib.sh"
S=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=3 --no-software -q)
refused() {  # refused WHAT PATTERN -- ARGS...: exit 2, the message matches PATTERN, no runs/0001
  local what=$1 pattern=$2; shift 3
  set +e; "$PLATFORM" "${S[@]}" "$@" 2>err; rc=$?; set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2: $(cat err)"
  grep -q -- "$pattern" err || fail "$what: the message does not say '$pattern': $(cat err)"
  [ ! -e runs/0001 ] || fail "$what: runs/0001 was made"
  pass "$what: $(cat err)"
}
# A file output on the folder the run will take: the run folder would be made there first.
mkdir runs
refused "--report on the next run folder" "--report 'runs/0001' is the directory of the run folder 'runs/0001'" -- --report runs/0001
[ ! -e runs/0001.tmp ] || fail "a temporary file was left"
# Paths inside the folder the run makes new.
refused "--vtk-dir inside the next run folder" "lies inside the run folder 'runs/0001'" -- --vtk-dir runs/0001/vtk --vtk-every 1
refused "--checkpoint-dir the next run folder" "lies inside the run folder 'runs/0001'" -- --checkpoint-dir runs/0001
rmdir runs
# 'runs' that is not a directory.
touch runs
refused "'runs' a regular file" "'runs' on its path is a regular file, not a directory" --
rm runs
ln -s /nonexistent/dir runs
set +e; "$PLATFORM" "${S[@]}" 2>err; rc=$?; set -e
[ $rc -eq 2 ] || fail "'runs' a dangling symlink: exit $rc, want 2: $(cat err)"
pass "'runs' a dangling symlink: $(cat err)"
rm runs
# The folder taken is the one checked; with runs/0001 there, runs/0002.
"$PLATFORM" "${S[@]}" || fail "a first run"
"$PLATFORM" "${S[@]}" --report runs/0001/other.json || fail "a report into an earlier run's folder"
[ -f runs/0002/report.json ] && [ -f runs/0001/other.json ] || fail "the second run did not take runs/0002: $(ls runs)"
pass "runs/0001, then runs/0002"
