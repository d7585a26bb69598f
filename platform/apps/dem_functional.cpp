// dem_functional: the untimed functional engine alone (no SystemC), for the equivalence tests
// and as the yardstick of the platform's overhead.
// Usage: dem_functional [--config FILE] [--set k=v ...] [--state-out FILE]
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <boost/program_options.hpp>

#include "cli/front_end.hpp"
#include "engine/column_engine.hpp"
#include "outputs/state_dump.hpp"

namespace po = boost::program_options;
using namespace demvp;

// --state-out, checked before the run as dem_platform checks its outputs (docs/robustness.md):
// the path and its NAME.tmp must be new names or regular files (never a symlink, FIFO, device or
// directory), in an existing directory.
void check_state_out(const std::string& path) {
  for (const std::string& p : {path, path + ".tmp"}) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      throw ConfigError("--state-out '" + echo_value(path) + "': " + (p == path ? "it" : "its temporary file '" + echo_value(p) + "'") +
                        " is not a regular file (a symbolic link, FIFO, device or directory is never replaced)");
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  struct stat st {};
  if (::stat(dir.empty() ? "." : dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw ConfigError("--state-out '" + echo_value(path) + "': its directory does not exist (create it first: mkdir -p '" +
                      echo_value(dir) + "')");
}

int main(int argc, char** argv) {
  std::string config, state_out;
  std::vector<std::string> sets;
  const cli::Program program{
      "dem_functional", "[--config FILE] [--set SECTION.KEY=VALUE]... [--state-out FILE]",
      "Runs the untimed 16-bit column engine alone (no SystemC, no timing) and prints the particles\n"
      "and steps it ran and the wall time.",
      {"dem_functional --config configs/small.ini --set run.steps=3",
       "dem_functional --config configs/small.ini --state-out final.txt"},
      {}};
  po::options_description desc("options");
  desc.add_options()(
      "config", po::value(&config), "initialisation file (INI); defaults if omitted")(
      "set", po::value(&sets)->composing(), "override section.key=value (repeatable)")(
      "state-out", po::value(&state_out), "write the final particle state (text) to this file");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    Config cfg = config.empty() ? Config{} : load_config_file(config);
    for (const auto& s : sets) apply_override(cfg, s);
    validate(cfg);
    if (!state_out.empty()) check_state_out(state_out);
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
      // Written to NAME.tmp (never through a link, check_state_out) and renamed when complete.
      const std::string tmp = state_out + ".tmp";
      {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << dump_state(e);
        f.close();
        if (!f) {
          std::remove(tmp.c_str());
          throw std::runtime_error("cannot write '" + state_out + "'");
        }
      }
      if (std::rename(tmp.c_str(), state_out.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot write '" + state_out + "': " + std::strerror(errno));
      }
      std::printf("final state written to %s\n", state_out.c_str());
    }
    return 0;
  });
}
