# dem_explore --emit-jobs on a real Slurm: a one-node cluster (munged, slurmctld, slurmd) started
# here from a generated slurm.conf with this machine's CPUs and memory, all its state, ports,
# socket and key in a private directory. The emitted jobs run as a Slurm array (sbatch --wait);
# --collect then gives the built-in runner's results. A second round removes one point's results
# (a node that failed mid-point), emits again (only that point), reruns it through Slurm and must
# give the same results again. The daemons are stopped and the directory removed on every exit.
# docs/exploration.md, "On a Slurm cluster".
source "$(dirname "$0")/lib.sh"
EXPLORE="$BUILD/platform/dem_explore"
[ "$(id -u)" -eq 0 ] || { echo "SKIP: the one-node Slurm cluster runs its daemons as root"; exit 77; }
for c in munged mungekey munge slurmctld slurmd sbatch scontrol sinfo squeue scancel; do
  command -v "$c" >/dev/null ||
    fail "$c not found (Debian packages munge, slurmctld, slurmd, slurm-client: scripts/debian-packages.txt)"
done

# Private cluster directory: short (the munge socket path must fit a sockaddr_un) and
# world-executable (munged insists on it for the socket's directory); the key stays 0600.
C=$(mktemp -d /tmp/demvp-slurm.XXXXXX)
chmod 755 "$C"
pids=()
alive() { [ -r "/proc/$1/stat" ] && [ "$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null)" != Z ]; }
cleanup() {
  local rc=$? conf="$C/slurm.conf" p e k
  trap - EXIT INT TERM
  unset SLURM_CONF
  if [ ${#pids[@]} -gt 1 ]; then  # the controller was started: cancel whatever is left of ours
    SLURM_CONF="$conf" timeout 10 scancel --quiet --full -u root 2>/dev/null || true
  fi
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do alive "$p" || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  # Job steps our slurmd left behind (slurmstepd and the tasks) carry our SLURM_CONF.
  local left=()
  for e in $(grep -lzxF "SLURM_CONF=$conf" /proc/[0-9]*/environ 2>/dev/null); do
    p=${e#/proc/}; p=${p%/environ}
    [ "$p" != $$ ] && kill -9 "$p" 2>/dev/null && left+=("$p")
  done
  for p in "${left[@]}"; do
    for _ in $(seq 50); do alive "$p" || break; sleep 0.1; done
  done
  rm -rf "$C" "$WORK"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

logs() {
  for f in "$C"/*.log; do [ -f "$f" ] && { echo "---- $f (last 30 lines)"; tail -n 30 "$f"; }; done >&2
}
die() { echo "FAIL: $*" >&2; logs; exit 1; }
# wait_up WHAT SECONDS PID COMMAND...: until COMMAND succeeds; fails at once if PID has exited.
wait_up() {
  local what=$1 secs=$2 pid=$3 t0=$SECONDS
  shift 3
  until "$@" >/dev/null 2>&1; do
    alive "$pid" || die "$what exited during start-up"
    [ $((SECONDS - t0)) -lt "$secs" ] || die "$what did not come up within $secs s"
    sleep 0.2
  done
}

# Two free TCP ports, away from Slurm's defaults (6817, 6818).
free_port() {
  local p
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 40000))
    [ "$p" != "${1:-}" ] && [ -z "$(ss -Hltn "sport = :$p" 2>/dev/null)" ] && { echo "$p"; return; }
  done
  return 1
}
ctld_port=$(free_port) || fail "no free TCP port"
slurmd_port=$(free_port "$ctld_port") || fail "no free TCP port"

# MUNGE with its own key and socket.
mungekey --create --keyfile="$C/munge.key" || fail "mungekey failed"
munged -F --socket="$C/munge.sock" --key-file="$C/munge.key" --pid-file="$C/munged.pid" \
  --seed-file="$C/munged.seed" >"$C/munged.log" 2>&1 &
pids+=($!)
munge_ok() { munge -n -S "$C/munge.sock" | unmunge -S "$C/munge.sock"; }
wait_up munged 10 "${pids[0]}" munge_ok

# slurm.conf: this machine as the only node, with what slurmd -C detects (CPUs, sockets, cores,
# threads, RealMemory).
node=$(hostname -s)
nodeline=$(slurmd -C 2>/dev/null | grep -m1 '^NodeName=') || fail "slurmd -C printed no node line"
nodeline="NodeName=$node ${nodeline#NodeName=* }"
cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$nodeline")
mkdir -p "$C/state" "$C/spool" "$C/out"
cat >"$C/slurm.conf" <<EOF
# One-node test cluster of tests/cli/test_explore_slurm.sh (generated).
ClusterName=demvp$$
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$C/munge.sock
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/slurmctld.pid
SlurmdPidFile=$C/slurmd.pid
SlurmctldLogFile=$C/slurmctld.log
SlurmdLogFile=$C/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
$nodeline NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=demvp Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$C/slurm.conf"
slurmctld -D -i -f "$C/slurm.conf" >/dev/null 2>"$C/slurmctld.stderr.log" &
pids+=($!)
ctld_up() { scontrol ping | grep -q 'is UP'; }
wait_up slurmctld 30 "${pids[1]}" ctld_up
slurmd -D -f "$C/slurm.conf" -N "$node" >/dev/null 2>"$C/slurmd.stderr.log" &
pids+=($!)
node_idle() { [ "$(sinfo -h -n "$node" -o %t)" = idle ]; }
wait_up "slurmd (node $node idle)" 60 "${pids[2]}" node_idle

# The sweep: four tiny points of configs/small.ini, built in and through the Slurm array.
args=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --sweep fpga.ccus=1,2 --sweep run.steps=2,3)
"$EXPLORE" "${args[@]}" --out "$WORK/builtin" --jobs 2 -q || fail "built-in run failed"

submit() {  # $1 = jobs file; every line one array task, one CPU each; returns sbatch's exit code
  local n
  n=$(wc -l <"$1")
  timeout 300 sbatch --wait --quiet --array=1-"$n" --cpus-per-task=1 --job-name=demvp-sweep \
    --output="$C/out/%A_%a.out" --chdir=/ \
    --wrap "sed -n \"\${SLURM_ARRAY_TASK_ID}p\" '$1' | sh"
}
run_array() {
  submit "$1" ||
    { squeue >&2 || true; cat "$C"/out/*.out >&2 2>/dev/null || true; die "the Slurm array of $1 failed or timed out"; }
}
strip() {  # results.csv without the wall_time_s column
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "wall_time_s") w = i} {s = ""; for (i = 1; i <= NF; i++) if (i != w) s = s (s == "" ? "" : ",") $i; print s}' "$1"
}
strip "$WORK/builtin/results.csv" >"$WORK/a.csv"
[ "$(wc -l <"$WORK/a.csv")" -eq 5 ] || fail "expected four rows from the built-in runner"

"$EXPLORE" "${args[@]}" --out "$WORK/slurm" --emit-jobs "$WORK/slurm/jobs.txt" -q || fail "--emit-jobs failed"
[ "$(wc -l <"$WORK/slurm/jobs.txt")" -eq 4 ] || fail "jobs.txt should have four lines"
run_array "$WORK/slurm/jobs.txt"
[ "$(ls "$C"/out/*.out | wc -l)" -eq 4 ] || die "expected four array task logs"
for f in "$C"/out/*.out; do [ ! -s "$f" ] || { cat "$f" >&2; fail "array task log $f is not empty"; }; done
for d in "$WORK"/slurm/points/*/; do
  [ "$(cat "$d/exit_code")" = 0 ] || fail "point $(basename "$d") exited $(cat "$d/exit_code")"
done
"$EXPLORE" --collect "$WORK/slurm" -q || fail "--collect failed"
strip "$WORK/slurm/results.csv" >"$WORK/b.csv"
diff "$WORK/a.csv" "$WORK/b.csv" || fail "Slurm array results differ from the built-in runner's"
pass "Slurm array ($cpus CPUs) + --collect equals the built-in runner"

# A node lost mid-point: the point has no report. Emitting again lists only that point.
lost="$WORK/slurm/points/fpga.ccus-2_run.steps-3"
[ -d "$lost" ] || fail "point directory $lost missing"
rm -f "$lost/report.json" "$lost/exit_code"
"$EXPLORE" "${args[@]}" --out "$WORK/slurm" --emit-jobs "$WORK/slurm/jobs2.txt" -q || fail "second --emit-jobs failed"
[ "$(wc -l <"$WORK/slurm/jobs2.txt")" -eq 1 ] || fail "after losing one point, jobs2.txt should have one line"
grep -qF -- "--run-point $(basename "$lost") " "$WORK/slurm/jobs2.txt" || fail "jobs2.txt does not rerun the lost point"
run_array "$WORK/slurm/jobs2.txt"
"$EXPLORE" --collect "$WORK/slurm" -q || fail "second --collect failed"
strip "$WORK/slurm/results.csv" >"$WORK/c.csv"
diff "$WORK/a.csv" "$WORK/c.csv" || fail "results after the resumed point differ from the built-in runner's"
pass "a lost point is re-emitted alone, rerun through Slurm, and the results are equal again"

# A point that fails (a stand-in dem_platform fails fpga.ccus = 2 at run time; a value out of
# range is refused before any point runs): sbatch --wait returns the highest exit code of the
# array's tasks, the point records it, and --collect reports it as the built-in runner does.
cat > "$WORK/failing_platform" <<SH
#!/bin/bash
case " \$* " in *" fpga.ccus=2 "*) echo "dem_platform: error: a failure of fpga.ccus=2" >&2; exit 1 ;; esac
exec "$BUILD/platform/dem_platform" "\$@"
SH
chmod +x "$WORK/failing_platform"
bad=(--config "$SRC/configs/small.ini" --set scenario.particles=400 --steps 2 --sweep fpga.ccus=2,1
     --platform "$WORK/failing_platform")
if "$EXPLORE" "${bad[@]}" --out "$WORK/bad-builtin" --jobs 2 -q 2>/dev/null; then fail "the built-in runner did not fail fpga.ccus=2"; fi
"$EXPLORE" "${bad[@]}" --out "$WORK/bad" --emit-jobs "$WORK/bad/jobs.txt" -q || fail "--emit-jobs of the failing sweep failed"
set +e
submit "$WORK/bad/jobs.txt" 2>/dev/null
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "sbatch --wait returned 0 for an array with a failing task"
[ "$(cat "$WORK/bad/points/fpga.ccus-2/exit_code")" = "$rc" ] ||
  fail "sbatch --wait returned $rc, the failing point recorded $(cat "$WORK/bad/points/fpga.ccus-2/exit_code")"
if "$EXPLORE" --collect "$WORK/bad" -q 2>/dev/null; then fail "--collect of a failed sweep returned 0"; fi
strip "$WORK/bad-builtin/results.csv" >"$WORK/d.csv"
strip "$WORK/bad/results.csv" >"$WORK/e.csv"
grep -q ',failed,' "$WORK/e.csv" || fail "the failed point is not marked failed"
diff "$WORK/d.csv" "$WORK/e.csv" || fail "the failed sweep's results differ from the built-in runner's"
pass "a failing point fails sbatch --wait (exit $rc) and is collected as failed, as built in"
