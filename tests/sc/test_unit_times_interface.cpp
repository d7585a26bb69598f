// The interface unit's times, to the picosecond (section 4.3.6; docs/architecture.md's unit table
// and "The column schedule"): a column of M particles is ceil(M fpga.record_bytes / 4) 32-bit
// words, one word per fast-clock cycle or sram.access_ns per word, whichever is slower (here the
// SRAM: 40 ns > 1 / 30 MHz; the control unit's test has the clock bound); a load and a store
// alone that many words, a swap (store one column, load the next into its slot) the longer of
// its two streams on two banks and their sum on one. The stall: the host holds the load's bank
// for 2 us when a swap starts; the swap starts when it is granted and books the 2 us as its
// "sram_bank" stall.
// Five columns of M; banks: columns 0 and 2 in bank 0, 1, 3 and 4 in bank 1.
// With the argument one-cycle-more the unit is built with records one 32-bit word longer than
// the configuration the expected times are computed from: the test must fail (CTest: WILL_FAIL).
#include "column_path.hpp"

using namespace demvp;
using namespace demvp::sc;
using sc_core::SC_NS;
using sc_core::SC_SEC;
using sc_core::sc_time;

namespace {
constexpr int C = 5, M = 30;
}

struct Bench : sc_core::sc_module {
  SC_HAS_PROCESS(Bench);
  Bench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e, int extra_bytes)
      : sc_core::sc_module(n),
        bank0("bank0", cfg.sram),
        bank1("bank1", cfg.sram),
        ifu("interface_unit", cfg.fpga.fast_clock_hz, sram_record_bytes(cfg) + extra_bytes, e, {&bank0, &bank1},
            [](int k) { return std::pair<int, uint64_t>{k == 0 || k == 2 ? 0 : 1, static_cast<uint64_t>(k) * 8192}; }),
        cfg(cfg) {
    for (int i = 0; i < 3; ++i)
      bram.push_back(std::make_unique<sc::BlockRam>(("bram" + std::to_string(i)).c_str(), cfg.fpga.bram_capacity));
    i_host0.bind(bank0.t_host);
    i_host1.bind(bank1.t_host);
    SC_THREAD(run);
  }
  // The job's time from its start to its done.
  sc_time job(int column, const RamSet& r) {
    const sc_time t = sc_core::sc_time_stamp();
    ifu.start(column, r);
    while (!ifu.idle()) wait(ifu.done_event());
    return sc_core::sc_time_stamp() - t;
  }
  void run() {
    const sc_time words_time = sc_time(cfg.sram.access_ns, SC_NS) * static_cast<double>(words());
    const sc_time clock_time(static_cast<double>(words()) / cfg.fpga.fast_clock_hz, SC_SEC);
    SC_CHECK(words_time > clock_time);  // the SRAM is the slower here
    const sc_time column = std::max(words_time, clock_time);
    bank0.release(Owner::host);
    bank1.release(Owner::host);
    for (int c = 0; c < 3; ++c) {  // loads: 0 (bank 0), 1 (bank 1), 2 (bank 0)
      ifu.set_direction(false);
      SC_CHECK_EQ(job(c, {bram[static_cast<size_t>(c)].get()}), column);
    }
    SC_CHECK_EQ(ifu.stalls().total(), sc_core::SC_ZERO_TIME);
    // Swap on two banks, store 0 (bank 0) and load 3 (bank 1), while the host holds bank 1 for 2 us.
    bank1.request(Owner::host);
    SC_CHECK(bank1.owner() == Owner::host);
    sc_core::sc_spawn([this] {
      wait(hold);
      bank1.release(Owner::host);
    });
    ifu.set_swap(3);
    SC_CHECK_EQ(job(0, {bram[0].get(), bram[0].get()}), hold + column);
    SC_CHECK_EQ(ifu.stalls().by_cause["sram_bank"], hold);
    // Swap on one bank: store 1 and load 4, both in bank 1: the two streams one after the other.
    ifu.set_swap(4);
    SC_CHECK_EQ(job(1, {bram[1].get(), bram[1].get()}), 2 * column);
    // A store alone: column 2 (bank 0).
    ifu.set_direction(true);
    SC_CHECK_EQ(job(2, {bram[2].get()}), column);
    SC_CHECK_EQ(ifu.stalls().total(), hold);  // no other wait
    SC_CHECK_EQ(ifu.bytes(), uint64_t{8} * M * static_cast<uint64_t>(sram_record_bytes(cfg)));
    done = true;
  }
  uint64_t words() const { return (uint64_t{M} * static_cast<uint64_t>(sram_record_bytes(cfg)) + 3) / 4; }
  tlm_utils::simple_initiator_socket<Bench> i_host0{"i_host0"}, i_host1{"i_host1"};
  sc::SramBank bank0, bank1;
  sc::InterfaceUnit ifu;
  std::vector<std::unique_ptr<sc::BlockRam>> bram;
  const Config& cfg;
  const sc_time hold{2, sc_core::SC_US};
  bool done = false;
};

int sc_main(int argc, char* argv[]) {
  const bool mutated = argc > 1 && std::string(argv[1]) == "one-cycle-more";
  Config cfg = demvp::test::one_column_config();
  cfg.fpga.col_target = M;
  cfg.sram.access_ns = 40;
  const Assembly a = demvp::test::columns(C, M, 0.55);
  hw::ColumnEngine e(cfg, a);
  SC_CHECK(e.columns() == C && e.population(0) == M && e.population(4) == M);
  Bench b("bench", cfg, e, mutated ? 4 : 0);
  sc_core::sc_start();
  SC_CHECK(b.done);
  return demvp::test::finish("unit_times_interface");
}
