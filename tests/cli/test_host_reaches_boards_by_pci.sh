# The host driver reaches a board only through PCI (docs/architecture.md, "How the host reaches a
# board"): sc_models/modules/host_cpu.{hpp,cpp} include no header of the board's modules and name
# none of their classes; what they know of a board is its register map
# (sc_models/modules/board_registers.hpp) and its column layout (column_layout.hpp). Comments
# are stripped first, so that a comment may name what the code may not use.
source "$(dirname "$0")/lib.sh"
strip_comments() {  # line comments, then block comments
  sed -e 's://.*$::' "$1" | awk 'BEGIN { c = 0 }
    { l = $0
      while (1) {
        if (c) { i = index(l, "*/"); if (!i) { l = ""; break } l = substr(l, i + 2); c = 0 }
        i = index(l, "/*"); if (!i) break
        printf "%s", substr(l, 1, i - 1); l = substr(l, i + 2); c = 1
      }
      print l }'
}
# Prints what a file uses of the board's modules; exit 1 if anything.
board_uses() {
  strip_comments "$1" > "$WORK/code"
  local bad=0
  for h in board.hpp control_unit.hpp dma_engine.hpp sram_bank.hpp register_file.hpp pci_bridge.hpp \
           compute_units.hpp column_engine.hpp; do
    grep -n "#include.*[\"/]$h\"" "$WORK/code" && bad=1
  done
  for name in Board ControlUnit DmaEngine DmaJob SramBank RegisterFile PciBridge ColumnEngine InterfaceUnit; do
    grep -nw "$name" "$WORK/code" && bad=1
  done
  return $bad
}
for f in "$SRC/sc_models/modules/host_cpu.hpp" "$SRC/sc_models/modules/host_cpu.cpp"; do
  [ -s "$f" ] || fail "$f missing"
  board_uses "$f" || fail "$(basename "$f") uses the board's modules (above)"
done
grep -q '#include "modules/board_registers.hpp"' "$SRC/sc_models/modules/host_cpu.cpp" ||
  fail "host_cpu.cpp does not use the register map"
# The check catches what it should: an include, a name, and not a comment.
printf '#include "modules/board.hpp"\n' > "$WORK/a.cpp"
printf 'void f(Board& b);\n' > "$WORK/b.cpp"
printf '// the Board and its ControlUnit\n/* DmaEngine */ int x;\n' > "$WORK/c.cpp"
! board_uses "$WORK/a.cpp" >/dev/null || fail "the check misses an include of board.hpp"
! board_uses "$WORK/b.cpp" >/dev/null || fail "the check misses a use of Board"
board_uses "$WORK/c.cpp" >/dev/null || fail "the check takes a comment for code"
pass "host_cpu.hpp and host_cpu.cpp reach the boards through the register map and the PCI socket only"
