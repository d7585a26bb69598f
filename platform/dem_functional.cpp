// dem_functional: the untimed functional engine alone (no SystemC), for the equivalence tests
// and as the yardstick of the platform's overhead.
// Usage: dem_functional [--config FILE] [--set k=v ...] [--state-out FILE]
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
  po::options_description desc(
      "dem_functional: the untimed 16-bit column engine alone (no SystemC, no timing); prints the\n"
      "particles and steps it ran and the wall time");
  desc.add_options()("help,h", "this help")(
      "config", po::value(&config), "initialisation file (INI); defaults if omitted")(
      "set", po::value(&sets)->composing(), "override section.key=value (repeatable)")(
      "state-out", po::value(&state_out), "write the final particle state (text) to this file");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, desc), vm);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return 0;
    }
    po::notify(vm);
    Config cfg = config.empty() ? Config{} : load_config_file(config);
    for (const auto& s : sets) apply_override(cfg, s);
    validate(cfg);
    const Assembly a = generate(cfg);
    hw::ColumnEngine e(cfg, a);
    const auto t0 = std::chrono::steady_clock::now();
    e.run(cfg.run.steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("functional engine (%s%s): %lld particles (of %lld at start), %lld steps, %.3f s wall\n",
                cfg.source.c_str(), sets.empty() ? "" : (" with " + std::to_string(sets.size()) + " --set").c_str(),
                static_cast<long long>(e.particles()), static_cast<long long>(a.particles.size()),
                static_cast<long long>(cfg.run.steps), wall);
    if (!state_out.empty()) {
      std::ofstream f(state_out);
      f << dump_state(e);
      f.close();
      if (!f) throw std::runtime_error("cannot write '" + state_out + "'");
      std::printf("final state written to %s\n", state_out.c_str());
    }
    return 0;
  } catch (const po::error& e) {
    std::cerr << "dem_functional: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << "dem_functional: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dem_functional: error: " << e.what() << "\n";
    return 1;
  }
}
