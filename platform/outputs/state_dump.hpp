// The final particle state as text, one record per line, ordered by id (x relative to the
// domain's left wall, in position LSB), plus the column boundaries: what the equivalence tests
// compare between the platform and the untimed engine. Each record is printed as the SRAM record
// (fpga.record_layout) gives it back: what the machine holds between steps.
#pragma once

#include <string>

#include "engine/column_engine.hpp"

namespace demvp {

std::string dump_state(const hw::EngineView& e);

}  // namespace demvp
