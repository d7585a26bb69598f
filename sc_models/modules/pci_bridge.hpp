// The RC1000-PP's PCI-PCI bridge and local-bus decode (paper section 4.1, Fig. 1): the board's PCI
// window holds the four SRAM banks back to back, [0, banks x bank_bytes), followed by the
// register window at regs_offset, which goes to the board's register file
// (sc_models/modules/register_file.hpp). Each transaction pays the bridge
// latency, annotated (the bridge itself is not contended; the PCI bus and the banks are).
// Errors of the banks and of the register target come back in the response status.
#pragma once

#include <cstdint>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "config/params/pci.hpp"
#include "config/params/sram.hpp"
#include "modules/archive_sc.hpp"

namespace demvp::sc {

class PciBridge : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<PciBridge> t_pci;                     // from PciBus::i_targets
  sc_core::sc_vector<tlm_utils::simple_initiator_socket<PciBridge>> i_bank;  // to SramBank::t_host
  tlm_utils::simple_initiator_socket<PciBridge> i_regs;                 // the register file

  static constexpr uint64_t default_regs_offset = 0x0080'0000;  // just above 4 x 2 MB of SRAM
  static constexpr uint64_t default_regs_bytes = 0x1000;

  // sram.banks windows of sram.bank_bytes, then the register window [regs_offset, + regs_bytes);
  // each transaction annotated with pci.bridge_latency_ns, the PCI-PCI bridge and local decode
  // (config/params/sram.hpp, pci.hpp).
  explicit PciBridge(sc_core::sc_module_name name, const SramConfig& sram = {},
                     const PciConfig& pci = {}, uint64_t regs_offset = default_regs_offset,
                     uint64_t regs_bytes = default_regs_bytes);

  // Bytes the PCI bus should map for this board: banks, then the register window.
  uint64_t window_bytes() const { return m_regs_offset + m_regs_bytes; }
  // Offset of bank `bank` in the window.
  uint64_t bank_base(unsigned bank) const { return bank * m_bank_bytes; }
  uint64_t regs_offset() const { return m_regs_offset; }
  uint64_t bank_bytes() const { return m_bank_bytes; }
  sc_core::sc_time bridge_latency() const { return m_latency; }
  uint64_t transactions() const { return m_transactions; }
  void checkpoint(Archive& ar) { ar & m_transactions; }

  static constexpr const char* msg_type = "demvp/pci_bridge";

 private:
  // Where an offset in the window goes: a bank (index), the registers (-1), or nowhere (-2).
  int decode(uint64_t offset, uint64_t len, uint64_t& local) const;
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp);

  const unsigned m_banks;
  const uint64_t m_bank_bytes;
  const sc_core::sc_time m_latency;
  const uint64_t m_regs_offset;
  const uint64_t m_regs_bytes;
  uint64_t m_transactions = 0;
};

}  // namespace demvp::sc
