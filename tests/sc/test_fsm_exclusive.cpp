// The control unit's schedule, watched from outside while the whole platform runs a busy
// assembly: no two of the interface, contact check, force update and movement update units
// ever work on the same column at once; every unit works only on a column that a block-RAM
// slot holds; the six slots never hold the same column twice; and the units really overlap
// (Fig. 8): most of the time at least two of them are busy on different columns. With the paper
// schedule (the default; argument "dataflow" for the other) also: columns start only at period
// boundaries, when no unit is in the middle of a column, and the interface unit's jobs start at
// a period's start (loads while the pipeline fills) or at the movement update unit's end (the
// swap), never beside it.
#include "sc_test_main.hpp"

#include "top/top.hpp"

using namespace demvp;

struct Monitor : sc_core::sc_module {
  SC_HAS_PROCESS(Monitor);
  Monitor(sc_core::sc_module_name n, sc::Board& b) : sc_core::sc_module(n), m_b(b) {
    b.enable_signals();
    SC_METHOD(check);
    for (sc::FpgaUnit* u : units()) sensitive << u->s_busy << u->s_column;
    for (int i = 0; i < sc::Board::kBramSlots; ++i) sensitive << b.bram(i).s_column;
    dont_initialize();
  }
  std::vector<sc::FpgaUnit*> units() {
    return {&m_b.ccu(0), &m_b.force_update(), &m_b.movement_update(), &m_b.interface_unit()};
  }
  void check() {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (m_last_busy >= 2) m_overlap += now - m_last;
    m_observed += now - m_last;
    m_last = now;
    std::vector<int> cols;
    for (int i = 0; i < sc::Board::kBramSlots; ++i) {
      const int c = m_b.bram(i).s_column.read();
      if (c < 0) continue;
      for (int d : cols)
        if (d == c) ++double_held;
      cols.push_back(c);
    }
    std::vector<int> busy;
    const std::vector<sc::FpgaUnit*> us = units();
    for (size_t i = 0; i < us.size(); ++i) {
      const bool on = us[i]->s_busy.read();
      const int col = on ? us[i]->s_column.read() : -1;
      if (col != m_col[i]) {  // an interval ends and/or begins now
        if (m_col[i] >= 0) m_iv[i].back().end = now;
        if (col >= 0) m_iv[i].push_back({now, sc_core::SC_ZERO_TIME, col});
        m_col[i] = col;
      }
    }
    for (sc::FpgaUnit* u : us) {
      if (!u->s_busy.read()) continue;
      const int c = u->s_column.read();
      for (int d : busy)
        if (d == c) ++same_column;
      bool resident = false;
      for (int d : cols) resident |= d == c;
      if (!resident) ++not_resident;
      busy.push_back(c);
    }
    m_last_busy = static_cast<int>(busy.size());
    ++checks;
  }
  double overlap_share() const { return m_observed.to_seconds() > 0 ? m_overlap / m_observed : 0; }
  // Paper schedule: a contact check, force update or movement update column that starts while a
  // unit is in the middle of a column; an interface job that starts neither at a period's start
  // nor at the end of a movement update.
  void period_checks(int& mid_column_starts, int& stray_interface_jobs) const {
    std::vector<sc_core::sc_time> starts, mu_ends;
    for (size_t i = 0; i < 3; ++i)
      for (const Interval& v : m_iv[i]) starts.push_back(v.start);
    for (const Interval& v : m_iv[2]) mu_ends.push_back(v.end);
    for (const sc_core::sc_time& t : starts)
      for (size_t i = 0; i < 4; ++i)
        for (const Interval& v : m_iv[i])
          if (v.start < t && t < v.end) ++mid_column_starts;
    for (const Interval& v : m_iv[3]) {
      bool at_mu_end = false, beside = false;
      for (const sc_core::sc_time& t : mu_ends) at_mu_end |= t == v.start;
      for (size_t i = 0; i < 3; ++i)
        for (const Interval& w : m_iv[i]) beside |= w.start < v.start && v.start < w.end;
      for (const Interval& w : m_iv[2]) beside |= v.start < w.end && w.start < v.end;  // beside the movement update
      if (beside && !at_mu_end) ++stray_interface_jobs;
    }
  }
  struct Interval {
    sc_core::sc_time start, end;
    int column;
  };
  std::vector<Interval> m_iv[4];  // busy intervals of ccu0, force, movement, interface
  int m_col[4] = {-1, -1, -1, -1};
  sc::Board& m_b;
  int same_column = 0, not_resident = 0, double_held = 0, checks = 0, m_last_busy = 0;
  sc_core::sc_time m_last, m_overlap, m_observed;
};

int sc_main(int argc, char* argv[]) {
  Config cfg = load_config_file(DEMVP_SOURCE_DIR "/tests/configs/dense.ini");
  cfg.run.steps = 5;
  cfg.fpga.ccus = 3;
  const bool dataflow = argc > 1 && std::string(argv[1]) == "dataflow";
  cfg.fpga.schedule = dataflow ? Schedule::dataflow : Schedule::paper;
  validate(cfg);
  const Assembly a = generate(cfg);
  tlm::tlm_global_quantum::instance().set(sc_core::sc_time(1, sc_core::SC_US));
  PlatformTop top("top", cfg, a, false);
  Monitor mon("monitor", top.board(0));
  sc_core::sc_start();
  std::printf("checks %d, two or more units busy %.1f %% of the time\n", mon.checks, 100 * mon.overlap_share());
  SC_CHECK(mon.checks > (dataflow ? 1000 : 500));
  SC_CHECK_EQ(mon.same_column, 0);
  SC_CHECK_EQ(mon.not_resident, 0);
  SC_CHECK_EQ(mon.double_held, 0);
  // The paper schedule's periods are as long as their slowest path (here the movement update
  // and the interface unit's swap after it), so the other units wait for the period's end.
  SC_CHECK(mon.overlap_share() > (dataflow ? 0.4 : 0.25));
  SC_CHECK(top.host().finished());
  int mid = 0, stray = 0;
  mon.period_checks(mid, stray);
  std::printf("%s schedule: %d column starts in mid-column, %d interface jobs beside the others\n",
              dataflow ? "dataflow" : "paper", mid, stray);
  if (dataflow) {
    SC_CHECK(mid > 0);  // the units run ahead as their inputs allow
  } else {
    SC_CHECK_EQ(mid, 0);
    SC_CHECK_EQ(stray, 0);
  }
  return demvp::test::finish(dataflow ? "fsm_exclusive dataflow" : "fsm_exclusive");
}
