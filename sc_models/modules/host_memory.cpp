#include "modules/host_memory.hpp"

namespace demvp::sc {

HostMemory::HostMemory(sc_core::sc_module_name name, uint64_t size_bytes,
                       sc_core::sc_time access_delay)
    : sc_module(name), t_pci("t_pci"), m_access_delay(access_delay), m_mem(size_bytes) {
  t_pci.register_b_transport(this, &HostMemory::b_transport);
  t_pci.register_transport_dbg(this, &HostMemory::transport_dbg);
}

bool HostMemory::dbg_read(uint64_t offset, void* dst, uint64_t bytes) const {
  if (!m_mem.contains(offset, bytes)) return false;
  m_mem.read(offset, static_cast<uint8_t*>(dst), bytes);
  return true;
}

bool HostMemory::dbg_write(uint64_t offset, const void* src, uint64_t bytes) {
  if (!m_mem.contains(offset, bytes)) return false;
  m_mem.write(offset, static_cast<const uint8_t*>(src), bytes);
  return true;
}

void HostMemory::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const uint64_t addr = gp.get_address();
  const uint64_t len = gp.get_data_length();
  if (gp.get_byte_enable_ptr() != nullptr) {
    gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    return;
  }
  if (gp.get_streaming_width() < len) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  if (!m_mem.contains(addr, len)) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (gp.is_read()) {
    m_mem.read(addr, gp.get_data_ptr(), len);
    m_bytes_read += len;
  } else if (gp.is_write()) {
    m_mem.write(addr, gp.get_data_ptr(), len);
    m_bytes_written += len;
  }
  delay += m_access_delay;
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned int HostMemory::transport_dbg(tlm::tlm_generic_payload& gp) {
  const uint64_t addr = gp.get_address();
  const uint64_t len = gp.get_data_length();
  if (!m_mem.contains(addr, len)) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  if (gp.is_read()) {
    m_mem.read(addr, gp.get_data_ptr(), len);
  } else if (gp.is_write()) {
    m_mem.write(addr, gp.get_data_ptr(), len);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
  return static_cast<unsigned int>(len);
}

}  // namespace demvp::sc
