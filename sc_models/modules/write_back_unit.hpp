// Write back unit (section 4.3.5): merges the results of the computational units into block
// RAM, one 256-bit entry per fast-clock cycle. A shared resource: jobs from the contact check,
// force update and movement update units queue in arrival order; a unit's column is complete
// when its write-back job is. Units post their job when they start, so results stream into the
// write-back unit while they are produced.
#pragma once

#include <deque>
#include <memory>
#include <stdexcept>
#include <string>

#include "modules/fpga_unit.hpp"

namespace demvp::sc {

class WriteBackUnit : public FpgaUnit {
 public:
  // A job is a ticket: the unit's column is written back when `done(ticket)`.
  using Ticket = uint64_t;

  SC_HAS_PROCESS(WriteBackUnit);
  WriteBackUnit(sc_core::sc_module_name name, double clock_hz) : FpgaUnit(name, clock_hz) {
    SC_METHOD(serve);  // a method, not a thread: no context switch per job
    sensitive << m_job_end;
    dont_initialize();
  }

  // A job's end is an event only when something depends on it: a job queued behind it, a unit
  // waiting for it, or a trace watching the busy signal. Otherwise the job is retired when the
  // unit is next used (or at the step's end, settle()), with the same end time the event would
  // have had: the job's start plus its entries. Most jobs find the unit idle and nobody waits for
  // them (docs/performance.md), so most cost no process activation.
  Ticket post(uint64_t entries, int column) {
    settle();
    if (!m_active && m_queue.empty()) {
      if (entries == 0) {  // idle and nothing to write: the job is complete at once
        begin_work(column);
        end_work();
        ++m_finished;
      } else {
        start({entries, column});  // idle: the job starts now
      }
    } else {
      m_queue.push_back({entries, column});
      arm();  // the job in progress must end as an event: it starts this one
    }
    return ++m_posted;
  }
  // Jobs are written in order, so ticket m_finished + 1 is the job in progress.
  bool done(Ticket t) const {
    return m_finished >= t ||
           (m_active && t == m_finished + 1 && sim_now() >= m_active_end);
  }
  // Blocks the calling thread until ticket `t` is written. A finished job is notified only
  // while someone waits: an event nobody waits for would only cost a delta cycle.
  void wait_for(Ticket t) {
    add_waiter();
    while (!done(t)) sc_core::wait(m_finished_ev);
    remove_waiter();
  }
  // The same for a method: add_waiter(), then check done() at every finished_event() until the
  // ticket is written, then remove_waiter().
  void add_waiter() {
    ++m_waiters;
    arm();
  }
  void remove_waiter() { --m_waiters; }
  const sc_core::sc_event& finished_event() const { return m_finished_ev; }
  // Retires an unarmed job whose end has come, at its end time (post() does it first; the control
  // unit calls it at every step's end, so that the statistics are complete and a checkpoint
  // finds the unit idle).
  void settle() {
    if (!m_active || m_armed || sim_now() < m_active_end) return;
    m_active = false;
    end_work_at(m_active_end);
    ++m_finished;
  }
  void checkpoint(Archive& ar) override {
    settle();
    if (!ar.is_loading() && (m_active || !m_queue.empty()))
      throw std::logic_error(std::string(name()) + ": checkpoint with write-back jobs in flight");
    FpgaUnit::checkpoint(ar);
    ar & m_posted & m_finished;
  }

 private:
  struct Job {
    uint64_t entries;
    int column;
  };
  // Runs at the end of an armed job (m_job_end); starts the next queued job if any.
  void serve() {
    m_armed = false;
    if (m_active) {
      m_active = false;
      end_work();
      ++m_finished;
      if (m_waiters > 0) m_finished_ev.notify();
    }
    if (m_queue.empty()) return;  // idle: the next post() starts its job itself
    const Job j = m_queue.front();
    m_queue.pop_front();
    start(j);
  }
  void start(const Job& j) {
    m_active = true;
    begin_work(j.column);
    m_active_end = sim_now() + cycles(static_cast<double>(j.entries));
    if (!m_queue.empty() || m_waiters > 0 || signals_enabled()) arm();
  }
  // The job in progress ends as an event (once).
  void arm() {
    if (!m_active || m_armed) return;
    m_armed = true;
    m_job_end.notify(m_active_end - sim_now());
  }
  std::deque<Job> m_queue;
  sc_core::sc_event m_job_end, m_finished_ev;
  sc_core::sc_time m_active_end;
  Ticket m_posted = 0, m_finished = 0;
  int m_waiters = 0;
  bool m_active = false, m_armed = false;
};

}  // namespace demvp::sc
