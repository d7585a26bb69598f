# Every command README.md and docs/user-guide.md show runs, in their order, from a directory laid
# out as the repository's top (configs/, scripts/, traces/, tests/, build/release = this build),
# so that the docs cannot go stale: the README's table's first column and every command line of
# the fenced blocks (a line that starts with a program: build/release/, scripts/, make, mkdir, ls,
# cat, python3, gtkwave, xvfb-run, PRESET=; after "$ " where a block shows a prompt). Long runs are
# shortened: configs/benchmark.ini runs 2,000 particles for 10 steps, a sweep 400 particles for 2
# steps, the soak, the board sweep and the LAMMPS comparison on their scaled-down arguments. What
# is not run, and why: `make test`, `make bench` and `make synth` (the suite itself, minutes of
# benchmarks and of Yosys;
# `make -n` checks their recipes), GTKWave and ParaView (viewers; the files they open are checked),
# dem_fit_host (tests/cli/test_host_fit.sh runs that very command). A command that starts with a
# program this list does not know fails the test, so a new command must be added here.
source "$(dirname "$0")/lib.sh"
mkdir root && cd root
for d in configs scripts traces tests; do ln -s "$SRC/$d" "$d"; done
mkdir build && ln -s "$BUILD" build/release
python3 - "$SRC" > "$WORK/commands" <<'PY'
import re, sys
src = sys.argv[1]
heads = ("build/release/", "scripts/", "make", "mkdir ", "ls ", "cat ", "python3 ", "gtkwave ",
         "xvfb-run ", "PRESET=", "... --")
def commands(path, table):
    out, block, prompt = [], None, False
    lines = open(f"{src}/{path}").read().split("\n")
    for line in lines:
        if line.strip().startswith("```"):
            if block is None:
                block = []
            else:
                prompt = any(l.startswith("$ ") for l in block)
                joined, cur = [], ""
                for l in block:
                    cur += l.rstrip("\\").rstrip() + " " if l.endswith("\\") else l
                    if not l.endswith("\\"): joined.append(cur.strip()); cur = ""
                for l in joined:
                    if prompt:
                        if l.startswith("$ "): out.append(l[2:])
                    elif l.startswith(heads): out.append(l)
                block = None
            continue
        if block is not None:
            block.append(line.strip() if line.startswith("  ") else line)
        elif table and line.startswith("| `"):
            cell = line.split("|")[1].strip()
            m = re.fullmatch(r"`([^`]+)`", cell)
            if m and m.group(1).startswith(heads): out.append(m.group(1))
    return out
for path, table in (("README.md", True), ("docs/user-guide.md", False)):
    for c in commands(path, table):
        print(path + "\t" + c.split(" #")[0].strip())
PY
[ "$(wc -l < "$WORK/commands")" -gt 30 ] || fail "too few commands found in the docs: $(cat "$WORK/commands")"
bench="build/release/platform/dem_platform --config configs/benchmark.ini"
short_bench=(--set scenario.particles=2000 --set run.steps=10)
n=0
while IFS=$'\t' read -r doc cmd; do
  run="$cmd" ok="0"
  case "$cmd" in
    "make run") run="build/release/platform/dem_platform --config configs/small.ini"
      make -s -n -C "$SRC" run | grep -q "platform/dem_platform --config configs/small.ini" || fail "make run does not run small.ini" ;;
    "make test"|"make bench"|"make synth"|"PRESET=sanitize make test")
      (cd "$SRC" && env ${cmd%%make*} make -s -n ${cmd##*make } >/dev/null) || fail "$doc: $cmd: no such target"; continue ;;
    gtkwave*) for f in ${cmd#gtkwave }; do [ -s "$f" ] || fail "$doc: $cmd: no $f"; done; continue ;;
    xvfb-run*) [ -s out/vtk/particles.pvd ] || fail "$doc: $cmd: no out/vtk/particles.pvd"; continue ;;
    build/release/platform/dem_fit_host*)
      grep -q 'dem_fit_host" --config "$SRC/configs/benchmark.ini"' "$SRC/tests/cli/test_host_fit.sh" || fail "$cmd is not in test_host_fit.sh"; continue ;;
    "..."*) run="$bench ${cmd#... }" ;;
  esac
  # Shortening options go before a pipe: $pre is the command, $post the pipe that follows.
  pre=${run%% | *} post=${run#"${run%% | *}"}
  case "$pre" in
    *"--restart "*) ;;
    *dem_platform*configs/benchmark.ini*) pre="$pre ${short_bench[*]}" ;;
    *dem_explore*) pre="${pre//--config FILE/--config configs/small.ini}"; pre="${pre//--out DIR/--out out/sweep}"
      pre="$pre --steps 2 --set scenario.particles=400" ;;
    *dem_reference*) pre="$pre --steps 20" ;;
    *) pre="${pre//--config FILE/--config configs/small.ini}" ;;
  esac
  run="$pre$post"
  case "$run" in
    scripts/board_sweep.sh*) run="scripts/board_sweep.sh build/release 2000 2 1 2" ;;
    scripts/lammps_compare.sh*) command -v lmp >/dev/null || { echo "skip (no lmp): $cmd"; continue; }
      run="scripts/lammps_compare.sh build/release out/lammps 100 50 2" ;;
    *--strict*) ok="0 3" ;;
    *"--set fpga.ccus=0"*) ok="2" ;;
  esac
  set +e; bash -c "$run" >"$WORK/out" 2>&1; rc=$?; set -e
  [[ " $ok " == *" $rc "* ]] || fail "$doc: '$cmd' (run as '$run'): exit $rc: $(tail -5 "$WORK/out")"
  n=$((n + 1))
done < "$WORK/commands"
[ -f runs/0001/log.txt ] && [ -f runs/0001/config.ini ] || fail "no runs/0001 after the README's make run"
pass "$n commands of README.md and docs/user-guide.md run ($(wc -l < "$WORK/commands") found)"
