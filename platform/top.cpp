#include "top.hpp"

#include <stdexcept>
#include <string>

namespace demvp {

PlatformTop::PlatformTop(sc_core::sc_module_name name, const Config& cfg, const Assembly& assembly,
                         bool per_step, bool software_on_host,
                         std::function<bool()> stop_requested)
    : sc_core::sc_module(name), m_cfg(cfg), m_assembly(assembly), m_per_step(per_step) {
  m_engine = std::make_unique<hw::ColumnEngine>(cfg, assembly);
  // Contiguous column ranges of equal particle counts, one per board (section 6.1).
  const int B = cfg.platform.boards, C = m_engine->columns();
  if (B > C)
    throw std::runtime_error("platform.boards = " + std::to_string(B) + " but the assembly has only " +
                             std::to_string(C) + " columns; allowed: at most one board per column");
  std::vector<int> first{0};
  {
    int64_t total = 0, acc = 0;
    for (int k = 0; k < C; ++k) total += m_engine->population(k);
    for (int k = 0; k < C && static_cast<int>(first.size()) < B; ++k) {
      acc += m_engine->population(k);
      const int left = C - (k + 1), boards_left = B - static_cast<int>(first.size());
      if (acc * B >= total * static_cast<int64_t>(first.size()) || left == boards_left) first.push_back(k + 1);
    }
  }
  if (B > 1) m_engine->set_partition(first);
  first.push_back(C);
  const uint64_t particle_bytes =
      static_cast<uint64_t>(assembly.particles.size()) * static_cast<uint64_t>(cfg.fpga.record_bytes) + 4096;
  // Several boards exchanging through host memory: one buffer per edge lane (two per board),
  // each a full column slot, after the particle buffer.
  const uint64_t slot_bytes =
      static_cast<uint64_t>(cfg.fpga.bram_capacity) * static_cast<uint64_t>(cfg.fpga.record_bytes);
  const bool via_host = B > 1 && cfg.platform.exchange == ExchangePath::host;
  const uint64_t host_bytes = particle_bytes + (via_host ? 2 * static_cast<uint64_t>(B) * slot_bytes : 0);
  m_hostmem = std::make_unique<sc::HostMemory>("host_memory", std::max<uint64_t>(host_bytes, 1u << 20));
  m_bus = std::make_unique<sc::PciBus>("pci_bus", cfg.pci.bus_bandwidth,
                                       sc_core::sc_time(cfg.pci.transaction_overhead, sc_core::SC_SEC),
                                       static_cast<unsigned>(cfg.pci.burst_bytes));
  m_bus->i_targets.bind(m_hostmem->t_pci);
  m_bus->map(0, 0, m_hostmem->size_bytes());
  sc::HostCpu::Params hp;
  hp.steps = cfg.run.steps;
  hp.per_step = per_step;
  hp.interrupt_latency = sc_core::sc_time(cfg.host.interrupt_latency, sc_core::SC_SEC);
  hp.record_bytes = cfg.fpga.record_bytes;
  hp.exchange_via_host = via_host;
  hp.exchange_buffer_base = particle_bytes;
  hp.exchange_slot_bytes = slot_bytes;
  hp.stop_requested = stop_requested;
  if (software_on_host) {
    hp.software_config = &m_cfg;
    hp.software_assembly = &m_assembly;
  }
  std::vector<sc::Board*> boards;
  for (int b = 0; b < cfg.platform.boards; ++b) {
    const int f = first[static_cast<size_t>(b)], n = first[static_cast<size_t>(b) + 1] - f;
    m_boards.push_back(std::make_unique<sc::Board>(("board" + std::to_string(b)).c_str(), cfg, *m_engine,
                                                   f, n, B == 1));
    sc::Board& bd = *m_boards.back();
    uint64_t stride = kBoardWindowStride;
    while (stride < bd.bridge().window_bytes()) stride *= 2;
    const uint64_t base = kBoardWindowBase + static_cast<uint64_t>(b) * stride;
    m_bus->i_targets.bind(bd.bridge().t_pci);
    m_bus->map(static_cast<unsigned>(1 + b), base, bd.bridge().window_bytes());
    bd.dma().i_pci.bind(m_bus->t_masters);
    hp.board_base.push_back(base);
    m_irq.push_back(std::make_unique<sc_core::sc_signal<bool>>(("irq" + std::to_string(b)).c_str(), false));
    bd.irq_o(*m_irq.back());
    if (stop_requested) bd.control().set_stop_check(stop_requested);
    boards.push_back(&bd);
  }
  m_host = std::make_unique<sc::HostCpu>("host_cpu", hp, boards);
  m_host->i_pci.bind(m_bus->t_masters);
  for (size_t b = 0; b < m_irq.size(); ++b) m_host->irq_i[b](*m_irq[b]);
}

}  // namespace demvp

namespace demvp {

void PlatformTop::set_boundary_hook(std::function<void(int64_t, bool)> f) {
  if (m_boards.size() == 1 && !m_per_step)
    m_boards[0]->control().set_step_hook(std::move(f));
  else
    m_host->on_boundary = std::move(f);
}

void PlatformTop::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(m_boards.size()), "boards");
  m_engine->checkpoint(ar);
  m_hostmem->checkpoint(ar);
  m_bus->checkpoint(ar);
  for (auto& b : m_boards) b->checkpoint(ar);
  m_host->checkpoint(ar);
}

}  // namespace demvp
