// Timing check of the movement + interface path (paper Eq. 8): a column of M particles through
// the movement update unit (fpga.mu_cycles_per_particle = 6 cycles per particle at 7.5 MHz) and
// the interface unit (the default SRAM record, fpga.record_layout = paper: 34 bytes, one 32-bit
// word per 30 MHz cycle) takes
// 6M / 7.5 MHz + (17M / 2) / 30 MHz, each term at its own unit's clock. Two paths:
// - the write-back of the column alone (the dataflow schedule's store);
// - the paper schedule's swap: the column written back while the next column is read into the
//   same slot through its second port, each stream on its own SRAM bank: Eq. 8's 17M/2 term is
//   the whole job. With both columns in one bank the two streams share its port and the
//   interface part takes 17M cycles instead (checked too).
// Tolerance: the two pipeline fills (mu_pipeline_depth slow cycles) and the write-back unit's
// tail (one entry per particle at 30 MHz, overlapped with the movement unit) stay inside 3 % for
// M = 125.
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

// Four columns of M; the interface unit sees two banks: column `far` in bank 1, the rest in bank 0.
struct SwapBench : sc_core::sc_module {
  SC_HAS_PROCESS(SwapBench);
  SwapBench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e, int far)
      : sc_core::sc_module(n),
        bank0("bank0"),
        bank1("bank1"),
        wb("write_back_unit", cfg.fpga.fast_clock_hz),
        mu("movement_update_unit", cfg.fpga.slow_clock_hz, cfg.fpga.mu_cycles_per_particle,
           cfg.fpga.mu_pipeline_depth, e, wb),
        ifu("interface_unit", cfg.fpga.fast_clock_hz, demvp::test::default_record_bytes(), e, {&bank0, &bank1},
            [far](int k) { return std::pair<int, uint64_t>{k == far ? 1 : 0, 0}; }),
        m_e(e) {
    for (int i = 0; i < 4; ++i)
      bram.push_back(std::make_unique<sc::BlockRam>(("bram" + std::to_string(i)).c_str(), cfg.fpga.bram_capacity));
    i_host0.bind(bank0.t_host);
    i_host1.bind(bank1.t_host);
    SC_THREAD(run);
  }
  void job(int column, const RamSet& r) {
    ifu.start(column, r);
    while (!ifu.idle()) wait(ifu.done_event());
  }
  void run() {
    bank0.release(Owner::host);
    bank1.release(Owner::host);
    for (int c = 0; c < 3; ++c) {
      ifu.set_direction(false);
      job(c, {bram[static_cast<size_t>(c)].get()});
    }
    m_e.contact_check(0);
    m_e.contact_check(1);
    m_e.force_update(0);
    m_e.force_update(1);
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    mu.start(0, {bram[0].get()});
    while (!mu.idle()) wait(mu.done_event());
    ifu.set_swap(3);  // store column 0, load column 3 into its slot
    job(0, {bram[0].get(), bram[0].get()});
    elapsed = sc_core::sc_time_stamp() - t0;
    if_busy = ifu.busy_time();
  }
  tlm_utils::simple_initiator_socket<SwapBench> i_host0{"i_host0"}, i_host1{"i_host1"};
  sc::SramBank bank0, bank1;
  sc::WriteBackUnit wb;
  sc::MovementUpdateUnit mu;
  sc::InterfaceUnit ifu;
  std::vector<std::unique_ptr<sc::BlockRam>> bram;
  hw::ColumnEngine& m_e;
  sc_core::sc_time elapsed, if_busy;
};

int sc_main(int argc, char* argv[]) {
  // "swap-two-banks" / "swap-one-bank": the paper schedule's swap; else the store alone.
  const std::string mode = argc > 1 ? argv[1] : "store";
  demvp::test::check(demvp::test::default_record_bytes() == 34,
                     "the default SRAM record is the paper's 17 16-bit items", __FILE__, __LINE__);
  if (mode != "store") {
    Config cfg = demvp::test::one_column_config();
    const int M = 125;
    cfg.fpga.col_target = M;
    const Assembly a = demvp::test::columns(4, M, 0.45);
    hw::ColumnEngine e(cfg, a);
    demvp::test::check(e.columns() == 4 && e.population(0) == M && e.population(3) == M,
                       "four columns of M particles", __FILE__, __LINE__);
    const bool two_banks = mode == "swap-two-banks";
    SwapBench b("bench", cfg, e, two_banks ? 3 : -1);
    sc_core::sc_start();
    const double mu_s = 6.0 * M / cfg.fpga.slow_clock_hz;
    const double if_s = (two_banks ? 17.0 * M / 2 : 17.0 * M) / cfg.fpga.fast_clock_hz;
    const double got = b.elapsed.to_seconds();
    std::printf("%s: expected %.3f us (Eq. 8%s); simulated movement + swap: %.3f us (interface busy %.3f us)\n",
                mode.c_str(), (mu_s + if_s) * 1e6, two_banks ? "" : " with the interface term doubled",
                got * 1e6, b.if_busy.to_seconds() * 1e6);
    demvp::test::check(got >= mu_s + if_s, "never faster than expected", __FILE__, __LINE__);
    demvp::test::check(got <= (mu_s + if_s) * 1.03, "within 3 % of expected", __FILE__, __LINE__,
                       std::to_string(got / (mu_s + if_s)));
    // The swap alone: one 32-bit word per fast cycle on each bank, ceil(34 M / 4) words a column
    // (17M/2 rounded up): that once on two banks, twice on one. The first three columns' loads
    // came before it, one column's words each.
    const double words = static_cast<double>((static_cast<uint64_t>(M) * demvp::test::default_record_bytes() + 3) / 4);
    const double f = cfg.fpga.fast_clock_hz;
    const double swap = b.if_busy.to_seconds() - 3 * words / f;
    demvp::test::check(std::abs(swap - (two_banks ? words : 2 * words) / f) < 1e-10, "the swap's interface time",
                       __FILE__, __LINE__, std::to_string(swap * 1e6) + " us");
    return demvp::test::finish(("eq8_timing " + mode).c_str());
  }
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
