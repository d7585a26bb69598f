// A unit added through the unit table alone (sc_models/modules/unit_table.hpp) appears in the
// report, in the VCD and in the checkpoint: the worked example of docs/architecture.md, "Adding
// a unit, changing a unit's timing". The test-only unit, compiled only into this executable and
// registered in one place (register_unit at the top of sc_main), watches block RAM slot 0: it is
// busy while the slot holds a column, counts the columns it held (its own report figure
// "columns_held" and its own signal "columns_held"), and keeps the count in its checkpoint.
// The platform runs small.ini for three steps with a VCD; the test then checks
//  - report: units.probe_unit with the unit's jobs, busy time and columns_held;
//  - VCD: top.board0.probe_unit.busy and .columns_held declared, with value changes;
//  - checkpoint: board 0's state saved at the first step boundary and loaded after the run gives
//    back the probe's count of then (the run went on, so the count had grown);
// and that every unit booked only the stall causes its row lists.
#include <cmath>
#include "sc_test_main.hpp"

#include <fstream>
#include <set>

#include "outputs/vcd_tracer.hpp"
#include "top/report.hpp"
#include "top/top.hpp"

using namespace demvp;

namespace {

class ProbeUnit : public sc::FpgaUnit {
 public:
  SC_HAS_PROCESS(ProbeUnit);
  ProbeUnit(sc_core::sc_module_name name, double clock_hz, sc::BlockRam& slot) : FpgaUnit(name, clock_hz), m_slot(slot) {
    slot.enable_signals(true);  // the slot's column signal is what the probe watches
    SC_METHOD(watch);
    sensitive << slot.s_column;
    dont_initialize();
  }
  sc_core::sc_signal<int> s_held{"s_held", 0};
  uint64_t held() const { return m_held; }
  void checkpoint(Archive& ar) override {
    FpgaUnit::checkpoint(ar);
    ar & m_held;
    if (ar.is_loading()) s_held.write(static_cast<int>(m_held));
  }

 private:
  void watch() {
    const int c = m_slot.s_column.read();
    if (m_busy) end_work();
    m_busy = c >= 0;
    if (!m_busy) return;
    begin_work(c);
    ++m_held;
    s_held.write(static_cast<int>(m_held));
  }
  sc::BlockRam& m_slot;
  bool m_busy = false;
  uint64_t m_held = 0;
};

sc::UnitSpec probe_spec() {
  sc::UnitSpec u;
  u.name = u.module = "probe_unit";
  u.section = "none: a test-only unit (tests/sc/test_unit_table_extra.cpp)";
  u.clock = sc::UnitClock::fast;
  u.binding_candidate = false;
  u.make = [](const sc::UnitContext& c, const std::string& m, double hz) -> std::unique_ptr<sc::FpgaUnit> {
    return std::make_unique<ProbeUnit>(m.c_str(), hz, *c.slots[0]);
  };
  u.signals = [](sc::FpgaUnit& x, std::vector<sc::UnitSignal>& out) {
    out.push_back({"columns_held", nullptr, &static_cast<ProbeUnit&>(x).s_held, 32});
  };
  u.figures = [](const sc::FpgaUnit& x) {
    return std::vector<sc::UnitFigure>{{"columns_held", static_cast<const ProbeUnit&>(x).held()}};
  };
  return u;
}

ProbeUnit* find_probe(sc::Board& b) {
  for (const sc::Board::Unit& u : b.units())
    if (u.name == "probe_unit") return dynamic_cast<ProbeUnit*>(u.unit.get());
  return nullptr;
}

// The ids of the VCD variables <leaf> in scope probe_unit, and how many value changes follow.
int vcd_changes(const std::string& path, const std::string& leaf, bool& declared) {
  std::ifstream in(path);
  std::string line, scope, id;
  std::vector<std::string> scopes;
  bool body = false;
  int changes = 0;
  declared = false;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string t0, t1, t2, t3, t4;
    w >> t0 >> t1 >> t2 >> t3 >> t4;
    if (t0 == "$scope") scopes.push_back(t2);
    else if (t0 == "$upscope") scopes.pop_back();
    else if (t0 == "$var" && !scopes.empty() && scopes.back() == "probe_unit" && t4 == leaf) {
      declared = true;
      id = t3;
    } else if (t0 == "$enddefinitions") {
      body = true;
    } else if (body && !id.empty() && !line.empty() && line[0] != '#' && line[0] != '$') {
      const std::string tail = line[0] == 'b' ? t1 : line.substr(1);
      if (tail == id) ++changes;
    }
  }
  return changes;
}

}  // namespace

int sc_main(int, char*[]) {
  sc::register_unit(probe_spec());  // the one place the test-only unit is added
  Config cfg = load_config_file(DEMVP_SOURCE_DIR "/configs/small.ini");
  cfg.run.steps = 3;
  validate(cfg);
  const Assembly a = generate(cfg);
  PlatformTop top("top", cfg, a, false);
  sc::Board& b = top.board(0);
  ProbeUnit* probe = find_probe(b);
  if (!SC_CHECK(probe != nullptr)) return demvp::test::finish("unit_table_extra");
  const std::string vcd_path = "test_unit_table_extra.vcd";
  VcdTracer vcd("vcd", vcd_path, 0, 100, uint64_t{1} << 30);
  trace_platform(top, vcd, 1);
  std::string saved;
  uint64_t held_then = 0, jobs_then = 0;
  top.set_boundary_hook([&](int64_t steps, bool) {
    if (steps != 1) return;
    Archive ar = Archive::saving();
    b.checkpoint(ar);
    saved = ar.data();
    held_then = probe->held();
    jobs_then = probe->jobs();
  });
  sc_core::sc_start();
  std::string err;
  SC_CHECK(vcd.finish(err));
  SC_CHECK(top.host().finished());

  // The report: the unit's block, in the table's place (after the FPGA's units).
  RunInfo info;
  const Json r = make_report(top, info);
  const Json& u = field(r, "units", "probe_unit");
  SC_CHECK(!u.is_null());
  SC_CHECK(probe->held() > 3);
  SC_CHECK_EQ(static_cast<uint64_t>(integer(u, "columns_held")), probe->held());
  SC_CHECK_EQ(static_cast<uint64_t>(integer(u, "jobs")), probe->jobs());
  // The report's seconds: the time's count of resolution steps over the steps in a second.
  const double per_second = std::round(1.0 / sc_core::sc_get_time_resolution().to_seconds());
  SC_CHECK(num(u, "busy_s") > 0 && num(u, "busy_s") == static_cast<double>(probe->busy_time().value()) / per_second);
  SC_CHECK_EQ(num(u, "clock_hz"), cfg.fpga.fast_clock_hz);
  std::vector<std::string> order;
  for (const auto& [name, j] : members(field(r, "units")).items()) order.push_back(name);
  SC_CHECK(!order.empty() && order.back() == "probe_unit");

  // The VCD: its busy signal and its own signal, with value changes.
  bool declared = false;
  const int busy_changes = vcd_changes(vcd_path, "busy", declared);
  std::printf("probe_unit in the VCD: %d changes of busy\n", busy_changes);
  SC_CHECK(busy_changes > 0);
  SC_CHECK(declared);
  SC_CHECK(vcd_changes(vcd_path, "columns_held", declared) > 3);
  SC_CHECK(declared);

  // The checkpoint: board 0's state of step 1 gives the probe back its count of then.
  SC_CHECK(!saved.empty());
  SC_CHECK(held_then > 0 && held_then < probe->held());
  Archive ar = Archive::loading(saved);
  b.checkpoint(ar);
  SC_CHECK_EQ(probe->held(), held_then);
  SC_CHECK_EQ(probe->jobs(), jobs_then);

  // Every unit booked only the stall causes of its row.
  for (const sc::Board::Unit& x : b.units()) {
    const std::set<std::string> allowed(x.spec->stall_causes.begin(), x.spec->stall_causes.end());
    for (const auto& [cause, t] : x.unit->stalls().by_cause)
      demvp::test::check(allowed.count(cause) == 1, (x.name + " books only its row's stall causes").c_str(),
                         __FILE__, __LINE__, cause);
  }
  return demvp::test::finish("unit_table_extra");
}
