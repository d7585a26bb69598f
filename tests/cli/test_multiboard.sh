# Several boards on one PCI bus (section 6): the physics does not depend on the partition (1, 2, 3
# and 4 boards give the untimed engine's final state, bit for bit); the bus never carries more
# than its bandwidth; a very fast bus leaves the boards' compute binding, a very slow one binds
# the run and the report says so; the exchange never exceeds Eq. 6 for the same column capacity.
source "$(dirname "$0")/lib.sh"
cfg="$SRC/tests/configs/dense.ini"
"$FUNCTIONAL" --config "$cfg" --state-out "$WORK/engine.txt" >/dev/null
# Both exchange paths (platform.exchange, section 6.1): through host memory, every edge column
# crosses the bus twice (read from its board, written into the neighbour: bus bytes twice the
# column bytes, two DMA jobs per column); board to board once. The CCU count varies with them.
ccus=(0 1 3 4 2)
for path in host peer; do
  for n in 1 2 3 4; do
    r="$WORK/$path-b$n"
    "$PLATFORM" --config "$cfg" --set platform.boards=$n --set platform.exchange=$path --set fpga.ccus=${ccus[$n]} \
      --no-software -q --state-out "$r.txt" --report "$r.json" >/dev/null
    cmp -s "$WORK/engine.txt" "$r.txt" || fail "$path, $n boards: final state differs from the engine's"
    u=$(json_in "$r.json" pci utilisation)
    le "$u" 1.0 || fail "$path, $n boards: PCI utilisation $u > 1"
    if [ $n -gt 1 ]; then
      x=$(json_in "$r.json" exchange bytes_per_step); e6=$(json_in "$r.json" exchange eq6_bytes_per_step)
      lt 0 "$x" || fail "$path, $n boards: nothing exchanged"
      xb=$(json_in "$r.json" exchange bytes); t=$(json_in "$r.json" exchange transfers)
      steps=$(json_num "$r.json" steps)
      if [ $path = host ]; then
        bb=$(json_in "$r.json" exchange bus_bytes); bps=$(json_in "$r.json" exchange bus_bytes_per_step)
        cols=$(json_in "$r.json" exchange columns)
        [ "$bb" = $((2 * xb)) ] || fail "host path, $n boards: bus bytes $bb, not twice the $xb column bytes"
        [ "$cols" = $((2 * (n - 1) * steps)) ] || fail "host path, $n boards: $cols columns, not 2 (boards - 1) per step"
        lt "$t" $((2 * cols + 1)) || fail "host path, $n boards: $t DMA jobs for $cols columns"
        le "$bps" "$e6" || fail "host path, $n boards: $bps bus bytes/step > Eq. 6's $e6"
      else
        grep -q '"bus_bytes"' "$r.json" && fail "peer path: the report should keep its earlier members"
        le "$x" "$e6" || fail "peer path, $n boards: $x bytes/step exchanged > Eq. 6's $e6"
      fi
      [ "$xb" = "$(json_in "$WORK/host-b$n.json" exchange bytes)" ] || fail "$n boards: the paths deliver different bytes"
    fi
    pass "$path, $n boards, ${ccus[$n]} CCUs: bit-identical, PCI utilisation $u"
  done
done
th=$(json_num "$WORK/host-b4.json" time_per_step_s); tp=$(json_num "$WORK/peer-b4.json" time_per_step_s)
le "$tp" "$th" || fail "4 boards: the peer path ($tp s/step) should not be slower than the host path ($th)"
pass "4 boards: host path $th s/step, peer path $tp s/step"
"$PLATFORM" --config "$cfg" --set platform.boards=3 --set run.steps=5 --set pci.bus_bandwidth=1e10 \
  --set pci.dma_bandwidth=1e10 --set pci.transaction_overhead=1e-9 --no-software -q --report "$WORK/fast.json" >/dev/null
"$PLATFORM" --config "$cfg" --set platform.boards=3 --set run.steps=5 --set pci.bus_bandwidth=1e5 \
  --set pci.dma_bandwidth=1e5 --no-software -q --report "$WORK/slow.json" >/dev/null
[ "$(json_num "$WORK/fast.json" binding_resource | tr -d '"')" = board_compute ] || fail "fast bus: board compute should bind"
[ "$(json_num "$WORK/slow.json" binding_resource | tr -d '"')" = pci_bus ] || fail "slow bus: the bus should bind"
tf=$(json_num "$WORK/fast.json" time_per_step_s); ts=$(json_num "$WORK/slow.json" time_per_step_s)
lt "$(awk -v a="$tf" 'BEGIN {print a * 10}')" "$ts" || fail "slow bus not clearly slower ($ts vs $tf)"
pass "bus binds when slow ($ts s/step), boards bind when fast ($tf s/step)"
