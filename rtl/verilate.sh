#!/usr/bin/env bash
# Verilates one unit into a C++ library (used by rtl/CMakeLists.txt at build time):
#   verilate.sh VERILATOR MDIR TOP PARAMS MAKEFLAGS SOURCE
# Lint: -Wall but WIDTH (the units rely on Verilog's sign extension of signed operands; the
# harnesses check every result bit). Quiet unless Verilator fails or warns; then its output is
# printed and the build stops.
set -euo pipefail
verilator=$1 mdir=$2 top=$3 params=$4 makeflags=$5 src=$6
rm -rf "$mdir"
mkdir -p "$mdir"
if ! "$verilator" --cc --build -j 1 -Wall -Wno-DECLFILENAME -Wno-WIDTH -O3 --Mdir "$mdir" --top-module "$top" \
     -I"$(dirname "$src")" -f "$params" -MAKEFLAGS "$makeflags" "$src" > "$mdir/verilate.log" 2>&1; then
  cat "$mdir/verilate.log"
  exit 1
fi
