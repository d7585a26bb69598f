#include "modules/compute_units.hpp"

namespace demvp::sc {

void InterfaceUnit::transfer(int k) {
  const auto [bank, offset] = m_bank_of(k);
  (void)offset;
  if (bank != m_bank) {
    if (m_bank >= 0) m_banks[static_cast<size_t>(m_bank)]->release(Owner::fpga);
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    m_banks[static_cast<size_t>(bank)]->request(Owner::fpga);
    stalls().add("sram_bank", sc_core::sc_time_stamp() - t0);
    m_bank = bank;
  }
  const hw::IfWork w = m_store ? m_engine.store(k) : m_engine.load(k);
  const uint64_t bytes = w.records * static_cast<uint64_t>(p_record_bytes);
  m_bytes += bytes;
  const sc_core::sc_time sram = m_banks[static_cast<size_t>(bank)]->fpga_access(bytes, m_store);
  const uint64_t words = (bytes + 3) / 4;
  const sc_core::sc_time clk = cycles(static_cast<double>(words));
  work(k, sram > clk ? sram : clk);
}

void InterfaceUnit::release_banks() {
  if (m_bank >= 0) m_banks[static_cast<size_t>(m_bank)]->release(Owner::fpga);
  m_bank = -1;
}

}  // namespace demvp::sc
