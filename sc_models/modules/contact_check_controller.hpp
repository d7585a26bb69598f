// Contact check controller (section 4.3.9): takes the block RAMs of columns k and k+1, has the
// functional engine check the column's pairs (M^2 within it, fpga.cc_pairs = ordered, plus the
// boundary strips with k+1: section 4.3.2), splits the pairs evenly over the n contact check
// units (the first pairs % n units one pair more), and ends the column when the slowest unit is
// done and the neighbour lists are written back. The contact check timing is here, in one place
// (check()): a unit checks one bounding-box pair per fast-clock cycle and adds its pipeline depth.
// The units keep their own busy time, jobs, stalls and trace signals; a port wait or a
// write-back wait is booked on every unit of the group.
//
// Driven by the control unit's FSM (observe_end(): the FSM is sensitive to end_event() and takes
// the group's end with end_if_due(), one activation for every end of a time) or on its own (a
// test: the controller's method takes the end and notifies done_event()).
#pragma once

#include <vector>

#include "modules/compute_units.hpp"

namespace demvp::sc {

class ContactCheckController : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(ContactCheckController);
  ContactCheckController(sc_core::sc_module_name name, hw::WorkSource& work,
                         std::vector<ContactCheckUnit*> units, WriteBackUnit& wb);

  // The share of `pairs` that unit i of n checks.
  static uint64_t share(uint64_t pairs, uint64_t n, uint64_t i) { return pairs / n + (i < pairs % n ? 1 : 0); }

  // Starts the check of (global) column `column` on the block RAMs `rams` (columns k and k+1).
  void start(int column, const RamSet& rams);
  // Where the check takes its work (FpgaUnit::set_work_source).
  void set_work_source(hw::WorkSource& w) { m_work = &w; }
  bool idle() const { return m_phase == Phase::idle; }
  // From elaboration on, the group's end is notified on end_event() for the caller to take with
  // end_if_due(); done_event() is then notified only for an end the controller took itself
  // (after a port or write-back wait).
  void observe_end() { m_observed = true; }
  sc_core::sc_event& end_event() { return m_end; }
  sc_core::sc_event& done_event() { return m_done; }
  void end_if_due() {
    if (m_phase == Phase::checking && sim_now() >= m_end_time) advance(false);
  }
  const std::vector<ContactCheckUnit*>& units() const { return m_units; }

 private:
  enum class Phase { idle, ports, checking, write_back };
  void process() { advance(true); }
  void advance(bool in_process);
  void check(const sc_core::sc_time& now);  // the engine's work and the group's time

  hw::WorkSource* m_work;
  std::vector<ContactCheckUnit*> m_units;
  WriteBackUnit& m_wb;
  bool m_observed = false;
  int m_column = -1;
  Phase m_phase = Phase::idle;
  PortClaim m_ports;
  sc_core::sc_time m_wait_since, m_end_time;
  WriteBackUnit::Ticket m_job = 0;
  sc_core::sc_event m_end, m_done, m_resume;
};

}  // namespace demvp::sc
