// Timing check of the movement + interface path (paper Eq. 8, brief section 2): a column of M
// particles through the movement update unit (fpga.mu_cycles_per_particle = 6 cycles per
// particle at 7.5 MHz) and the interface unit's write-back to SRAM (34-byte records, one 32-bit
// word per 30 MHz cycle) takes 6M / 7.5 MHz + (17M / 2) / 30 MHz, each term at its own unit's
// clock. Tolerance: the two pipeline fills (mu_pipeline_depth slow cycles) and the write-back
// unit's tail (one entry per particle at 30 MHz, overlapped with the movement unit) stay inside
// 3 % for M = 125.
#include "column_path.hpp"

using namespace demvp;
using namespace demvp::sc;

struct Bench : sc_core::sc_module, demvp::test::ColumnPath {
  SC_HAS_PROCESS(Bench);
  Bench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e)
      : sc_core::sc_module(n), ColumnPath(cfg, e) {
    SC_THREAD(run);
  }
  void run() {
    bank.release(Owner::host);
    ifu.set_direction(false);
    ifu.start(0, {&bram});
    while (!ifu.idle()) wait(ifu.done_event());
    engine_cc_fu();
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    mu.start(0, {&bram});
    while (!mu.idle()) wait(mu.done_event());
    ifu.set_direction(true);
    ifu.start(0, {&bram});
    while (!ifu.idle()) wait(ifu.done_event());
    elapsed = sc_core::sc_time_stamp() - t0;
    mu_busy = mu.busy_time();
  }
  void engine_cc_fu();
  hw::ColumnEngine* engine = nullptr;
  sc_core::sc_time elapsed, mu_busy;
};

void Bench::engine_cc_fu() {
  engine->contact_check(0);
  engine->force_update(0);
}

int sc_main(int, char*[]) {
  Config cfg = demvp::test::one_column_config();
  const int M = 125;
  const Assembly a = demvp::test::one_column(M, 0.45);
  hw::ColumnEngine e(cfg, a);
  demvp::test::check(e.columns() == 1 && e.population(0) == M, "one column of M particles", __FILE__, __LINE__);
  Bench b("bench", cfg, e);
  b.engine = &e;
  // FpgaUnit::cycles() rounds as sc_time's own constructor does, for any clock and count.
  struct Probe : FpgaUnit {
    Probe(const char* n, double hz) : FpgaUnit(n, hz) {}
    sc_core::sc_time at(double c) const { return cycles(c); }
  };
  int mismatches = 0;
  const double clocks[] = {30e6, 7.5e6, 33.333e6, 1e9 / 3, 66e6, 300e6, 12345.678};
  for (size_t i = 0; i < std::size(clocks); ++i) {
    const Probe p(("probe" + std::to_string(i)).c_str(), clocks[i]);
    for (int c = 0; c < 300000; c += (c < 2000 ? 1 : 7)) {
      for (const double n : {static_cast<double>(c), c * 6.0 + 0.5, c * 1.25})
        if (p.at(n) != sc_core::sc_time(n / clocks[i], sc_core::SC_SEC)) ++mismatches;
    }
  }
  demvp::test::check(mismatches == 0, "cycles() equals sc_time(n / f, SC_SEC)", __FILE__, __LINE__,
                     std::to_string(mismatches));
  sc_core::sc_start();
  const double eq8 = 6.0 * M / cfg.fpga.slow_clock_hz + (17.0 * M / 2) / cfg.fpga.fast_clock_hz;
  const double got = b.elapsed.to_seconds();
  std::printf("Eq. 8: %.3f us; simulated movement + write-back: %.3f us (movement unit busy %.3f us)\n",
              eq8 * 1e6, got * 1e6, b.mu_busy.to_seconds() * 1e6);
  demvp::test::check(got >= eq8, "never faster than Eq. 8", __FILE__, __LINE__);
  demvp::test::check(got <= eq8 * 1.03, "within 3 % of Eq. 8", __FILE__, __LINE__,
                     std::to_string(got / eq8));
  // The terms are charged at their own clocks: the movement part alone is 6M at 7.5 MHz.
  const double mu_expected = (6.0 * M + cfg.fpga.mu_pipeline_depth) / cfg.fpga.slow_clock_hz;
  demvp::test::check(std::abs(b.mu_busy.to_seconds() - mu_expected) < 1e-12, "movement unit at 7.5 MHz",
                     __FILE__, __LINE__);
  return demvp::test::finish("eq8_timing");
}
