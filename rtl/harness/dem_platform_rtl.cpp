// dem_platform_rtl: dem_platform (platform/apps/dem_platform.cpp, compiled here with its main
// renamed dem_platform_main) on the engine whose force and movement updates are the Verilated
// units (rtl/harness/rtl_datapath.cpp, docs/rtl.md). Before the run it checks that the
// configuration (--config FILE and the --set overrides, as dem_platform reads them) has the
// formats and constants the units were Verilated with, and refuses it otherwise; a configuration
// it cannot read is left to dem_platform's own checks and messages.
#include <cstdio>
#include <string>
#include <vector>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "datapath/formats.hpp"
#include "scenario/scenario.hpp"

int dem_platform_main(int argc, char* argv[]);

namespace demvp::hw::rtl_datapath {
void check_constants(const Constants& k);
}

int main(int argc, char* argv[]) {
  using namespace demvp;
  std::string config;
  std::vector<std::string> sets;
  bool restart = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* opt, std::string& out) {
      const std::string o = opt;
      if (a == o && i + 1 < argc) { out = argv[++i]; return true; }
      if (a.rfind(o + "=", 0) == 0) { out = a.substr(o.size() + 1); return true; }
      return false;
    };
    std::string v;
    if (value("--config", v)) config = v;
    else if (value("--set", v)) sets.push_back(v);
    else if (value("--restart", v)) restart = true;
  }
  if (!restart) {  // a restart's configuration is the checkpoint's; the run checks it
    Config cfg;
    bool readable = true;
    try {
      cfg = config.empty() ? Config{} : load_config_file(config);
      for (const std::string& s : sets) apply_override(cfg, s);
      validate(cfg);
    } catch (const std::exception&) {
      readable = false;  // dem_platform reports it
    }
    if (readable) {
      try {
        const Assembly a = generate(cfg);
        hw::rtl_datapath::check_constants(
            hw::make_constants(cfg, resolve_physics(cfg, a.domain.width, a.domain.height)));
      } catch (const ConfigError&) {
        // dem_platform reports it
      } catch (const std::exception& e) {
        std::fprintf(stderr, "dem_platform_rtl: %s\n", e.what());
        return 2;
      }
    }
  }
  return dem_platform_main(argc, argv);
}
