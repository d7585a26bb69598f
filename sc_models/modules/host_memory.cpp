#include "modules/host_memory.hpp"

#include "modules/memory_payload.hpp"

namespace demvp::sc {

HostMemory::HostMemory(sc_core::sc_module_name name, uint64_t size_bytes,
                       sc_core::sc_time access_delay)
    : sc_module(name), t_pci("t_pci"), m_access_delay(access_delay), m_mem(size_bytes) {
  t_pci.register_b_transport(this, &HostMemory::b_transport);
  t_pci.register_transport_dbg(this, &HostMemory::transport_dbg);
}

bool HostMemory::dbg_read(uint64_t offset, void* dst, uint64_t bytes) const {
  return m_mem.read_checked(offset, dst, bytes);
}

bool HostMemory::dbg_write(uint64_t offset, const void* src, uint64_t bytes) {
  return m_mem.write_checked(offset, src, bytes);
}

void HostMemory::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const tlm::tlm_response_status st = check_payload(m_mem, gp);
  if (st != tlm::TLM_OK_RESPONSE) {
    gp.set_response_status(st);
    return;
  }
  const Moved m = move_payload(m_mem, gp);
  m_bytes_read += m.read;
  m_bytes_written += m.written;
  delay += m_access_delay;
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned int HostMemory::transport_dbg(tlm::tlm_generic_payload& gp) { return debug_payload(m_mem, gp); }

}  // namespace demvp::sc
