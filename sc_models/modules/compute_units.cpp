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

// The FPGA uses one SRAM bank at a time and gives the previous one back when it moves on.
bool InterfaceUnit::acquire_resources(int k, bool in_process) {
  const sc_core::sc_time now = sim_now();
  if (m_bank_wanted >= 0) {  // asked before; granted yet?
    SramBank* b = m_banks[static_cast<size_t>(m_bank_wanted)];
    if (b->owner() != Owner::fpga) {
      if (in_process) next_trigger(b->granted_event());
      else resume_later();
      return false;
    }
    stalls().add("sram_bank", now - m_bank_asked);
    m_bank = m_bank_wanted;
    m_bank_wanted = -1;
    return true;
  }
  const int bank = m_bank_of(k).first;
  if (bank == m_bank) return true;
  if (m_bank >= 0) m_banks[static_cast<size_t>(m_bank)]->release(Owner::fpga);
  m_bank = -1;
  SramBank* b = m_banks[static_cast<size_t>(bank)];
  if (b->request_or_queue(Owner::fpga)) {
    m_bank = bank;
    return true;
  }
  m_bank_wanted = bank;
  m_bank_asked = now;
  if (in_process) next_trigger(b->granted_event());
  else resume_later();
  return false;
}

sc_core::sc_time InterfaceUnit::begin_job(int k) {
  const hw::IfWork w = m_store ? m_engine.store(k) : m_engine.load(k);
  const uint64_t bytes = w.records * static_cast<uint64_t>(p_record_bytes);
  m_bytes += bytes;
  const sc_core::sc_time sram = m_banks[static_cast<size_t>(m_bank)]->fpga_access(bytes, m_store);
  const uint64_t words = (bytes + 3) / 4;
  const sc_core::sc_time clk = cycles(static_cast<double>(words));
  return sram > clk ? sram : clk;
}

void InterfaceUnit::release_banks() {
  if (m_bank >= 0) m_banks[static_cast<size_t>(m_bank)]->release(Owner::fpga);
  m_bank = -1;
}

}  // namespace demvp::sc
