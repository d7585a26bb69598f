// dem_functional: the untimed functional engine alone (no SystemC), for the equivalence tests
// and as the yardstick of the platform's overhead.
// Usage: dem_functional --config FILE [--set k=v ...] [--state-out FILE]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <boost/program_options.hpp>

#include "engine/column_engine.hpp"
#include "state_dump.hpp"

namespace po = boost::program_options;
using namespace demvp;

int main(int argc, char** argv) {
  std::string config, state_out;
  std::vector<std::string> sets;
  po::options_description desc("dem_functional");
  desc.add_options()("config", po::value(&config), "initialisation file")(
      "set", po::value(&sets)->composing(), "override section.key=value")(
      "state-out", po::value(&state_out), "write the final state here");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
    Config cfg = config.empty() ? Config{} : load_config_file(config);
    for (const auto& s : sets) apply_override(cfg, s);
    validate(cfg);
    const Assembly a = generate(cfg);
    hw::ColumnEngine e(cfg, a);
    const auto t0 = std::chrono::steady_clock::now();
    e.run(cfg.run.steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("functional engine: %lld particles, %lld steps, %.3f s wall\n",
                static_cast<long long>(e.particles()), static_cast<long long>(cfg.run.steps), wall);
    if (!state_out.empty()) {
      std::ofstream f(state_out);
      f << dump_state(e);
      if (!f) throw std::runtime_error("cannot write '" + state_out + "'");
    }
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "dem_functional: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dem_functional: error: " << e.what() << "\n";
    return 1;
  }
}
