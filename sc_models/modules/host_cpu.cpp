#include "modules/host_cpu.hpp"

#include <cstring>

namespace demvp::sc {

HostCpu::HostCpu(sc_core::sc_module_name name, Params p, std::vector<Board*> boards)
    : sc_core::sc_module(name), i_pci("i_pci"), irq_i("irq_i", boards.size()), m_p(std::move(p)),
      m_boards(std::move(boards)) {
  SC_THREAD(driver);
}

void HostCpu::write_reg(size_t board, uint64_t reg, uint32_t value) {
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(m_p.board_base[board] + PciBridge::default_regs_offset + reg);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_dmi_allowed(false);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = m_qk.get_local_time();
  i_pci->b_transport(gp, delay);
  m_qk.set(delay);
  if (m_qk.need_sync()) m_qk.sync();
  if (gp.is_response_error())
    SC_REPORT_ERROR("demvp/host_cpu", ("register write failed: " + gp.get_response_string()).c_str());
}

// Every board's particle records, bank by bank, moved by the boards' DMA engines at once
// (they share the bus).
void HostCpu::dma_all(DmaJob::Dir dir) {
  m_qk.sync();
  uint64_t host_off = 0;
  for (Board* b : m_boards) {
    hw::ColumnEngine& e = b->engine();
    std::vector<uint64_t> bank_bytes(static_cast<size_t>(b->banks()), 0);
    for (int k = 0; k < e.columns(); ++k)
      bank_bytes[static_cast<size_t>(b->column_location(k).first)] +=
          static_cast<uint64_t>(e.population(k)) * static_cast<uint64_t>(m_p.record_bytes);
    for (int i = 0; i < b->banks(); ++i) {
      b->bank(i).request(Owner::host);
      if (bank_bytes[static_cast<size_t>(i)] == 0) continue;
      DmaJob j;
      j.dir = dir;
      j.bus_addr = m_p.host_buffer_base + host_off;
      j.bank = static_cast<unsigned>(i);
      j.bank_offset = 0;
      j.bytes = bank_bytes[static_cast<size_t>(i)];
      host_off += j.bytes;
      b->dma().start(j);
    }
  }
  for (Board* b : m_boards)
    while (b->dma().busy()) sc_core::wait(b->dma().done_event());
}

void HostCpu::wait_irqs() {
  m_qk.sync();
  for (auto& irq : irq_i)
    while (!irq.read()) sc_core::wait(irq.value_changed_event());
  sc_core::wait(m_p.interrupt_latency);
}

void HostCpu::driver() {
  const sc_core::sc_time t0 = sc_core::sc_time_stamp();
  dma_all(DmaJob::to_board);
  const sc_core::sc_time t1 = sc_core::sc_time_stamp();
  m_phases.download = t1 - t0;
  for (Board* b : m_boards)
    for (int i = 0; i < b->banks(); ++i) b->bank(i).release(Owner::host);
  const int64_t per_start = m_p.per_step ? 1 : m_p.steps;
  for (int64_t done = 0; done < m_p.steps; done += per_start) {
    for (size_t b = 0; b < m_boards.size(); ++b) {
      write_reg(b, ControlUnit::kRegSteps, static_cast<uint32_t>(per_start));
      write_reg(b, ControlUnit::kRegCtrl, 1u);
    }
    wait_irqs();
    for (size_t b = 0; b < m_boards.size(); ++b) write_reg(b, ControlUnit::kRegCtrl, 2u);
    m_qk.sync();
    if (on_step) on_step(done + per_start);
  }
  const sc_core::sc_time t2 = sc_core::sc_time_stamp();
  m_phases.compute = t2 - t1;
  dma_all(DmaJob::from_board);
  m_phases.readback = sc_core::sc_time_stamp() - t2;
  m_phases.total = sc_core::sc_time_stamp() - t0;
  m_finished = true;
  sc_core::sc_stop();
}

}  // namespace demvp::sc
