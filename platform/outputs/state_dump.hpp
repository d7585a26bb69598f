// The final particle state as text, one record per line, ordered by id (x relative to the
// domain's left wall, in position LSB), plus the column boundaries: what the equivalence tests
// compare between the platform and the untimed engine.
#pragma once

#include <string>

#include "engine/column_engine.hpp"

namespace demvp {

std::string dump_state(const hw::EngineView& e);

}  // namespace demvp
