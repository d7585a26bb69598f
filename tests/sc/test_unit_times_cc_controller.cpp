// The contact check controller on its own, to the picosecond (section 4.3.9;
// sc_models/modules/contact_check_controller.hpp; docs/architecture.md's unit table): three
// columns of M discs, each started by the test at a known time t0 on n = 3 contact check units.
// The column's pairs (M^2 within it, fpga.cc_pairs = ordered, plus L x L between the boundary
// strips with the next column) are split evenly over the units, the first pairs % n one pair
// more; each unit takes its share + fpga.ccu_pipeline_depth fast-clock cycles, and the column is
// done when the slowest unit is and its neighbour lists (two entries per candidate) are written
// back:
//   column 0: done at t0 + the slowest share's time; no stall;
//   column 1: the test holds both ports of column 2's block RAM until t0 + 1 us: the check
//             starts then, done 1 us later than column 0's rule, and every unit books 1 us of
//             "bram_port";
//   column 2: the test posts a write-back job of W entries just before the start: the check
//             ends at its own time but the column is done only when the write back has written
//             W + its entries, and every unit books the difference as "write_back".
// With the argument one-cycle-more the units are built with one pipeline cycle more than the
// configuration the expected times are computed from: the test must fail (CTest: WILL_FAIL).
#include "column_path.hpp"
#include "modules/contact_check_controller.hpp"

#include <memory>

using namespace demvp;
using sc_core::SC_SEC;
using sc_core::sc_time;

namespace {
constexpr int C = 3, M = 20, L = M / 2;
constexpr uint64_t W = 5000;  // the write-back job ahead of column 2's
}

struct Bench : sc_core::sc_module {
  SC_HAS_PROCESS(Bench);
  Bench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e)
      : sc_core::sc_module(n), engine(e), wb("write_back_unit", cfg.fpga.fast_clock_hz) {
    for (int i = 0; i < C; ++i)
      bram.push_back(std::make_unique<sc::BlockRam>(("bram" + std::to_string(i)).c_str(), cfg.fpga.bram_capacity));
    std::vector<sc::ContactCheckUnit*> us;
    for (int i = 0; i < cfg.fpga.ccus; ++i) {
      ccu.push_back(std::make_unique<sc::ContactCheckUnit>(("ccu" + std::to_string(i)).c_str(),
                                                           cfg.fpga.fast_clock_hz, cfg.fpga.ccu_pipeline_depth));
      us.push_back(ccu.back().get());
    }
    ctrl = std::make_unique<sc::ContactCheckController>("contact_check_controller", e, us, wb);
    SC_THREAD(run);
  }
  // Column k at t0[k]: returns when the controller signals done.
  void column(int k, sc::RamSet rams) {
    t0[k] = sc_core::sc_time_stamp();
    const uint64_t before = engine.stats().candidates;
    ctrl->start(k, rams);
    if (!ctrl->idle()) wait(ctrl->done_event());
    done[k] = sc_core::sc_time_stamp();
    inserts[k] = 2 * (engine.stats().candidates - before);
  }
  void run() {
    for (auto& b : bram) b->assign(static_cast<int>(&b - &bram[0]));
    for (int k = 0; k < engine.columns(); ++k) engine.load(k);  // the interface unit's loads
    wait(1, sc_core::SC_US);
    column(0, {bram[0].get(), bram[1].get()});
    wait(1, sc_core::SC_US);
    bram[2]->acquire();
    bram[2]->acquire();
    sc_core::sc_spawn([this] {
      wait(hold);
      bram[2]->release();
      bram[2]->release();
    });
    column(1, {bram[1].get(), bram[2].get()});
    wait(1, sc_core::SC_US);
    wb.post(W, -1);
    column(2, {bram[2].get()});
    finished = true;
  }
  hw::ColumnEngine& engine;
  sc::WriteBackUnit wb;
  std::vector<std::unique_ptr<sc::BlockRam>> bram;
  std::vector<std::unique_ptr<sc::ContactCheckUnit>> ccu;
  std::unique_ptr<sc::ContactCheckController> ctrl;
  const sc_time hold{1, sc_core::SC_US};
  sc_time t0[C], done[C];
  uint64_t inserts[C] = {};
  bool finished = false;
};

int sc_main(int argc, char* argv[]) {
  const bool mutated = argc > 1 && std::string(argv[1]) == "one-cycle-more";
  Config cfg = demvp::test::one_column_config();
  cfg.fpga.col_target = M;
  cfg.fpga.ccus = 3;
  const Assembly a = demvp::test::columns(C, M, 0.45);
  hw::ColumnEngine e(cfg, a);
  SC_CHECK_EQ(e.columns(), C);
  Config unit = cfg;
  if (mutated) unit.fpga.ccu_pipeline_depth += 1;
  Bench b("bench", unit, e);
  sc_core::sc_start();
  SC_CHECK(b.finished);

  const FpgaConfig& f = cfg.fpga;
  auto fast = [&](double n) { return sc_time(n / f.fast_clock_hz, SC_SEC); };
  const uint64_t n = static_cast<uint64_t>(f.ccus);
  auto pairs = [&](int k) { return uint64_t{M} * M + (k + 1 < C ? uint64_t{L} * L : 0); };
  // The slowest unit: the first, whose share is ceil(pairs / n).
  auto t_check = [&](int k) { return fast(static_cast<double>((pairs(k) + n - 1) / n + f.ccu_pipeline_depth)); };
  for (int k = 0; k < C; ++k) SC_CHECK(b.inserts[k] > 0 && fast(static_cast<double>(b.inserts[k])) < t_check(k));
  SC_CHECK_EQ(b.done[0], b.t0[0] + t_check(0));
  SC_CHECK_EQ(b.done[1], b.t0[1] + b.hold + t_check(1));
  const sc_time wb_end = b.t0[2] + fast(static_cast<double>(W + b.inserts[2]));
  SC_CHECK(wb_end > b.t0[2] + t_check(2));
  SC_CHECK_EQ(b.done[2], wb_end);
  for (uint64_t i = 0; i < n; ++i) {
    sc::ContactCheckUnit& u = *b.ccu[i];
    uint64_t checked = 0;
    sc_time busy;
    for (int k = 0; k < C; ++k) {
      const uint64_t s = sc::ContactCheckController::share(pairs(k), n, i);
      SC_CHECK_EQ(s, pairs(k) / n + (i < pairs(k) % n ? 1 : 0));
      checked += s;
      busy += fast(static_cast<double>(s + f.ccu_pipeline_depth));
    }
    SC_CHECK_EQ(u.pairs_checked(), checked);
    SC_CHECK_EQ(u.busy_time(), busy);
    SC_CHECK_EQ(u.jobs(), uint64_t{C});
    SC_CHECK_EQ(u.stalls().by_cause.size(), size_t{2});
    SC_CHECK_EQ(u.stalls().by_cause["bram_port"], b.hold);
    SC_CHECK_EQ(u.stalls().by_cause["write_back"], wb_end - (b.t0[2] + t_check(2)));
  }
  return demvp::test::finish("unit_times_cc_controller");
}
