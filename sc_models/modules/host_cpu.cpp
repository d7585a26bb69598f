#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/host_cpu.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "modules/board_registers.hpp"

namespace demvp::sc {

HostCpu::HostCpu(sc_core::sc_module_name name, Params p)
    : sc_core::sc_module(name),
      i_pci("i_pci"),
      irq_i("irq_i", p.board_base.size()),
      m_p(std::move(p)),
      m_cycle(sc_core::sc_time(1.0 / m_p.board_clock_hz, sc_core::SC_SEC)),
      m_board_times(boards()),
      m_dma_started(boards(), 0),
      m_irq_count(boards()),
      m_done_pending(boards(), 0),
      m_done_time(boards()),
      m_isr(boards()) {
  if (m_p.layout.size() != boards())
    throw std::invalid_argument(std::string(this->name()) + ": a column layout per board is needed");
  for (size_t b = 0; b < boards(); ++b) m_dma_locks.push_back(std::make_unique<sc_core::sc_mutex>());
  for (auto& c : m_irq_count) c.fill(0);
  SC_THREAD(driver);
}

// Register accesses are uncached PCI cycles: the thread waits for each (the bus charges the
// arbitration, the transaction and the bridge's and the register file's time). Several words
// go in one transaction, in whole words per bus burst.
void HostCpu::pci(size_t board, tlm::tlm_command cmd, uint64_t reg, void* data, unsigned bytes) {
  const unsigned most = std::max(4u, m_p.pci_burst_bytes / 4 * 4);
  if (bytes > most) {
    for (unsigned o = 0; o < bytes; o += most)
      pci(board, cmd, reg + o, static_cast<unsigned char*>(data) + o, std::min(most, bytes - o));
    return;
  }
  tlm::tlm_generic_payload gp;
  gp.set_command(cmd);
  gp.set_address(m_p.board_base[board] + m_p.layout[board].regs_offset() + reg);
  gp.set_data_ptr(static_cast<unsigned char*>(data));
  gp.set_data_length(bytes);
  gp.set_streaming_width(bytes);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_dmi_allowed(false);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  i_pci->b_transport(gp, delay);
  if (delay > sc_core::SC_ZERO_TIME) sc_core::wait(delay);
  if (gp.is_response_error())
    SC_REPORT_ERROR("demvp/host_cpu", (std::string(cmd == tlm::TLM_READ_COMMAND ? "register read" : "register write") +
                                       " failed: " + gp.get_response_string()).c_str());
}

uint32_t HostCpu::read_reg(size_t board, const regs::RegSpec& reg) {
  uint32_t v = 0;
  pci(board, tlm::TLM_READ_COMMAND, reg.offset, &v, 4);
  return v;
}

void HostCpu::write_reg(size_t board, const regs::RegSpec& reg, uint32_t value) {
  pci(board, tlm::TLM_WRITE_COMMAND, reg.offset, &value, 4);
}

void HostCpu::resume_run(size_t board, uint32_t steps) {
  if (!m_p.resume_run) SC_REPORT_ERROR("demvp/host_cpu", "a restart inside a run needs Params::resume_run");
  else m_p.resume_run(board, steps);
}

// The board's interrupt (level): after the driver's wake-up latency, read the causes, clear
// them (clearing the done cause acknowledges the control unit's interrupt), and tell the
// waiters. With several boards the done time is read with the done cause, from the board's
// cycle counter. A restart starts the handler at the checkpoint's time, in the phase the
// checkpoint saved: a handler that was waking then reads the causes when the run's did.
void HostCpu::isr(size_t b) {
  Isr& h = m_isr[b];
  if (m_resume && m_resume_time > sc_core::sc_time_stamp()) sc_core::wait(m_resume_time - sc_core::sc_time_stamp());
  if (h.phase == IsrPhase::waking) h.wake += sc_core::sc_time_stamp();  // saved as the time left
  for (;;) {
    if (h.phase != IsrPhase::waking) {
      while (!irq_i[b].read()) sc_core::wait(irq_i[b].value_changed_event());
      h.phase = IsrPhase::waking;
      h.wake = sc_core::sc_time_stamp() + m_p.interrupt_latency;
    }
    sc_core::wait(h.wake - sc_core::sc_time_stamp());
    h.phase = IsrPhase::serving;
    const uint32_t s = read_reg(b, regs::kIrqStatus);
    if (s == 0) {
      h.phase = IsrPhase::idle;
      m_irq_served.notify(sc_core::SC_ZERO_TIME);
      continue;
    }
    write_reg(b, regs::kIrqStatus, s);
    if ((s & regs::kIrqDone) && m_want_done_time) {
      uint32_t c[2] = {0, 0};
      pci(b, tlm::TLM_READ_COMMAND, regs::kDoneCyclesLo.offset, c, 8);
      const uint64_t cycles = (static_cast<uint64_t>(c[1]) << 32) | c[0];
      m_done_time[b] = sc_core::sc_time::from_value(cycles * m_cycle.value());
    }
    for (int i = 0; i < 32; ++i)
      if (s & (1u << i)) ++m_irq_count[b][static_cast<size_t>(i)];
    if (s & regs::kIrqDone) ++m_done_pending[b];
    h.phase = IsrPhase::idle;
    m_irq_served.notify(sc_core::SC_ZERO_TIME);
  }
}

uint64_t HostCpu::irq_seen(size_t b, uint32_t causes) const {
  uint64_t n = 0;
  for (int i = 0; i < 32; ++i)
    if (causes & (1u << i)) n += m_irq_count[b][static_cast<size_t>(i)];
  return n;
}

// Sleeps until a handler has served one of `causes` of board b since `seen` was taken.
void HostCpu::wait_irq(size_t b, uint32_t causes, uint64_t seen) {
  while (irq_seen(b, causes) == seen) sc_core::wait(m_irq_served);
}

void HostCpu::wait_done(size_t b) {
  while (m_done_pending[b] == 0) sc_core::wait(m_irq_served);
  --m_done_pending[b];
}

// The RC1000's bank handshake (section 4.1: "each of the 4 banks may be granted to either the
// host CPU or the FPGA"): request, then read the grant; a bank the FPGA holds is granted later,
// with an interrupt.
void HostCpu::acquire_banks(size_t b, uint32_t banks) {
  uint32_t causes = 0;
  for (int i = 0; i < regs::kMaxBanks; ++i)
    if (banks & (1u << i)) causes |= regs::irq_bank(i);
  write_reg(b, regs::kBankRequest, banks);
  for (;;) {
    const uint64_t seen = irq_seen(b, causes);
    if ((read_reg(b, regs::kBankGrant) & banks) == banks) return;
    wait_irq(b, causes, seen);
  }
}

void HostCpu::release_banks(size_t b, uint32_t banks) { write_reg(b, regs::kBankRelease, banks); }

uint64_t HostCpu::queue_dma(size_t b, bool to_pci, uint64_t pci_addr, int bank, uint64_t offset,
                            uint64_t bytes, bool irq) {
  sc_core::sc_mutex& lock = *m_dma_locks[b];
  lock.lock();
  const uint64_t local = static_cast<uint64_t>(bank) * m_p.layout[b].bank_bytes + offset;
  write_reg(b, regs::kDmaPciLo, static_cast<uint32_t>(pci_addr));
  write_reg(b, regs::kDmaPciHi, static_cast<uint32_t>(pci_addr >> 32));
  write_reg(b, regs::kDmaLocalLo, static_cast<uint32_t>(local));
  write_reg(b, regs::kDmaLocalHi, static_cast<uint32_t>(local >> 32));
  write_reg(b, regs::kDmaLength, static_cast<uint32_t>(bytes));
  write_reg(b, regs::kDmaCtrl, regs::kDmaStart | (to_pci ? regs::kDmaToPci : 0u) | (irq ? regs::kDmaIrq : 0u));
  const uint64_t ticket = ++m_dma_started[b];
  lock.unlock();
  return ticket;
}

// Until the DMA engine has finished job `ticket` (its job counter, modulo 2^32).
void HostCpu::wait_dma(size_t b, uint64_t ticket) {
  for (;;) {
    const uint64_t seen = irq_seen(b, regs::kIrqDma);
    const uint32_t done = read_reg(b, regs::kDmaDone);
    if (static_cast<int32_t>(done - static_cast<uint32_t>(ticket)) >= 0) return;
    wait_irq(b, regs::kIrqDma, seen);
  }
}

// The column's entry of the board's column table (records, step of the last write-back), read
// until that step is `step`; the board's interrupt tells when its first or last column is
// written back.
uint64_t HostCpu::stored_records(size_t b, int local, int64_t step) {
  const uint32_t cause = local == 0 ? regs::kIrqFirstStored : regs::kIrqLastStored;
  for (;;) {
    const uint64_t seen = irq_seen(b, cause);
    uint32_t entry[2] = {0, 0};
    pci(b, tlm::TLM_READ_COMMAND, regs::kColumnRecords.at(static_cast<uint64_t>(local)), entry, 8);
    if (static_cast<int64_t>(entry[1]) >= step + 1) return entry[0];
    wait_irq(b, cause, seen);
  }
}

// Every board's particle records, one DMA job per column between its SRAM area and its place
// in the host's particle buffer (column k at k x host_column_bytes), moved by the boards' DMA
// engines at once (they share the bus; the driver programs the boards' jobs in turn). The host
// takes every bank first. Downloading, it knows the records of each column from its buffer;
// reading back, it reads them from each board's column table.
void HostCpu::dma_all(bool to_board) {
  const size_t B = boards();
  std::vector<std::vector<std::pair<int, uint64_t>>> jobs(B);  // (column, bytes)
  for (size_t b = 0; b < B; ++b) {
    const ColumnLayout& l = m_p.layout[b];
    acquire_banks(b, (1u << l.banks) - 1u);
    std::vector<uint32_t> table;
    if (!to_board) {
      table.resize(2 * static_cast<size_t>(l.columns));
      pci(b, tlm::TLM_READ_COMMAND, regs::kColumnRecords.offset, table.data(),
          static_cast<unsigned>(4 * table.size()));
    }
    for (int i = 0; i < l.columns; ++i) {
      const int k = l.first_column + i;
      const uint64_t records = to_board ? static_cast<uint64_t>(m_p.records[static_cast<size_t>(k)])
                                        : table[2 * static_cast<size_t>(i)];
      const uint64_t bytes = records * static_cast<uint64_t>(m_p.record_bytes);
      if (bytes > 0) jobs[b].emplace_back(k, bytes);
    }
  }
  std::vector<uint64_t> last(B, 0);
  size_t most = 0;
  for (const auto& j : jobs) most = std::max(most, j.size());
  for (size_t n = 0; n < most; ++n)
    for (size_t b = 0; b < B; ++b) {
      if (n >= jobs[b].size()) continue;
      const auto [k, bytes] = jobs[b][n];
      const auto [bank, offset] = m_p.layout[b].column(k);
      last[b] = queue_dma(b, !to_board, m_p.host_buffer_base + static_cast<uint64_t>(k) * m_p.host_column_bytes,
                          bank, offset, bytes, n + 1 == jobs[b].size());
    }
  for (size_t b = 0; b < B; ++b)
    if (last[b] > 0) wait_dma(b, last[b]);
}

// The host computing the steps itself, one step at a time, each step taking the time its
// software says the work that step did costs.
void HostCpu::run_software() {
  HostSoftware& software = *m_p.software;
  software.start();
  double charged = 0;
  for (int64_t s = 0; s < m_p.steps; ++s) {
    software.step();
    const double total = software.seconds();
    sc_core::wait(sc_core::sc_time(total - charged, sc_core::SC_SEC));
    charged = total;
    if (on_step) on_step(s + 1);
    if (m_p.stop_requested && m_p.stop_requested()) break;
  }
  m_phases.compute = m_phases.total = sc_core::sc_time_stamp();
  m_finished = true;
  sc_core::sc_stop();
}

void HostCpu::driver() {
  if (m_p.software) {
    run_software();
    return;
  }
  const size_t B = boards();
  m_want_done_time = B > 1;
  for (size_t b = 0; b < B; ++b) sc_core::sc_spawn([this, b] { isr(b); });
  const sc_core::sc_time t0 = sc_core::sc_time_stamp();
  int64_t first_step = 0;
  if (m_resume) {
    // Restart from a checkpoint: the boards hold the restored state (their registers too);
    // continue at its time.
    sc_core::wait(m_resume_time - sc_core::sc_time_stamp());
    first_step = m_resume_step;
  } else {
    // The interrupts the driver serves: done, DMA jobs, bank grants; with several boards the
    // write-back of the edge columns its neighbours need.
    for (size_t b = 0; b < B; ++b) {
      uint32_t enable = regs::kIrqDone | regs::kIrqDma;
      for (int i = 0; i < m_p.layout[b].banks; ++i) enable |= regs::irq_bank(i);
      if (b > 0) enable |= regs::kIrqFirstStored;
      if (b + 1 < B) enable |= regs::kIrqLastStored;
      write_reg(b, regs::kIrqEnable, enable);
    }
    dma_all(true);
    for (size_t b = 0; b < B; ++b) release_banks(b, (1u << m_p.layout[b].banks) - 1u);
    m_compute_start = sc_core::sc_time_stamp();
    m_phases.download = m_compute_start - t0;
  }
  if (m_p.boards_hold_particles) m_p.boards_hold_particles();
  if (B > 1) {
    run_steps_together(first_step);
  } else {
    const int64_t per_start = m_p.per_step ? 1 : m_p.steps;
    if (m_resume && !m_p.per_step && first_step >= m_p.steps) {
      // A checkpoint of the run's last step boundary (taken in the control unit's step hook,
      // before it ended its run): the control unit ends the run as it would have, with no step
      // left, and the host takes the done interrupt and reads back.
      resume_run(0, 0u);
      wait_done(0);
    }
    for (int64_t done = first_step; done < m_p.steps; done += per_start) {
      const int64_t n = std::min(per_start, m_p.steps - done);
      if (m_resume && !m_p.per_step && done == first_step) {
        // The run's start was written before the checkpoint: the board's run goes on.
        resume_run(0, static_cast<uint32_t>(n));
      } else {
        write_reg(0, regs::kSteps, static_cast<uint32_t>(n));
        write_reg(0, regs::kCtrl, regs::kCtrlStart);
      }
      wait_done(0);
      if (on_step) on_step(done + n);
      if (m_p.per_step ? stop_here(done + n) : (m_p.stop_requested && m_p.stop_requested())) break;
    }
  }
  const sc_core::sc_time t2 = sc_core::sc_time_stamp();
  m_phases.compute = t2 - m_compute_start;
  if (m_p.steps_over) m_p.steps_over();
  dma_all(false);
  m_phases.readback = sc_core::sc_time_stamp() - t2;
  m_phases.total = sc_core::sc_time_stamp() - t0;
  m_finished = true;
  // No interrupt handler is stopped in the middle of a register access (its transaction would
  // be left on a thread's stack that the kernel never unwinds).
  for (;;) {
    bool serving = false;
    for (const Isr& h : m_isr) serving |= h.phase == IsrPhase::serving;
    if (!serving) break;
    sc_core::wait(m_irq_served);
  }
  sc_core::sc_stop();
}

// A step boundary the host sees: asks the stop check once and tells on_boundary.
bool HostCpu::stop_here(int64_t steps_done) {
  const bool stop = m_p.stop_requested && m_p.stop_requested();
  if (on_boundary) on_boundary(steps_done, stop);
  return stop;
}

void HostCpu::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(boards()), "boards");
  if (!ar.is_loading() && m_pending > 0)
    throw std::logic_error(std::string(name()) + ": checkpoint with edge transfers in flight");
  ar & m_phases & m_compute_start & m_board_times & m_exchange & m_step_rows & m_dma_started;
  if (ar.is_loading() && (m_board_times.size() != boards() || m_dma_started.size() != boards()))
    throw ArchiveError("the checkpoint is corrupted (host statistics for the wrong number of boards)");
  // Each interrupt handler: waiting for its line, or in its wake-up latency with the time left
  // until it reads the causes. One on the bus is refused, as a transfer in flight is.
  for (size_t b = 0; b < boards(); ++b) {
    Isr& h = m_isr[b];
    if (!ar.is_loading() && h.phase == IsrPhase::serving)
      throw std::logic_error(std::string(name()) + ": checkpoint while board " + std::to_string(b) +
                             "'s interrupt handler is on the bus");
    int phase = static_cast<int>(h.phase);
    sc_core::sc_time left = h.phase == IsrPhase::waking ? h.wake - sc_core::sc_time_stamp() : sc_core::SC_ZERO_TIME;
    ar & phase & left;
    if (ar.is_loading()) {
      if ((phase != static_cast<int>(IsrPhase::idle) && phase != static_cast<int>(IsrPhase::waking)) ||
          left > m_p.interrupt_latency)
        throw ArchiveError("the checkpoint is corrupted (board " + std::to_string(b) + "'s interrupt handler: phase " +
                           std::to_string(phase) + ", " + left.to_string() + " to its wake-up, the latency is " +
                           m_p.interrupt_latency.to_string() + ")");
      h.phase = static_cast<IsrPhase>(phase);
      h.wake = left;  // made a time when the restarted handler starts (isr)
    }
  }
}

sc_core::sc_mutex& HostCpu::host_bank_lock(size_t board, int bank) {
  auto& m = m_bank_locks[{board, bank}];
  if (!m) m = std::make_unique<sc_core::sc_mutex>();
  return *m;
}

// One edge column of board `src` to board `dst`'s halo area (section 6.1, Fig. 12): once the
// column is written back in this step, takes both banks (granted when the FPGAs have released
// them), moves the records by the source board's DMA engine over the bus into the neighbour's
// window, and gives the banks back. Banks are taken in (board, bank) order: no deadlock.
void HostCpu::transfer(size_t src, int column, size_t dst, int which, int64_t step) {
  const ColumnLayout& s = m_p.layout[src];
  const ColumnLayout& d = m_p.layout[dst];
  const uint64_t bytes = stored_records(src, column - s.first_column, step) * static_cast<uint64_t>(m_p.record_bytes);
  const auto [sbank, soff] = s.column(column);
  const auto [dbank, doff] = d.halo(which);
  std::pair<size_t, int> a{src, sbank}, b{dst, dbank};
  if (b < a) std::swap(a, b);
  host_bank_lock(a.first, a.second).lock();
  host_bank_lock(b.first, b.second).lock();
  const sc_core::sc_time t0 = sc_core::sc_time_stamp();
  acquire_banks(src, 1u << sbank);
  acquire_banks(dst, 1u << dbank);
  m_exchange.bank_wait += sc_core::sc_time_stamp() - t0;
  if (bytes > 0) {
    const uint64_t window = m_p.board_base[dst] + static_cast<uint64_t>(dbank) * d.bank_bytes + doff;
    wait_dma(src, queue_dma(src, true, window, sbank, soff, bytes, true));
  }
  release_banks(src, 1u << sbank);
  release_banks(dst, 1u << dbank);
  host_bank_lock(b.first, b.second).unlock();
  host_bank_lock(a.first, a.second).unlock();
  ++m_exchange.transfers;
  m_exchange.bus_bytes += bytes;
  if (m_p.delivered) m_p.delivered(dst, which, step);
  exchanged(src, bytes);
}

// The same edge column through host memory (section 6.1, Eq. 6: "two columns ... read from each
// FPGA and two ... written in the FPGA"): the source board's DMA reads it from SRAM into the
// host buffer at `host_addr` once the FPGA has released its bank, then the destination board's
// DMA writes it from there into its halo area once that FPGA has released the bank (Fig. 12). The
// host holds one bank at a time; both legs cross the shared bus.
void HostCpu::transfer_via_host(size_t src, int column, size_t dst, int which, int64_t step,
                                uint64_t host_addr) {
  const ColumnLayout& s = m_p.layout[src];
  const uint64_t bytes = stored_records(src, column - s.first_column, step) * static_cast<uint64_t>(m_p.record_bytes);
  auto leg = [&](size_t board, int bank, uint64_t offset, bool to_pci) {
    sc_core::sc_mutex& lock = host_bank_lock(board, bank);
    lock.lock();
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    acquire_banks(board, 1u << bank);
    m_exchange.bank_wait += sc_core::sc_time_stamp() - t0;
    if (bytes > 0) {
      wait_dma(board, queue_dma(board, to_pci, host_addr, bank, offset, bytes, true));
      ++m_exchange.transfers;
      m_exchange.bus_bytes += bytes;
    }
    release_banks(board, 1u << bank);
    lock.unlock();
  };
  const auto [sbank, soff] = s.column(column);
  leg(src, sbank, soff, true);
  const auto [dbank, doff] = m_p.layout[dst].halo(which);
  leg(dst, dbank, doff, false);
  if (m_p.delivered) m_p.delivered(dst, which, step);
  exchanged(src, bytes);
}

// An edge column delivered: counted, and the barrier told.
void HostCpu::exchanged(size_t src, uint64_t bytes) {
  m_exchange.bytes += bytes;
  ++m_exchange.columns;
  m_board_times[src].bytes_sent += bytes;
  m_delivered.emplace_back(sc_core::sc_time_stamp(), bytes);
  --m_pending;
  m_transfer_done.notify(sc_core::SC_ZERO_TIME);
}

// Several boards: one start per step on every board; meanwhile each board's edge columns go to
// its neighbours; the host waits for every board and every transfer (the barrier: the slowest
// sets the pace), then the step ends for all of them.
void HostCpu::lane(size_t b, int side) {
  for (;;) {
    while (!m_lane_work[2 * b + static_cast<size_t>(side)].pending) sc_core::wait(m_step_start);
    Lane w = m_lane_work[2 * b + static_cast<size_t>(side)];
    m_lane_work[2 * b + static_cast<size_t>(side)].pending = false;
    const size_t dst = side == 0 ? b - 1 : b + 1;
    const int which = side == 0 ? 1 : 0;  // the left edge lands in the left neighbour's right halo
    if (m_p.exchange_via_host)
      transfer_via_host(b, w.column, dst, which, w.step,
                        m_p.exchange_buffer_base + (2 * b + static_cast<size_t>(side)) * m_p.exchange_slot_bytes);
    else
      transfer(b, w.column, dst, which, w.step);
  }
}

void HostCpu::run_steps_together(int64_t first_step) {
  const size_t B = boards();
  // Two exchange lanes per board (its left and right edge), each one thread for the whole run:
  // started per step by m_step_start (spawning threads per step would cost more than the rest).
  m_lane_work.assign(2 * B, Lane{});
  for (size_t b = 0; b < B; ++b)
    for (int side = 0; side < 2; ++side)
      if ((side == 0 && b > 0) || (side == 1 && b + 1 < B))
        sc_core::sc_spawn([this, b, side] { lane(b, side); });
  for (int64_t step = first_step; step < m_p.steps; ++step) {
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    const uint64_t bytes0 = m_exchange.bytes, hidden0 = m_exchange.hidden_bytes;
    for (size_t b = 0; b < B; ++b) {
      write_reg(b, regs::kSteps, 1u);
      write_reg(b, regs::kCtrl, regs::kCtrlStart);
    }
    m_delivered.clear();
    for (size_t b = 0; b < B; ++b) {
      const int first = m_p.layout[b].first_column, last = first + m_p.layout[b].columns - 1;
      if (b > 0) {
        ++m_pending;
        m_lane_work[2 * b] = Lane{true, first, step};
      }
      if (b + 1 < B) {
        ++m_pending;
        m_lane_work[2 * b + 1] = Lane{true, last, step};
      }
    }
    m_step_start.notify(sc_core::SC_ZERO_TIME);
    std::vector<sc_core::sc_time> done(B);
    for (size_t b = 0; b < B; ++b) {
      wait_done(b);
      done[b] = m_done_time[b];
    }
    const sc_core::sc_time all_done = *std::max_element(done.begin(), done.end());
    while (m_pending > 0) sc_core::wait(m_transfer_done);
    for (const auto& [t, bytes] : m_delivered)
      if (t <= all_done) m_exchange.hidden_bytes += bytes;
    if (sc_core::sc_time_stamp() > all_done) m_exchange.exposed += sc_core::sc_time_stamp() - all_done;
    const sc_core::sc_time barrier = sc_core::sc_time_stamp();
    StepRow row;
    for (size_t b = 0; b < B; ++b) {
      m_board_times[b].compute += done[b] - t0;
      m_board_times[b].barrier_wait += barrier - done[b];
      row.slowest_compute = std::max(row.slowest_compute, done[b] - t0);
      row.barrier_wait_max = std::max(row.barrier_wait_max, barrier - done[b]);
    }
    row.bytes = m_exchange.bytes - bytes0;
    row.hidden_bytes = m_exchange.hidden_bytes - hidden0;
    row.time = sc_core::sc_time_stamp() - t0;
    m_step_rows.push_back(row);
    if (m_p.step_barrier) m_p.step_barrier();  // the host's barrier ends the step for every board
    if (on_step) on_step(step + 1);
    if (stop_here(step + 1)) break;
  }
}

}  // namespace demvp::sc
