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
    sensitive << m_arrival;
    dont_initialize();
  }

  Ticket post(uint64_t entries, int column) {
    m_queue.push_back({entries, column});
    if (!m_active) m_arrival.notify(sc_core::SC_ZERO_TIME);
    return ++m_posted;
  }
  bool done(Ticket t) const { return m_finished >= t; }
  sc_core::sc_event& finished_event() { return m_finished_ev; }
  void checkpoint(Archive& ar) override {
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
  // Runs when a job arrives (static sensitivity) or when the job in progress is written
  // (timed trigger); starts the next queued job if any.
  void serve() {
    if (m_active) {
      m_active = false;
      end_work();
      ++m_finished;
      m_finished_ev.notify(sc_core::SC_ZERO_TIME);
    }
    if (m_queue.empty()) return;  // back to waiting for m_arrival
    const Job j = m_queue.front();
    m_queue.pop_front();
    m_active = true;
    begin_work(j.column);
    next_trigger(cycles(static_cast<double>(j.entries)));
  }
  std::deque<Job> m_queue;
  sc_core::sc_event m_arrival, m_finished_ev;
  Ticket m_posted = 0, m_finished = 0;
  bool m_active = false;
};

}  // namespace demvp::sc
