// Checkpoint archive support for SystemC types (sc_models/engine/archive.hpp): an sc_time is
// stored as its raw value in units of the time resolution, so a restored time is exact.
#pragma once

#include <systemc>

#include "engine/archive.hpp"

namespace demvp {

inline Archive& operator&(Archive& ar, sc_core::sc_time& t) {
  uint64_t v = t.value();
  ar & v;
  if (ar.is_loading()) t = sc_core::sc_time::from_value(v);
  return ar;
}

}  // namespace demvp
