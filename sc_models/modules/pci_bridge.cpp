#include "modules/pci_bridge.hpp"

#include <string>

namespace demvp::sc {

namespace {
constexpr int to_regs = -1;
constexpr int to_nowhere = -2;
}  // namespace

PciBridge::PciBridge(sc_core::sc_module_name name, const SramConfig& sram, const PciConfig& pci,
                     uint64_t regs_offset, uint64_t regs_bytes)
    : sc_module(name),
      t_pci("t_pci"),
      i_bank("i_bank", static_cast<unsigned>(sram.banks)),
      i_regs("i_regs"),
      m_banks(static_cast<unsigned>(sram.banks)),
      m_bank_bytes(static_cast<uint64_t>(sram.bank_bytes)),
      m_latency(pci.bridge_latency_ns, sc_core::SC_NS),
      m_regs_offset(regs_offset),
      m_regs_bytes(regs_bytes) {
  if (regs_offset < static_cast<uint64_t>(m_banks) * m_bank_bytes) {
    SC_REPORT_ERROR(msg_type, (std::string(this->name()) +
                               ": register window overlaps the SRAM banks").c_str());
  }
  t_pci.register_b_transport(this, &PciBridge::b_transport);
  t_pci.register_transport_dbg(this, &PciBridge::transport_dbg);
}

int PciBridge::decode(uint64_t offset, uint64_t len, uint64_t& local) const {
  const uint64_t sram_bytes = static_cast<uint64_t>(m_banks) * m_bank_bytes;
  if (offset < sram_bytes) {
    const uint64_t bank = offset / m_bank_bytes;
    local = offset - bank * m_bank_bytes;
    // A transaction may not run from one bank into the next: they are separate devices.
    return len <= m_bank_bytes - local ? static_cast<int>(bank) : to_nowhere;
  }
  if (offset >= m_regs_offset && offset - m_regs_offset < m_regs_bytes &&
      len <= m_regs_bytes - (offset - m_regs_offset)) {
    local = offset - m_regs_offset;
    return to_regs;
  }
  return to_nowhere;
}

void PciBridge::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  ++m_transactions;
  const uint64_t offset = gp.get_address();
  uint64_t local = 0;
  const int where = decode(offset, gp.get_data_length(), local);
  if (where == to_nowhere) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  delay += m_latency;
  gp.set_address(local);
  if (where == to_regs) {
    i_regs->b_transport(gp, delay);
  } else {
    i_bank[static_cast<unsigned>(where)]->b_transport(gp, delay);
  }
  gp.set_address(offset);
}

unsigned int PciBridge::transport_dbg(tlm::tlm_generic_payload& gp) {
  const uint64_t offset = gp.get_address();
  uint64_t local = 0;
  const int where = decode(offset, gp.get_data_length(), local);
  if (where == to_nowhere) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  gp.set_address(local);
  const unsigned int n = where == to_regs ? i_regs->transport_dbg(gp)
                                          : i_bank[static_cast<unsigned>(where)]->transport_dbg(gp);
  gp.set_address(offset);
  return n;
}

}  // namespace demvp::sc
