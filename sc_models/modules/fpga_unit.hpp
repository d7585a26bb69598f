// What every FPGA unit shares: its clock, busy/idle and current-column signals for tracing, and
// a ledger of busy time and stall time by cause (section 4.3; the units of Fig. 3).
#pragma once

#include <map>
#include <string>

#include <systemc>

#include "modules/archive_sc.hpp"

namespace demvp::hw {
class WorkSource;  // engine/work_source.hpp
}

namespace demvp::sc {

// The kernel's current time, as sc_time_stamp() gives it, without the library call (the FPGA's
// modules read it several times per column). Copy it: the reference follows the kernel's time.
inline const sc_core::sc_time& sim_now() { return sc_core::sc_get_curr_simcontext()->time_stamp(); }

struct StallLedger {
  std::map<std::string, sc_core::sc_time> by_cause;
  void add(const std::string& cause, const sc_core::sc_time& t) {
    if (t > sc_core::SC_ZERO_TIME) by_cause[cause] += t;
  }
  // The same for a literal: no string is built for the usual zero-length stall.
  void add(const char* cause, const sc_core::sc_time& t) {
    if (t > sc_core::SC_ZERO_TIME) by_cause[cause] += t;
  }
  void checkpoint(Archive& ar) { ar & by_cause; }
  sc_core::sc_time total() const {
    sc_core::sc_time s;
    for (const auto& [cause, t] : by_cause) s += t;
    return s;
  }
};

class FpgaUnit : public sc_core::sc_module {
 public:
  sc_core::sc_signal<bool> s_busy{"s_busy", false};
  sc_core::sc_signal<int> s_column{"s_column", -1};

  double clock_hz() const { return m_clock_hz; }
  sc_core::sc_time period() const { return m_period; }
  // n cycles, rounded once to the time resolution (not n times the rounded period): the value
  // sc_time(n / clock_hz, SC_SEC) has, without the library call (a few per column and step).
  // sc_time's constructor rounds v seconds to int64(v * steps_per_second + 0.5); so does the
  // inline operator*= on one step, since 1.0 * x == x (tests/sc/test_eq8_timing.cpp checks the
  // equality).
  sc_core::sc_time cycles(double n) const {
    sc_core::sc_time t = m_one_step;
    t *= n / m_clock_hz * m_steps_per_s;
    return t;
  }
  const sc_core::sc_time& busy_time() const { return m_busy; }
  const StallLedger& stalls() const { return m_stalls; }
  StallLedger& stalls() { return m_stalls; }
  uint64_t jobs() const { return m_jobs; }
  // The busy/column signals are driven only when someone watches them (a VCD, a test monitor):
  // signal updates cost simulation time on every job.
  void enable_signals(bool on) { m_signals = on; }
  bool signals_enabled() const { return m_signals; }
  // Statistics for a checkpoint, taken between steps when the unit is idle.
  virtual void checkpoint(Archive& ar) { ar & m_busy & m_stalls & m_jobs; }
  // Where a unit that calls the engine takes the work of its calls (engine/work_source.hpp):
  // the engine it was built with, or the board's work computed ahead on worker threads.
  virtual void set_work_source(hw::WorkSource& w) { m_work = &w; }

 protected:
  hw::WorkSource* m_work = nullptr;
  FpgaUnit(sc_core::sc_module_name name, double clock_hz)
      : sc_core::sc_module(name),
        m_clock_hz(clock_hz),
        m_period(sc_core::sc_time(1.0 / clock_hz, sc_core::SC_SEC)),
        m_steps_per_s(static_cast<double>(sc_core::sc_time(1.0, sc_core::SC_SEC).value())),
        m_one_step(sc_core::sc_time::from_value(1)) {
    SC_METHOD(drive_signals);
    sensitive << m_sig_changed;
    dont_initialize();
  }
  SC_HAS_PROCESS(FpgaUnit);

  // The accounting of a job in two halves: begin_work() when the unit starts, end_work() when
  // it is done. They may be called from different processes (a unit's job is started in the
  // control unit's activation), so the busy/column signals are driven by the unit's own method
  // drive_signals(), as the only writer, in the same delta (an immediate notification).
  void begin_work(int column) {
    if (m_signals) {
      m_sig_busy = true;
      m_sig_column = column;
      m_sig_changed.notify();
    }
    m_work_start = sim_now();
  }
  void end_work() { end_work_at(sim_now()); }
  // The same for a job that ended at `t` (at or before now), booked later.
  void end_work_at(const sc_core::sc_time& t) {
    m_busy += t - m_work_start;
    if (m_signals) {
      m_sig_busy = false;
      m_sig_changed.notify();
    }
    ++m_jobs;
  }
  // For units whose service time is known when they start (the contact check units): the same
  // accounting as work(), booked when the work is done; the unit drives its own signals.
  void book_work(const sc_core::sc_time& t) {
    m_busy += t;
    ++m_jobs;
  }
 private:
  void drive_signals() {
    s_busy.write(m_sig_busy);
    s_column.write(m_sig_column);
  }
  double m_clock_hz;
  sc_core::sc_time m_period;
  double m_steps_per_s;  // time-resolution steps per second (an integer, exact in a double)
  sc_core::sc_time m_one_step;
  sc_core::sc_time m_busy;
  StallLedger m_stalls;
  uint64_t m_jobs = 0;
  bool m_signals = false;
  sc_core::sc_time m_work_start;
  bool m_sig_busy = false;
  int m_sig_column = -1;
  sc_core::sc_event m_sig_changed;
};

}  // namespace demvp::sc
