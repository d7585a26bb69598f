#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/host_cpu.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace demvp::sc {

HostCpu::HostCpu(sc_core::sc_module_name name, Params p, std::vector<Board*> boards)
    : sc_core::sc_module(name), i_pci("i_pci"), irq_i("irq_i", boards.size()), m_p(std::move(p)),
      m_boards(std::move(boards)), m_board_times(m_boards.size()), m_dma_started(m_boards.size(), 0) {
  SC_THREAD(driver);
}

void HostCpu::write_reg(size_t board, uint64_t reg, uint32_t value) {
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(m_p.board_base[board] + m_boards[board]->bridge().regs_offset() + reg);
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

// Every board's particle records, one DMA job per column between its SRAM area and its place
// in the host's particle buffer (column k at k x host_column_bytes), moved by the boards' DMA
// engines at once (they share the bus). The host takes every bank first.
void HostCpu::dma_all(DmaJob::Dir dir) {
  m_qk.sync();
  for (size_t bi = 0; bi < m_boards.size(); ++bi) {
    Board* b = m_boards[bi];
    hw::ColumnEngine& e = b->engine();
    for (int i = 0; i < b->banks(); ++i) b->bank(i).request(Owner::host);
    for (int k = b->first_column(); k < b->first_column() + b->columns(); ++k) {
      const uint64_t bytes = static_cast<uint64_t>(e.population(k)) * static_cast<uint64_t>(m_p.record_bytes);
      if (bytes == 0) continue;
      const auto [bank, offset] = b->column_location(k);
      DmaJob j;
      j.dir = dir;
      j.bus_addr = m_p.host_buffer_base + static_cast<uint64_t>(k) * m_p.host_column_bytes;
      j.bank = static_cast<unsigned>(bank);
      j.bank_offset = offset;
      j.bytes = bytes;
      b->dma().start(j);
      ++m_dma_started[bi];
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

// The host computing the steps itself: the float reference, one step at a time, each step
// taking the time the host cost model gives for the work that step did.
void HostCpu::run_software() {
  m_software = std::make_unique<ReferenceSim>(*m_p.software_config, *m_p.software_assembly);
  const HostCostModel model(m_p.software_config->host);
  double charged = 0;
  for (int64_t s = 0; s < m_p.steps; ++s) {
    m_software->step();
    const double total = model.seconds(m_software->counts());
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
  if (m_p.software_config) {
    run_software();
    return;
  }
  const sc_core::sc_time t0 = sc_core::sc_time_stamp();
  int64_t first_step = 0;
  if (m_resume) {
    // Restart from a checkpoint: the boards hold the restored state; continue at its time.
    sc_core::wait(m_resume_time - sc_core::sc_time_stamp());
    m_qk.reset();
    first_step = m_resume_step;
  } else {
    dma_all(DmaJob::to_board);
    m_compute_start = sc_core::sc_time_stamp();
    m_phases.download = m_compute_start - t0;
    for (Board* b : m_boards)
      for (int i = 0; i < b->banks(); ++i) b->bank(i).release(Owner::host);
  }
  if (m_boards.size() > 1) {
    run_steps_together(first_step);
  } else {
    const int64_t per_start = m_p.per_step ? 1 : m_p.steps;
    if (m_resume && !m_p.per_step && first_step >= m_p.steps) {
      // A checkpoint of the run's last step boundary (taken in the control unit's step hook,
      // before it ended its run): the control unit ends the run as it would have, with no step
      // left, and the host takes the done interrupt and reads back.
      m_boards[0]->control().resume(0);
      wait_irqs();
      write_reg(0, ControlUnit::kRegCtrl, 2u);
      m_qk.sync();
    }
    for (int64_t done = first_step; done < m_p.steps; done += per_start) {
      const int64_t n = std::min(per_start, m_p.steps - done);
      if (m_resume && !m_p.per_step && done == first_step) {
        m_boards[0]->control().resume(static_cast<uint32_t>(n));  // its start was written before
      } else {
        write_reg(0, ControlUnit::kRegSteps, static_cast<uint32_t>(n));
        write_reg(0, ControlUnit::kRegCtrl, 1u);
      }
      wait_irqs();
      write_reg(0, ControlUnit::kRegCtrl, 2u);
      m_qk.sync();
      if (on_step) on_step(done + n);
      if (m_p.per_step ? stop_here(done + n) : (m_p.stop_requested && m_p.stop_requested())) break;
    }
  }
  const sc_core::sc_time t2 = sc_core::sc_time_stamp();
  m_phases.compute = t2 - m_compute_start;
  dma_all(DmaJob::from_board);
  m_phases.readback = sc_core::sc_time_stamp() - t2;
  m_phases.total = sc_core::sc_time_stamp() - t0;
  m_finished = true;
  sc_core::sc_stop();
}

// A step boundary the host sees: asks the stop check once and tells on_boundary.
bool HostCpu::stop_here(int64_t steps_done) {
  const bool stop = m_p.stop_requested && m_p.stop_requested();
  if (on_boundary) on_boundary(steps_done, stop);
  return stop;
}

void HostCpu::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(m_boards.size()), "boards");
  if (!ar.is_loading() && m_pending > 0)
    throw std::logic_error(std::string(name()) + ": checkpoint with edge transfers in flight");
  ar & m_phases & m_compute_start & m_board_times & m_exchange & m_step_rows & m_dma_started;
  if (ar.is_loading() && (m_board_times.size() != m_boards.size() || m_dma_started.size() != m_boards.size()))
    throw ArchiveError("the checkpoint is corrupted (host statistics for the wrong number of boards)");
}

sc_core::sc_mutex& HostCpu::host_bank_lock(size_t board, int bank) {
  auto& m = m_bank_locks[{board, bank}];
  if (!m) m = std::make_unique<sc_core::sc_mutex>();
  return *m;
}

void HostCpu::dma_and_wait(size_t board, const DmaJob& job) {
  DmaEngine& d = m_boards[board]->dma();
  const uint64_t ticket = ++m_dma_started[board];
  d.start(job);
  while (d.jobs_done() < ticket) sc_core::wait(d.done_event());
}

// One edge column of board `src` to board `dst`'s halo area (section 6.1, Fig. 12): waits until
// the FPGAs have released both banks, moves the records by the source board's DMA engine over
// the bus, and gives the banks back. Banks are taken in (board, bank) order: no deadlock.
void HostCpu::transfer(size_t src, int column, uint64_t bytes, size_t dst, int which, int64_t step) {
  Board& s = *m_boards[src];
  Board& d = *m_boards[dst];
  // The edge column leaves once this step has written it back to SRAM.
  const int local = column - s.first_column();
  while (s.control().stored_in_step(local) < step) sc_core::wait(s.control().stored_event());
  const auto [sbank, soff] = s.column_location(column);
  const auto [dbank, doff] = d.halo_location(which);
  std::pair<size_t, int> a{src, sbank}, b{dst, dbank};
  if (b < a) std::swap(a, b);
  host_bank_lock(a.first, a.second).lock();
  host_bank_lock(b.first, b.second).lock();
  const sc_core::sc_time t0 = sc_core::sc_time_stamp();
  s.bank(sbank).request(Owner::host);
  d.bank(dbank).request(Owner::host);
  m_exchange.bank_wait += sc_core::sc_time_stamp() - t0;
  if (bytes > 0) {
    const uint64_t window = m_p.board_base[dst] + d.bridge().bank_base(static_cast<unsigned>(dbank)) + doff;
    dma_and_wait(src, DmaJob{DmaJob::from_board, window, static_cast<unsigned>(sbank), soff, bytes});
  }
  s.bank(sbank).release(Owner::host);
  if (&s.bank(sbank) != &d.bank(dbank)) d.bank(dbank).release(Owner::host);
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
void HostCpu::transfer_via_host(size_t src, int column, uint64_t bytes, size_t dst, int which,
                                int64_t step, uint64_t host_addr) {
  Board& s = *m_boards[src];
  Board& d = *m_boards[dst];
  const int local = column - s.first_column();
  while (s.control().stored_in_step(local) < step) sc_core::wait(s.control().stored_event());
  const auto [sbank, soff] = s.column_location(column);
  auto leg = [&](size_t board, int bank, const DmaJob& j) {
    sc_core::sc_mutex& lock = host_bank_lock(board, bank);
    lock.lock();
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    m_boards[board]->bank(bank).request(Owner::host);
    m_exchange.bank_wait += sc_core::sc_time_stamp() - t0;
    if (j.bytes > 0) {
      dma_and_wait(board, j);
      ++m_exchange.transfers;
      m_exchange.bus_bytes += j.bytes;
    }
    m_boards[board]->bank(bank).release(Owner::host);
    lock.unlock();
  };
  leg(src, sbank, DmaJob{DmaJob::from_board, host_addr, static_cast<unsigned>(sbank), soff, bytes});
  const auto [dbank, doff] = d.halo_location(which);
  leg(dst, dbank, DmaJob{DmaJob::to_board, host_addr, static_cast<unsigned>(dbank), doff, bytes});
  if (m_p.delivered) m_p.delivered(dst, which, step);
  exchanged(src, bytes);
}

// An edge column delivered: counted, and the barrier told.
void HostCpu::exchanged(size_t src, uint64_t bytes) {
  m_exchange.bytes += bytes;
  ++m_exchange.columns;
  m_board_times[src].bytes_sent += bytes;
  if (m_all_done == sc_core::SC_ZERO_TIME) m_exchange.hidden_bytes += bytes;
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
      transfer_via_host(b, w.column, w.bytes, dst, which, w.step,
                        m_p.exchange_buffer_base + (2 * b + static_cast<size_t>(side)) * m_p.exchange_slot_bytes);
    else
      transfer(b, w.column, w.bytes, dst, which, w.step);
  }
}

void HostCpu::run_steps_together(int64_t first_step) {
  const size_t B = m_boards.size();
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
      write_reg(b, ControlUnit::kRegSteps, 1u);
      write_reg(b, ControlUnit::kRegCtrl, 1u);
    }
    m_qk.sync();
    m_all_done = sc_core::SC_ZERO_TIME;
    for (size_t b = 0; b < B; ++b) {
      const int first = m_boards[b]->first_column(), last = first + m_boards[b]->columns() - 1;
      auto bytes = [&](int k) {
        return static_cast<uint64_t>(m_boards[b]->engine().population(k)) * static_cast<uint64_t>(m_p.record_bytes);
      };
      if (b > 0) {
        ++m_pending;
        m_lane_work[2 * b] = Lane{true, first, bytes(first), step};
      }
      if (b + 1 < B) {
        ++m_pending;
        m_lane_work[2 * b + 1] = Lane{true, last, bytes(last), step};
      }
    }
    m_step_start.notify(sc_core::SC_ZERO_TIME);
    std::vector<sc_core::sc_time> done(B);
    for (size_t b = 0; b < B; ++b) {
      while (!irq_i[b].read()) sc_core::wait(irq_i[b].value_changed_event());
      done[b] = m_boards[b]->control().done_time();
    }
    m_all_done = *std::max_element(done.begin(), done.end());
    while (m_pending > 0) sc_core::wait(m_transfer_done);
    if (sc_core::sc_time_stamp() > m_all_done) m_exchange.exposed += sc_core::sc_time_stamp() - m_all_done;
    sc_core::wait(m_p.interrupt_latency);
    const sc_core::sc_time barrier = sc_core::sc_time_stamp();
    StepRow row;
    for (size_t b = 0; b < B; ++b) {
      m_board_times[b].compute += done[b] - t0;
      m_board_times[b].barrier_wait += barrier - done[b];
      row.slowest_compute = std::max(row.slowest_compute, done[b] - t0);
      row.barrier_wait_max = std::max(row.barrier_wait_max, barrier - done[b]);
      write_reg(b, ControlUnit::kRegCtrl, 2u);
    }
    row.bytes = m_exchange.bytes - bytes0;
    row.hidden_bytes = m_exchange.hidden_bytes - hidden0;
    m_qk.sync();
    row.time = sc_core::sc_time_stamp() - t0;
    m_step_rows.push_back(row);
    m_p.end_step();  // the host's barrier ends the step for every board
    if (on_step) on_step(step + 1);
    if (stop_here(step + 1)) break;
  }
}

}  // namespace demvp::sc
