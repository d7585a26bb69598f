#!/usr/bin/env bash
# Synthesises the three datapath units for the Virtex-E with Yosys (synth_xilinx -family xcve,
# flattened, no I/O pads: each unit as it sits inside the device; -nowidelut: logic in 4-input
# LUTs alone, without the F5/F6 multiplexers that ABC's depth-oriented mapping otherwise uses to
# build 5- and 6-input functions at a larger LUT count) at a configuration's
# parameters (rtl_params), and prints per unit the 4-input LUTs, flip-flops, carry cells,
# F5/F6 multiplexers, block RAMs and the longest combinational path in LUT levels into each
# pipeline stage (synth_report). `make synth` runs it; ctest -L synth too.
#   rtl/synth.sh BUILD_DIR [CONFIG] [OUT_DIR]
# CONFIG: configs/benchmark.ini (the paper's section-5 design point) unless given; there the
# LUT counts must equal the resource model's calibration (sc_models/resources/resources.hpp).
# OUT_DIR: BUILD_DIR/synth; it gets each unit's netlist (UNIT.json), Yosys log and the table
# (synth.tsv, one unit a line).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:?usage: rtl/synth.sh BUILD_DIR [CONFIG] [OUT_DIR]}
default_config=$here/../configs/benchmark.ini
config=${2:-$default_config}
out=${3:-$build/synth}
for tool in "$build/rtl/rtl_params" "$build/rtl/synth_report"; do
  [ -x "$tool" ] || { echo "synth.sh: $tool missing (build first: make build)" >&2; exit 1; }
done
command -v yosys >/dev/null || { echo "synth.sh: yosys not found (scripts/setup.sh installs it)" >&2; exit 1; }
# The Virtex-E family must be there (Debian 12's Yosys 0.23 has it as xcve).
# (The help text is read whole first: grep -q on the pipe would end Yosys by SIGPIPE, which
# pipefail reports as a failure.)
families=$(yosys -p 'help synth_xilinx' 2>/dev/null)
grep -q 'xcve: Virtex E' <<< "$families" ||
  { echo "synth.sh: this Yosys has no synth_xilinx -family xcve" >&2; exit 1; }
mkdir -p "$out"
: > "$out/synth.tsv.tmp"
echo "synthesis for the Virtex-E (yosys $(yosys -V | awk '{print $2}'), synth_xilinx -family xcve) at $config"
#       unit  top module            last stage  first divider stage
for spec in "ccu contact_check_unit 3 -1" "fu force_update_unit 16 4" "mu movement_update_unit 7 -1"; do
  read -r unit top last div <<< "$spec"
  "$build/rtl/rtl_params" --config "$config" --unit "$unit" --yosys --out "$out/$unit.params"
  if ! yosys -q -l "$out/$unit.log" -p "read_verilog -I$here $here/$top.v; chparam $(cat "$out/$unit.params") $top;
        synth_xilinx -family xcve -flatten -noiopad -nowidelut -top $top; write_json $out/$unit.json" > /dev/null 2>&1; then
    tail -20 "$out/$unit.log" >&2
    echo "synth.sh: yosys failed on $top (log: $out/$unit.log)" >&2
    exit 1
  fi
  # At the default configuration the LUT counts must be those the resource model is calibrated
  # with (sc_models/resources/resources.hpp, Synthesised).
  check=()
  [ "$(realpath "$config")" = "$(realpath "$default_config")" ] && check=(--calibrated "$unit")
  "$build/rtl/synth_report" --json "$out/$unit.json" --top "$top" --last "$last" --div-first "$div" \
    --tsv "$out/$unit.tsv" "${check[@]}"
  cat "$out/$unit.tsv" >> "$out/synth.tsv.tmp"
done
mv "$out/synth.tsv.tmp" "$out/synth.tsv"
