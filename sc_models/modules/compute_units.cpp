#include "modules/compute_units.hpp"

namespace demvp::sc {

// The thread each unit was, unrolled into phases: ports (one block RAM after the other, in slot
// order), the unit's other resources, the work, the write back.
void ColumnUnit::advance(bool in_process) {
  const sc_core::sc_time now = sim_now();
  switch (m_phase) {
    case Phase::idle:
      return;  // a stray resume: nothing to do
    case Phase::ports:
      if (!m_ports.take(now, [this](const sc_core::sc_time& w) { stalls().add("bram_port", w); })) {
        if (in_process) next_trigger(m_ports.blocked_on());
        else resume_later();
        return;
      }
      if (!acquire_resources(m_job_column, in_process)) return;
      m_wb = nullptr;
      {
        const sc_core::sc_time t = begin_job(m_job_column);
        begin_work(m_job_column);
        m_phase = Phase::working;
        m_end_time = now + t;
        // A zero-length job's end that the FSM took before its delta notification fired leaves
        // that notification pending, and a pending delta notification would swallow this one.
        sc_core::sc_event& end = m_observed ? m_end_observed : m_end;
        end.cancel();
        end.notify(t);
      }
      return;
    case Phase::working:
      end_work();
      if (m_wb && !m_wb->done(m_ticket)) {
        m_phase = Phase::write_back;
        m_wait_since = now;
        m_wb->add_waiter();
        if (in_process) next_trigger(m_wb->finished_event());
        else m_resume.notify();  // the unit's method waits, later in this delta
        return;
      }
      finish(in_process);
      return;
    case Phase::write_back:
      if (!m_wb->done(m_ticket)) {
        next_trigger(m_wb->finished_event());
        return;
      }
      m_wb->remove_waiter();
      stalls().add("write_back", now - m_wait_since);
      finish(true);
      return;
  }
}

// notify: the unit took its end itself (the caller of end_if_due() sees the completion at once).
void ColumnUnit::finish(bool notify) {
  m_ports.release();
  m_phase = Phase::idle;
  if (notify) m_done.notify();
}

// The banks of the job (its store's and its load's), taken in ascending order (the host takes
// banks in ascending order too: no deadlock). Banks the job does not need are given back first.
bool InterfaceUnit::acquire_resources(int k, bool in_process) {
  const sc_core::sc_time now = sim_now();
  if (!m_acquiring) {
    int a = m_bank_of(k).first, b = m_load_column >= 0 ? m_bank_of(m_load_column).first : -1;
    if (b == a) b = -1;
    if (b >= 0 && b < a) std::swap(a, b);
    m_need[0] = a;
    m_need[1] = b;
    if (holds(a) && (b < 0 || holds(b))) return true;
    for (int& h : m_held)
      if (h >= 0 && h != a && h != b) {
        m_banks[static_cast<size_t>(h)]->release(Owner::fpga);
        h = -1;
      }
    m_acquiring = true;
    m_asked[0] = m_asked[1] = false;
    m_bank_asked = now;
  }
  bool waited = false;
  for (int i = 0; i < 2; ++i) {
    const int bank = m_need[i];
    if (bank < 0 || holds(bank)) continue;
    SramBank* s = m_banks[static_cast<size_t>(bank)];
    if (m_asked[i] ? s->owner() != Owner::fpga : !s->request_or_queue(Owner::fpga)) {
      m_asked[i] = true;
      if (in_process) next_trigger(s->granted_event());
      else resume_later();
      return false;
    }
    waited = waited || m_asked[i];
    (m_held[0] < 0 ? m_held[0] : m_held[1]) = bank;
  }
  if (waited) stalls().add("sram_bank", now - m_bank_asked);
  m_acquiring = false;
  return true;
}

// The column's records between its SRAM area (the bank the unit owns for the job) and the
// engine, in the layout's bytes.
void InterfaceUnit::read_column(int k) {
  const auto [bank, offset] = m_bank_of(k);
  const size_t n = static_cast<size_t>(m_engine.population(k));
  const uint8_t* src = m_banks[static_cast<size_t>(bank)]->fpga_read_view(offset, n * m_record->bytes(), m_bytes_buf);
  m_engine.load_column(k, src, *m_record);
  loaded(k);
}

// The store encoded the column into the engine's bytes (ColumnEngine::column_bytes): they go to SRAM as they are.
void InterfaceUnit::write_column(int k) {
  const auto [bank, offset] = m_bank_of(k);
  const size_t n = static_cast<size_t>(m_engine.population(k)) * m_record->bytes();
  const uint8_t* const src = m_engine.column_bytes(k);
  m_banks[static_cast<size_t>(bank)]->fpga_write_with(offset, n, m_bytes_buf, [&](uint8_t* dst) {
    if (n != 0) std::memcpy(dst, src, n);  // an empty column's bytes are no pointer
  });
}

sc_core::sc_time InterfaceUnit::begin_job(int k) {
  const auto rb = static_cast<uint64_t>(p_record_bytes);
  const int load = m_load_column;
  // A work source that moves the bytes itself (the work computed ahead) moved them, in the
  // same order.
  const bool ahead = m_work->moves_bytes();
  const bool moves = m_record && m_moves_bytes && !ahead;
  for (const int c : {m_store ? -1 : k, load}) {  // the columns this job loads
    if (c < 0 || !m_record || ahead) continue;
    if (moves) read_column(c);
    else loaded(c);
  }
  const hw::IfWork w = m_store ? m_work->store(k) : m_work->load(k);
  if (moves && m_store && m_engine.keeps_bytes()) write_column(k);  // else the store wrote them
  const uint64_t bytes = w.records * rb;
  m_bytes += bytes;
  SramBank& bank = *m_banks[static_cast<size_t>(m_bank_of(k).first)];
  sc_core::sc_time sram = bank.fpga_access(bytes, m_store);
  uint64_t words = (bytes + 3) / 4;
  if (load >= 0) {  // the swap's second stream
    const uint64_t lbytes = m_work->load(load).records * rb;
    m_bytes += lbytes;
    SramBank& lbank = *m_banks[static_cast<size_t>(m_bank_of(load).first)];
    const sc_core::sc_time lsram = lbank.fpga_access(lbytes, false);
    const uint64_t lwords = (lbytes + 3) / 4;
    if (&lbank == &bank) {
      sram += lsram;
      words += lwords;
    } else {
      sram = std::max(sram, lsram);
      words = std::max(words, lwords);
    }
  }
  const sc_core::sc_time clk = cycles(static_cast<double>(words));
  return sram > clk ? sram : clk;
}

void InterfaceUnit::release_banks() {
  for (int& h : m_held)
    if (h >= 0) {
      m_banks[static_cast<size_t>(h)]->release(Owner::fpga);
      h = -1;
    }
}

}  // namespace demvp::sc
