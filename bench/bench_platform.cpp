// The platform against the untimed functional engine, in one process and interleaved step by
// step (docs/performance.md). The platform (SystemC, the whole board and
// host) runs the configuration; at each of its step boundaries the functional engine, on its own
// copy of the same assembly, runs one step. Each side's time is read around its own work, with
// the wall clock and the process CPU clock, so both see the same machine at the same moment:
// on a shared machine whose speed changes by 20 % from minute to minute, the ratio of two
// separate runs says little, this one does.
//
// Usage: bench_platform [--config FILE] [--set section.key=value]... [--no-bytes]
//   e.g. bench_platform --config configs/benchmark.ini --set scenario.particles=200000
// --no-bytes: the interface unit moves no bytes between the SRAM and the engine (InterfaceUnit::
// set_moves_bytes), the engine keeping its columns: the same timing and physics without the data
// path's work, to measure what that work costs (docs/performance.md). Not a way to run the platform.
//
// Prints, per side, the time of steps 2..N (the steady state; step 1 of the platform also holds
// the host's download) and of the whole run (the platform: elaboration, download, all steps,
// read-back; the functional engine: its construction and all steps), the two ratios, and the
// SystemC kernel's delta cycles (a measure of the scheduling work), and whether the board's SRAM
// holds the final state in the record's bytes (it does unless --no-bytes). Exits 1
// if the final particle states differ in any bit (the platform's physics must be the engine's).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "cli/front_end.hpp"
#include "io/numbers.hpp"
#include "config/config.hpp"
#include "engine/column_engine.hpp"
#include "scenario/scenario.hpp"
#include "outputs/state_dump.hpp"
#include "top/top.hpp"

namespace {

struct Clock {
  double wall = 0, cpu = 0;
  static Clock now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    Clock c;
    c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    c.cpu = static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    return c;
  }
  Clock operator-(const Clock& o) const { return {wall - o.wall, cpu - o.cpu}; }
  Clock& operator+=(const Clock& o) {
    wall += o.wall;
    cpu += o.cpu;
    return *this;
  }
};

}  // namespace

// The program's own main: without it the SystemC library's main prints the kernel's banner first.
int main(int argc, char* argv[]) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}

int sc_main(int argc, char* argv[]) {
  using namespace demvp;
  namespace po = boost::program_options;
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  std::string config;
  std::vector<std::string> sets;
  bool no_bytes = false;
  const cli::Program program{
      "bench_platform", "[--config FILE] [--set SECTION.KEY=VALUE]... [--no-bytes]",
      "Benchmark: the platform against the untimed functional engine, in one process, interleaved\n"
      "step by step; the time of each side, their ratio, the SystemC delta cycles, and whether the\n"
      "final states are bit-identical (exit 1 if not; docs/performance.md).",
      {"bench_platform --config configs/benchmark.ini --set scenario.particles=200000",
       "bench_platform --config configs/small.ini --set run.steps=3 --no-bytes"},
      {{1, "the final states differ, or a run-time failure"}}};
  po::options_description desc("options");
  desc.add_options()
      ("config", po::value(&config), "initialisation file (INI); defaults if omitted")
      ("set", po::value(&sets)->composing(), "override section.key=value (repeatable)")
      ("no-bytes", po::bool_switch(&no_bytes),
       "the interface unit moves no bytes between the SRAM and the engine (what the data path costs)");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    const bool bytes = !no_bytes;
    Config cfg = config.empty() ? Config{} : load_config_file(config);
    for (const auto& s : sets) apply_override(cfg, s);
    validate(cfg);
    if (cfg.platform.boards != 1)
      throw cli::UsageError("bench_platform compares one board (platform.boards = 1) with the engine");
    const Assembly a = generate(cfg);

    const Clock f0 = Clock::now();
    hw::ColumnEngine functional(cfg, a);
    Clock f_build = Clock::now() - f0, f_steps, f_first, p_steps;

    const Clock p0 = Clock::now();
    PlatformTop top("top", cfg, a, false);
    for (int b = 0; b < top.boards(); ++b) {
      top.board(b).interface_unit().set_moves_bytes(bytes);
      top.board(b).keep_columns_in_sram(bytes);
    }
    Clock last_exit = p0;
    int64_t hooks = 0;
    top.set_boundary_hook([&](int64_t, bool) {
      const Clock enter = Clock::now();
      if (hooks > 0) p_steps += enter - last_exit;  // the platform's step since the last hook
      functional.run_step();
      const Clock exit = Clock::now();
      (hooks == 0 ? f_first : f_steps) += exit - enter;
      ++hooks;
      last_exit = Clock::now();
    });
    sc_core::sc_start();
    const Clock p_all = Clock::now() - p0 - f_first - f_steps;
    const Clock f_all{f_build.wall + f_first.wall + f_steps.wall, f_build.cpu + f_first.cpu + f_steps.cpu};
    if (hooks != cfg.run.steps)
      throw std::runtime_error("the platform ran " + std::to_string(hooks) + " of " +
                               std::to_string(cfg.run.steps) + " steps");

    std::printf("bench_platform: %lld particles, %lld steps, %d columns, one process, interleaved by step%s\n",
                static_cast<long long>(functional.particles()), static_cast<long long>(cfg.run.steps),
                functional.columns(), bytes ? "" : " (--no-bytes: the interface unit moved no bytes)");
    std::printf("steps 2..%lld    functional %8.3f s wall %8.3f s cpu | platform %8.3f s wall %8.3f s cpu | ratio %.3f wall %.3f cpu\n",
                static_cast<long long>(cfg.run.steps), f_steps.wall, f_steps.cpu, p_steps.wall, p_steps.cpu,
                p_steps.wall / f_steps.wall, p_steps.cpu / f_steps.cpu);
    std::printf("whole run      functional %8.3f s wall %8.3f s cpu | platform %8.3f s wall %8.3f s cpu | ratio %.3f wall %.3f cpu\n",
                f_all.wall, f_all.cpu, p_all.wall, p_all.cpu, p_all.wall / f_all.wall, p_all.cpu / f_all.cpu);
    std::printf("SystemC delta cycles: %llu\n", static_cast<unsigned long long>(sc_core::sc_delta_count()));
    const bool same = dump_state(top.engine()) == dump_state(functional);
    std::printf("final states: %s\n", same ? "bit-identical" : "DIFFERENT");
    // Whether the board's SRAM holds the final state (every column's records in the record's
    // bytes at its area): it does when the interface unit moved the bytes, not with --no-bytes.
    sc::Board& board = top.board(0);
    const hw::SramRecord& layout = board.record();
    bool in_sram = true;
    std::vector<uint8_t> want, got;
    for (int k = 0; k < top.engine().columns() && in_sram; ++k) {
      const std::vector<hw::Record>& p = top.engine().column(k);
      want.assign(p.size() * layout.bytes() + 8, 0);
      layout.pack_column(p.data(), p.size(), want.data());
      want.resize(p.size() * layout.bytes());
      got.assign(want.size(), 0);
      const auto [bank, offset] = board.column_location(k);
      in_sram = board.bank(bank).dbg_read(offset, got.data(), got.size()) && got == want;
    }
    std::printf("SRAM holds the final state: %s\n", in_sram ? "yes" : "no");
    return same ? 0 : 1;
  });
}
