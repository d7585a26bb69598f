// The control unit's schedule, watched from outside while the whole platform runs a busy
// assembly: no two of the interface, contact check, force update and movement update units
// ever work on the same column at once; every unit works only on a column that a block-RAM
// slot holds; the six slots never hold the same column twice; and the units really overlap
// (Fig. 8): most of the time at least two of them are busy on different columns.
#include "sc_test_main.hpp"

#include "top.hpp"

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
    for (sc::FpgaUnit* u : units()) {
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
  sc::Board& m_b;
  int same_column = 0, not_resident = 0, double_held = 0, checks = 0, m_last_busy = 0;
  sc_core::sc_time m_last, m_overlap, m_observed;
};

int sc_main(int, char*[]) {
  Config cfg = load_config_file(DEMVP_SOURCE_DIR "/tests/configs/dense.ini");
  cfg.run.steps = 5;
  cfg.fpga.ccus = 3;
  validate(cfg);
  const Assembly a = generate(cfg);
  tlm::tlm_global_quantum::instance().set(sc_core::sc_time(1, sc_core::SC_US));
  PlatformTop top("top", cfg, a, false);
  Monitor mon("monitor", top.board(0));
  sc_core::sc_start();
  std::printf("checks %d, two or more units busy %.1f %% of the time\n", mon.checks, 100 * mon.overlap_share());
  SC_CHECK(mon.checks > 1000);
  SC_CHECK_EQ(mon.same_column, 0);
  SC_CHECK_EQ(mon.not_resident, 0);
  SC_CHECK_EQ(mon.double_held, 0);
  SC_CHECK(mon.overlap_share() > 0.5);
  SC_CHECK(top.host().finished());
  return demvp::test::finish("fsm_exclusive");
}
