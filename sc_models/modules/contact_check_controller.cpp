#include "modules/contact_check_controller.hpp"

#include <algorithm>

#include "engine/work_source.hpp"

namespace demvp::sc {

ContactCheckController::ContactCheckController(sc_core::sc_module_name name, hw::WorkSource& work,
                                               std::vector<ContactCheckUnit*> units, WriteBackUnit& wb)
    : sc_core::sc_module(name), m_work(&work), m_units(std::move(units)), m_wb(wb) {
  SC_METHOD(process);  // the controller's waits (and its own end when nobody observes it)
  sensitive << m_resume;
  dont_initialize();
}

void ContactCheckController::start(int column, const RamSet& rams) {
  m_column = column;
  m_ports.reset(rams);
  m_phase = Phase::ports;
  advance(false);
}

// Section 4.3.9: the column's pairs split evenly over the n units, each one pair per fast-clock
// cycle plus its pipeline depth (ContactCheckUnit::service_time); the neighbour-list writes
// (two slot entries per candidate) go to the write back unit when the check starts. The group
// ends at the slowest unit's end: one timed event.
void ContactCheckController::check(const sc_core::sc_time& now) {
  const hw::CcWork w = m_work->contact_check(m_column);
  const uint64_t n = m_units.size(), pairs = w.pairs();
  m_job = m_wb.post(w.inserts, m_column);
  sc_core::sc_time slowest = sc_core::SC_ZERO_TIME;
  for (uint64_t i = 0; i < n; ++i) {
    ContactCheckUnit& u = *m_units[i];
    const uint64_t s = share(pairs, n, i);
    const sc_core::sc_time t =
        s > 0 ? u.cycles(static_cast<double>(s + static_cast<uint64_t>(u.pipeline_depth()))) : sc_core::SC_ZERO_TIME;
    u.start(m_column, s, t);
    slowest = std::max(slowest, t);
  }
  m_phase = Phase::checking;
  m_end_time = now + slowest;
  // As in ColumnUnit::advance: no stale notification may remain. A delta notification when no
  // unit has pairs.
  sc_core::sc_event& end = m_observed ? m_end : m_resume;
  end.cancel();
  end.notify(slowest);
}

// The controller's job on one column, in phases as ColumnUnit::advance: the two block RAMs'
// ports, the check, the write back of the neighbour lists.
void ContactCheckController::advance(bool in_process) {
  const sc_core::sc_time now = sim_now();
  switch (m_phase) {
    case Phase::idle:
      return;
    case Phase::ports: {
      const auto book = [this](const sc_core::sc_time& t) {
        for (ContactCheckUnit* u : m_units) u->stalls().add("bram_port", t);
      };
      if (!m_ports.take(now, book)) {
        if (in_process) next_trigger(m_ports.blocked_on());
        else m_resume.notify(sc_core::SC_ZERO_TIME);
        return;
      }
      check(now);
      return;
    }
    case Phase::checking:
      if (now < m_end_time) return;  // a stray resume
      for (ContactCheckUnit* u : m_units) u->finish();
      if (!m_wb.done(m_job)) {
        m_phase = Phase::write_back;
        m_wait_since = now;
        m_wb.add_waiter();
        if (in_process) next_trigger(m_wb.finished_event());
        else m_resume.notify();  // the controller's method waits, later in this delta
        return;
      }
      break;
    case Phase::write_back:
      if (!m_wb.done(m_job)) {
        next_trigger(m_wb.finished_event());
        return;
      }
      m_wb.remove_waiter();
      for (ContactCheckUnit* u : m_units) u->stalls().add("write_back", now - m_wait_since);
      break;
  }
  m_ports.release();
  m_phase = Phase::idle;
  if (in_process) m_done.notify();  // else the caller of end_if_due() took the end itself
}

}  // namespace demvp::sc
