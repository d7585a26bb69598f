// dem_functional: the untimed functional engine alone (no SystemC), for the equivalence tests
// and as the yardstick of the platform's overhead.
// Usage: dem_functional [--config FILE] [--set k=v ...] [--state-out FILE]
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <cstdio>
#include <iostream>

#include <boost/program_options.hpp>

#include "cli/front_end.hpp"
#include "engine/column_engine.hpp"
#include "io/numbers.hpp"
#include "io/output_set.hpp"
#include "outputs/state_dump.hpp"

namespace po = boost::program_options;
using namespace demvp;

int main(int argc, char** argv) {
  io::ignore_sigpipe();
  cli::ConfigOptions config;
  std::string state_out;
  bool force = false;
  const cli::Program program{
      "dem_functional", "[--config FILE] [--set SECTION.KEY=VALUE]... [--state-out FILE]",
      "Runs the untimed 16-bit column engine alone (no SystemC, no timing) and prints the particles\n"
      "and steps it ran and the wall time.",
      {"dem_functional --config configs/small.ini --set run.steps=3",
       "dem_functional --config configs/small.ini --state-out final.txt"},
      {}};
  po::options_description desc("options");
  config.add_to(desc);
  desc.add_options()(
      "state-out", po::value(&state_out), "write the final particle state (text) to this file")(
      "force", po::bool_switch(&force), "replace an existing read-only --state-out");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    Config cfg = config.load_checked();
    {  // every path, before the run (software/io/output_set.hpp)
      io::OutputSet out;
      out.force(force);
      out.input("--config", config.file);
      out.file("--state-out", state_out);
      out.check();
    }
    const Assembly a = generate(cfg);
    hw::ColumnEngine e(cfg, a);
    const auto t0 = std::chrono::steady_clock::now();
    cli::catch_stop_signals();
    for (int64_t s = 0; s < cfg.run.steps && !cli::stop_signal(); ++s) e.run(1);
    if (cli::stop_signal()) {  // stopped: nothing written
      std::fprintf(stderr, "dem_functional: stopped by signal %d after %lld of %lld steps; nothing written\n",
                   cli::stop_signal(), static_cast<long long>(e.step()), static_cast<long long>(cfg.run.steps));
      return 128 + cli::stop_signal();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!state_out.empty()) io::write_file_atomic(state_out, dump_state(e));  // the file before the talk
    std::printf("functional engine (%s%s): %lld particles (of %lld at start), %lld steps, %.3f s wall\n",
                cfg.source.c_str(), config.sets.empty() ? "" : (" with " + std::to_string(config.sets.size()) + " --set").c_str(),
                static_cast<long long>(e.particles()), static_cast<long long>(a.particles.size()),
                static_cast<long long>(cfg.run.steps), wall);
    if (!state_out.empty()) std::printf("final state written to %s\n", state_out.c_str());
    return io::stdout_ok() ? 0 : 1;
  });
}
