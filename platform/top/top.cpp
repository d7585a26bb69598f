#include "top/top.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace demvp {

PlatformTop::PlatformTop(sc_core::sc_module_name name, const Config& cfg, const Assembly& assembly,
                         bool per_step, bool software_on_host, std::function<bool()> stop_requested,
                         const std::function<void()>& engines_built)
    : sc_core::sc_module(name), m_cfg(cfg), m_per_step(per_step) {
  if (software_on_host) m_software = std::make_unique<ReferenceOnHost>(m_cfg, assembly);
  // One engine per board, each on its contiguous column range (section 6.1).
  m_engine = std::make_unique<hw::EngineSet>(cfg, assembly, cfg.platform.boards);
  if (engines_built) engines_built();
  make_record();
  make_host_memory();
  make_bus();
  sc::HostCpu::Params hp = host_params(stop_requested);
  for (int b = 0; b < cfg.platform.boards; ++b) add_board(b, hp, stop_requested);
  m_host = std::make_unique<sc::HostCpu>("host_cpu", hp);
  make_beside_boards();
  connect_engine();
  m_host->i_pci.bind(m_bus->t_masters);
  for (size_t b = 0; b < m_irq.size(); ++b) m_host->irq_i[b](*m_irq[b]);
  // The engines' columns live in the boards' SRAM from here on (the host's buffer has its copy).
  for (auto& b : m_boards) b->keep_columns_in_sram(true);
}

// The SRAM record, one for the platform (the boards, the host's buffer, the read-back).
void PlatformTop::make_record() {
  const Config& cfg = m_cfg;
  m_record = std::make_unique<hw::SramRecord>(
      cfg.fpga.record_layout, m_engine->constants().fmt, std::min(cfg.fpga.slots, hw::kMaxSlots),
      static_cast<uint64_t>(std::max<int64_t>(cfg.scenario.particles - 1, 0)));
  if (static_cast<int>(m_record->bytes()) != sram_record_bytes(cfg))
    throw std::logic_error("the SRAM record of " + std::to_string(m_record->bytes()) +
                           " bytes disagrees with sram_record_bytes() = " + std::to_string(sram_record_bytes(cfg)));
  if (m_engine->max_id() > m_record->max_id())
    throw ConfigError("particle id " + std::to_string(m_engine->max_id()) + " exceeds scenario.particles - 1 = " +
                      std::to_string(cfg.scenario.particles - 1) + ", the largest the SRAM record carries");
  m_record_bytes = m_record->bytes();
  m_column_bytes = static_cast<uint64_t>(cfg.fpga.bram_capacity) * m_record_bytes;
}

bool PlatformTop::exchange_via_host() const {
  return m_cfg.platform.boards > 1 && m_cfg.platform.exchange == ExchangePath::host;
}

uint64_t PlatformTop::particle_bytes() const { return static_cast<uint64_t>(m_engine->columns()) * m_column_bytes; }

// The host's particle buffer: room for a full column per column (column k at k x the column's
// bytes), each column's records packed in the SRAM record's layout; then, with several boards
// exchanging through host memory, one buffer per edge lane (two per board), a column's bytes each.
void PlatformTop::make_host_memory() {
  const uint64_t lanes = exchange_via_host() ? 2 * static_cast<uint64_t>(m_cfg.platform.boards) : 0;
  const uint64_t host_bytes = particle_bytes() + lanes * m_column_bytes;
  m_hostmem = std::make_unique<sc::HostMemory>("host_memory", std::max<uint64_t>(host_bytes, 1u << 20));
  for (int k = 0; k < m_engine->columns(); ++k) {
    const hw::ColumnEngine& e = m_engine->part(m_engine->owner(k));
    const size_t n = static_cast<size_t>(e.population(k)) * m_record_bytes;
    if (n != 0) m_hostmem->dbg_write(static_cast<uint64_t>(k) * m_column_bytes, e.column_bytes(k), n);
  }
}

void PlatformTop::make_bus() {
  m_bus = std::make_unique<sc::PciBus>("pci_bus", m_cfg.pci);
  m_bus->i_targets.bind(m_hostmem->t_pci);
  m_bus->map(0, 0, m_hostmem->size_bytes());
}

// The host driver's parameters but the boards' windows and layouts (add_board).
sc::HostCpu::Params PlatformTop::host_params(const std::function<bool()>& stop_requested) {
  const Config& cfg = m_cfg;
  sc::HostCpu::Params hp;
  hp.steps = cfg.run.steps;
  hp.per_step = m_per_step;
  hp.interrupt_latency = sc_core::sc_time(cfg.host.interrupt_latency, sc_core::SC_SEC);
  hp.record_bytes = static_cast<int>(m_record_bytes);
  hp.host_column_bytes = m_column_bytes;
  hp.exchange_via_host = exchange_via_host();
  hp.exchange_buffer_base = particle_bytes();
  hp.exchange_slot_bytes = m_column_bytes;
  hp.board_clock_hz = cfg.fpga.fast_clock_hz;
  hp.pci_burst_bytes = static_cast<unsigned>(cfg.pci.burst_bytes);
  for (int k = 0; k < m_engine->columns(); ++k) hp.records.push_back(m_engine->population(k));  // the host's buffer
  hp.stop_requested = stop_requested;
  hp.step_barrier = [this] { m_engine->end_step(); };
  hp.delivered = [this](size_t board, int which, int64_t step) { m_faults->in_flight(board, which, step); };
  hp.software = m_software.get();
  hp.resume_run = [this](size_t board, uint32_t steps) { m_boards[board]->control().resume(steps); };
  // Host buffers hold bytes only during a transfer: the particles' from the download to the
  // read-back are the boards' alone.
  hp.boards_hold_particles = [this] { m_hostmem->release(0, particle_bytes()); };
  hp.steps_over = [this] { m_engine->release_start_positions(); };
  return hp;
}

// Board b on its columns, in its PCI window (16 MB apart, or the window rounded up to 2^k), with
// its interrupt line; the host driver's copy of its window and layout.
void PlatformTop::add_board(int b, sc::HostCpu::Params& hp, const std::function<bool()>& stop_requested) {
  const std::vector<int>& first = m_engine->first();
  const int f = first[static_cast<size_t>(b)], n = first[static_cast<size_t>(b) + 1] - f;
  m_boards.push_back(std::make_unique<sc::Board>(("board" + std::to_string(b)).c_str(), m_cfg.fpga,
                                                 m_cfg.sram, m_cfg.pci, m_engine->part(b),
                                                 *m_record, f, n, m_cfg.platform.boards == 1));
  sc::Board& bd = *m_boards.back();
  uint64_t stride = kBoardWindowStride;
  while (stride < bd.bridge().window_bytes()) stride *= 2;
  const uint64_t base = kBoardWindowBase + static_cast<uint64_t>(b) * stride;
  m_bus->i_targets.bind(bd.bridge().t_pci);
  m_bus->map(static_cast<unsigned>(1 + b), base, bd.bridge().window_bytes());
  bd.dma().i_pci.bind(m_bus->t_masters);
  hp.board_base.push_back(base);
  m_board_base.push_back(base);
  hp.layout.emplace_back(m_cfg.fpga, m_cfg.sram, m_record_bytes, f, n);  // the driver's own copy of the layout
  m_irq.push_back(std::make_unique<sc_core::sc_signal<bool>>(("irq" + std::to_string(b)).c_str(), false));
  bd.irq_o(*m_irq.back());
  if (stop_requested) bd.control().set_stop_check(stop_requested);
  bd.interface_unit().set_load_hook([this, b](int k) { m_faults->bram_loaded(b, k); });
}

// The fault injector, the exchange's untimed part and the host's read-out, on the boards.
void PlatformTop::make_beside_boards() {
  std::vector<sc::Board*> boards;
  for (auto& b : m_boards) boards.push_back(b.get());
  m_faults = std::make_unique<FaultInjector>("fault_injector", m_cfg, *m_engine, boards, m_record_bytes, m_column_bytes);
  m_exchange = std::make_unique<EdgeExchange>("edge_exchange", *m_engine, boards, *m_hostmem, *m_record,
                                              m_column_bytes, m_cfg.fpga.bram_capacity);
  m_readout = std::make_unique<MemoryReadout>(*m_engine, boards, m_board_base, *m_hostmem, *m_host, *m_record,
                                              m_column_bytes);
}

// The engines' step boundary and movers go through the memories (EdgeExchange), then the
// faults due there; the first step's halo copies come from the host's buffer.
void PlatformTop::connect_engine() {
  m_engine->set_step_end_hook([this] {
    m_exchange->step_boundary();
    m_faults->at_boundary(m_engine->step());
  });
  m_engine->set_mover_path([this](int to, int k, int side, std::vector<hw::Record>& recs) {
    m_exchange->carry_movers(to, k, side, recs);
  });
  m_engine->set_copy_halos(false);
  if (m_cfg.platform.boards > 1) m_exchange->deliver_halos(true);
}

void PlatformTop::set_boundary_hook(std::function<void(int64_t, bool)> f) {
  m_boundary_hooks.push_back(std::move(f));
  if (m_boundary_hooks.size() > 1) return;
  auto all = [this](int64_t steps, bool stopping) {
    for (auto& h : m_boundary_hooks) h(steps, stopping);
  };
  if (m_boards.size() == 1 && !m_per_step)
    m_boards[0]->control().set_step_hook(std::move(all));
  else
    m_host->on_boundary = std::move(all);
}

void PlatformTop::use_threads(int threads) {
  if (m_pool) throw std::logic_error("PlatformTop::use_threads: called twice");
  if (threads < 2 || m_faults->has_bram_fault()) return;
  m_faults->close_bram();
  m_pool = std::make_unique<hw::WorkPool>(threads);
  const bool one = m_boards.size() == 1;
  // More workers than boards: each board's step in two halves (engine/work_ahead.hpp).
  const bool halves = static_cast<size_t>(threads) > m_boards.size();
  for (auto& b : m_boards)
    b->work_ahead(*m_pool, one ? std::function<void()>([this] { m_engine->end_step(); }) : nullptr,
                  halves);
}

void PlatformTop::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(m_boards.size()), "boards");
  m_engine->checkpoint(ar);
  m_hostmem->checkpoint(ar);
  m_bus->checkpoint(ar);
  for (auto& b : m_boards) b->checkpoint(ar);
  m_host->checkpoint(ar);
  // The banks' contents are the engine's columns at the boundary (the arrivals written), and
  // the neighbours' edge columns.
  if (ar.is_loading()) {
    for (auto& b : m_boards) b->write_all();
    if (m_boards.size() > 1) m_exchange->deliver_halos(false);
  }
}

}  // namespace demvp
