# Several boards on one PCI bus (issue 4): the physics does not depend on the partition (1, 2, 3
# and 4 boards give the untimed engine's final state, bit for bit); the bus never carries more
# than its bandwidth; a very fast bus leaves the boards' compute binding, a very slow one binds
# the run and the report says so; the exchange never exceeds Eq. 6 for the same column capacity.
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
"$FUNCTIONAL" --config "$cfg" --state-out "$WORK/engine.txt" >/dev/null
for n in 1 2 3 4; do
  "$PLATFORM" --config "$cfg" --set platform.boards=$n --no-software -q --state-out "$WORK/b$n.txt" \
    --report "$WORK/b$n.json" >/dev/null
  cmp -s "$WORK/engine.txt" "$WORK/b$n.txt" || fail "$n boards: final state differs from the engine's"
  u=$(json_in "$WORK/b$n.json" pci utilisation)
  le "$u" 1.0 || fail "$n boards: PCI utilisation $u > 1"
  if [ $n -gt 1 ]; then
    x=$(json_in "$WORK/b$n.json" exchange bytes_per_step); e6=$(json_in "$WORK/b$n.json" exchange eq6_bytes_per_step)
    le "$x" "$e6" || fail "$n boards: $x bytes/step exchanged > Eq. 6's $e6"
    lt 0 "$x" || fail "$n boards: nothing exchanged"
  fi
  pass "$n boards: bit-identical, PCI utilisation $u"
done
"$PLATFORM" --config "$cfg" --set platform.boards=3 --set run.steps=5 --set pci.bus_bandwidth=1e10 \
  --set pci.dma_bandwidth=1e10 --set pci.transaction_overhead=1e-9 --no-software -q --report "$WORK/fast.json" >/dev/null
"$PLATFORM" --config "$cfg" --set platform.boards=3 --set run.steps=5 --set pci.bus_bandwidth=1e5 \
  --set pci.dma_bandwidth=1e5 --no-software -q --report "$WORK/slow.json" >/dev/null
[ "$(json_num "$WORK/fast.json" binding_resource | tr -d '"')" = board_compute ] || fail "fast bus: board compute should bind"
[ "$(json_num "$WORK/slow.json" binding_resource | tr -d '"')" = pci_bus ] || fail "slow bus: the bus should bind"
tf=$(json_num "$WORK/fast.json" time_per_step_s); ts=$(json_num "$WORK/slow.json" time_per_step_s)
lt "$(awk -v a="$tf" 'BEGIN {print a * 10}')" "$ts" || fail "slow bus not clearly slower ($ts vs $tf)"
pass "bus binds when slow ($ts s/step), boards bind when fast ($tf s/step)"
