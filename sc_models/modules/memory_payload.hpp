// TLM payload handling shared by the memory models (SRAM bank, host memory): the checks every
// access gets, and the debug transport. Timing and ownership stay with the model.
#pragma once

#include <tlm>

#include "modules/sparse_memory.hpp"

namespace demvp::sc {

// TLM_OK_RESPONSE, or the error a plain memory gives this payload (byte enables are not
// supported, streaming narrower than the length is a burst error, out of range an address error).
inline tlm::tlm_response_status check_payload(const SparseMemory& mem,
                                              const tlm::tlm_generic_payload& gp) {
  if (gp.get_byte_enable_ptr() != nullptr) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  if (gp.get_streaming_width() < gp.get_data_length()) return tlm::TLM_BURST_ERROR_RESPONSE;
  if (!mem.contains(gp.get_address(), gp.get_data_length())) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  return tlm::TLM_OK_RESPONSE;
}

// Moves a checked payload's data; returns the bytes read and written.
struct Moved {
  uint64_t read = 0, written = 0;
};
inline Moved move_payload(SparseMemory& mem, tlm::tlm_generic_payload& gp) {
  Moved m;
  const uint64_t addr = gp.get_address(), len = gp.get_data_length();
  if (gp.is_read()) {
    mem.read(addr, gp.get_data_ptr(), len);
    m.read = len;
  } else if (gp.is_write()) {
    mem.write(addr, gp.get_data_ptr(), len);
    m.written = len;
  }
  return m;
}

// transport_dbg: no time, no ownership; the bytes moved.
inline unsigned int debug_payload(SparseMemory& mem, tlm::tlm_generic_payload& gp) {
  if (!mem.contains(gp.get_address(), gp.get_data_length())) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  move_payload(mem, gp);
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
  return static_cast<unsigned int>(gp.get_data_length());
}

}  // namespace demvp::sc
