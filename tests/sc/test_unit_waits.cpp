// The waits of an FPGA unit, which is a method that cannot block: started while both ports of
// its block RAM are taken, it waits until one is freed; started while the host holds its SRAM
// bank, the interface unit waits for the grant; finished before its write-back job, a unit waits
// for the write back. Each wait delays the unit by exactly the time the resource was held, is
// booked as a stall of the right cause, and is counted by the resource. The control unit's rules
// never let three units share a block RAM, so only this test makes a unit wait for a port.
#include "column_path.hpp"

using namespace demvp;
using namespace demvp::sc;
using sc_core::SC_NS;
using sc_core::SC_US;
using sc_core::sc_time;

namespace {
sc_time stall(const FpgaUnit& u, const char* cause) {
  const auto& m = u.stalls().by_cause;
  const auto it = m.find(cause);
  return it == m.end() ? sc_core::SC_ZERO_TIME : it->second;
}
}  // namespace

struct Bench : sc_core::sc_module, demvp::test::ColumnPath {
  SC_HAS_PROCESS(Bench);
  Bench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e)
      : sc_core::sc_module(n), ColumnPath(cfg, e), cfg(cfg), engine(e) {
    SC_THREAD(run);
  }
  void wait_idle(ColumnUnit& u) {
    while (!u.idle()) wait(u.done_event());
  }
  void run() {
    const int M = engine.population(0);
    const sc_time mu_service = sc_time((6.0 * M + cfg.fpga.mu_pipeline_depth) / cfg.fpga.slow_clock_hz, sc_core::SC_SEC);

    // 1. Load the column; the bank is free, so the interface unit takes it at once.
    bank.release(Owner::host);
    ifu.set_direction(false);
    ifu.start(0, {&bram});
    wait_idle(ifu);
    SC_CHECK_EQ(stall(ifu, "sram_bank"), sc_core::SC_ZERO_TIME);
    engine.contact_check(0);
    engine.force_update(0);

    // 2. Both ports taken for 100 ns: the movement update unit starts 100 ns late.
    bram.acquire();
    bram.acquire();
    const sc_time t0 = sc_core::sc_time_stamp();
    mu.start(0, {&bram});
    SC_CHECK(!mu.idle());
    wait(sc_time(100, SC_NS));
    bram.release();
    wait_idle(mu);
    bram.release();
    SC_CHECK_EQ(stall(mu, "bram_port"), sc_time(100, SC_NS));
    SC_CHECK_EQ(bram.port_wait(), sc_time(100, SC_NS));
    SC_CHECK_EQ(bram.conflicts(), 1u);
    SC_CHECK_EQ(mu.busy_time(), mu_service);
    SC_CHECK_EQ(sc_core::sc_time_stamp() - t0, sc_time(100, SC_NS) + mu_service);
    SC_CHECK_EQ(bram.ports_in_use(), 0);

    // 3. The host holds the bank for 2 us: the store waits for the grant.
    ifu.release_banks();
    bank.request(Owner::host);
    const sc_time t1 = sc_core::sc_time_stamp();
    ifu.set_direction(true);
    ifu.start(0, {&bram});
    wait(sc_time(2, SC_US));
    SC_CHECK(!ifu.idle());
    bank.release(Owner::host);
    SC_CHECK(bank.owner() == Owner::fpga);  // granted in the release, to the waiting FPGA side
    wait_idle(ifu);
    SC_CHECK_EQ(stall(ifu, "sram_bank"), sc_time(2, SC_US));
    SC_CHECK_EQ(bank.stats(Owner::fpga).wait_time, sc_time(2, SC_US));
    const sc_time store = ifu.cycles(std::ceil(M * demvp::test::default_record_bytes() / 4.0));
    SC_CHECK_EQ(sc_core::sc_time_stamp() - t1, sc_time(2, SC_US) + store);

    // 4. The write back is busy with 10,000 entries (333 us) when the movement update unit
    //    posts its column: the unit ends its own work after mu_service and waits for its job,
    //    which is written after the long one.
    engine.load(0);
    engine.contact_check(0);
    engine.force_update(0);
    const sc_time t2 = sc_core::sc_time_stamp();
    wb.post(10000, -1);
    mu.start(0, {&bram});
    wait_idle(mu);
    const sc_time written = wb.cycles(10000.0) + wb.cycles(static_cast<double>(M));
    SC_CHECK_EQ(sc_core::sc_time_stamp() - t2, written);
    SC_CHECK_EQ(stall(mu, "write_back"), written - mu_service);
    SC_CHECK(wb.done(2) && wb.done(3));
    done = true;
  }
  const Config& cfg;
  hw::ColumnEngine& engine;
  bool done = false;
};

int sc_main(int, char*[]) {
  Config cfg = demvp::test::one_column_config();
  const int M = 100;
  const Assembly a = demvp::test::one_column(M, 0.55);
  hw::ColumnEngine e(cfg, a);
  SC_CHECK(e.columns() == 1 && e.population(0) == M);
  Bench b("bench", cfg, e);
  sc_core::sc_start();
  SC_CHECK(b.done);
  return demvp::test::finish("unit_waits");
}
