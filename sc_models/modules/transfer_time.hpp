// Time to move a number of bytes at a rate, rounded UP to the time resolution, so that a model
// charging burst after burst is never faster than its rate (rounding to nearest loses up to half
// a resolution step per burst, which adds up over a long transfer).
#pragma once

#include <cmath>
#include <cstdint>

#include <systemc>

namespace demvp::sc {

inline sc_core::sc_time transfer_time(uint64_t bytes, double bytes_per_s) {
  const double resolution_s = sc_core::sc_get_time_resolution().to_seconds();
  const double steps = std::ceil(static_cast<double>(bytes) / bytes_per_s / resolution_s - 1e-6);
  return sc_core::sc_time::from_value(static_cast<sc_core::sc_time::value_type>(steps));
}

}  // namespace demvp::sc
