# The report before the talk (docs/robustness.md, "Exit status"): the report and every final
# output are written before the summary; a reader of stdout that has gone away (a closed pipe:
# `dem_platform ... | head -1`) costs no file, and the exit status says the summary was lost (1,
# with a message), never the SIGPIPE death (141).
source "$(dirname "$0")/lib.sh"
cd "$WORK"
S=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --set run.steps=3 --no-software)
# stdout a pipe whose reader has closed: the first write to it fails (python restores SIGPIPE's
# default action in the child, as a shell pipeline has it).
closed_stdout() {
  python3 - "$@" <<'PY'
import os, subprocess, sys
r, w = os.pipe()
os.close(r)
p = subprocess.run(sys.argv[1:], stdout=w, stderr=open("err", "w"))
sys.exit(128 - p.returncode if p.returncode < 0 else p.returncode)
PY
}
set +e; closed_stdout "$PLATFORM" "${S[@]}" -v --report q.json --state-out q.txt --vtk-dir v --vtk-every 3; rc=$?; set -e
[ $rc -ne 141 ] || fail "killed by SIGPIPE (exit 141): $(cat err)"
[ $rc -eq 1 ] || fail "exit $rc, want 1: $(cat err)"
grep -q "cannot write the summary to standard output" err || fail "no message: $(cat err)"
[ -s q.json ] && grep -q '"complete": true' q.json || fail "the report was not written"
[ -s q.txt ] && [ -s v/particles.pvd ] || fail "the final outputs were not written"
pass "closed stdout: exit 1, '$(cut -c1-100 err)', report and outputs written"
# The same run with stdout open: exit 0, the same report (wall time aside).
"$PLATFORM" "${S[@]}" --report open.json >/dev/null
diff <(report_body open.json) <(report_body q.json) >/dev/null || fail "the reports differ"
pass "the report is the same with stdout open or closed"
# An input the run cannot take is exit 2 (nothing run), whichever module finds it: more boards
# than the assembly has columns.
set +e; "$PLATFORM" --config "$SRC/configs/small.ini" --set platform.boards=27 --no-software -q 2>err; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "at most one board per column" err || fail "platform.boards = 27 on 26 columns: exit $rc: $(cat err)"
pass "more boards than columns: exit 2"
