// dem_fit_host: fits the host cost model's one scale to the paper's one software figure
// (3120 s for 100,000 particles and 1000 steps on the 1 GHz Pentium III, section 5) by running
// the float reference on the benchmark configuration and counting its work.
// Usage: dem_fit_host [--config configs/benchmark.ini] [--set k=v ...]
#include <cstdio>
#include <iostream>

#include <boost/program_options.hpp>

#include "cli/front_end.hpp"
#include "host/cost_model.hpp"
#include "io/numbers.hpp"
#include "io/output_set.hpp"
#include "reference/reference.hpp"

namespace po = boost::program_options;
using namespace demvp;

int main(int argc, char** argv) {
  demvp::io::ignore_sigpipe();
  cli::ConfigOptions config;
  const cli::Program program{
      "dem_fit_host", "[--config FILE] [--set SECTION.KEY=VALUE]...",
      "Fits host.software_scale to the paper's software figure (3120 s for 100,000 particles and\n"
      "1000 steps, section 5) by running the float reference and counting its work.",
      {"dem_fit_host --config configs/benchmark.ini"},
      {}};
  po::options_description desc("options");
  config.add_to(desc, "benchmark configuration (defaults if omitted)");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    Config cfg = config.load();
    // The figure is for the benchmark's size: a different size given explicitly is refused, not
    // silently replaced; left unset, it is the benchmark's.
    auto size_key = [&](const char* key, int64_t& v, int64_t want) {
      auto it = cfg.origin.find(key);
      if (it != cfg.origin.end() && v != want)
        throw ConfigError(it->second + ": " + key + " = " + std::to_string(v) +
                          ": the fit is to the paper's 3120 s for 100,000 particles and 1000 steps; allowed: " +
                          std::to_string(want));
      v = want;
    };
    size_key("scenario.particles", cfg.scenario.particles, kCalibrationParticles);
    size_key("run.steps", cfg.run.steps, kCalibrationSteps);
    validate(cfg);
    std::printf("running the float reference on %s%s: %lld particles, %lld steps\n", cfg.source.c_str(),
                config.sets.empty() ? "" : (" with " + std::to_string(config.sets.size()) + " --set").c_str(),
                static_cast<long long>(cfg.scenario.particles), static_cast<long long>(cfg.run.steps));
    std::fflush(stdout);
    const Assembly a = generate(cfg);
    ReferenceSim ref(cfg, a);
    cli::catch_stop_signals();
    for (int64_t s = 0; s < cfg.run.steps && !cli::stop_signal(); ++s) ref.step();
    if (cli::stop_signal()) {  // stopped: no fit from part of the run
      std::fprintf(stderr, "dem_fit_host: stopped by signal %d after %lld of %lld steps; no fit\n",
                   cli::stop_signal(), static_cast<long long>(ref.steps_done()),
                   static_cast<long long>(cfg.run.steps));
      return 128 + cli::stop_signal();
    }
    const HostCostModel model(cfg.host);
    const ReferenceCounts& c = ref.counts();
    std::printf("work: pair_checks %llu contacts %llu wall_contacts %llu updates %llu reboxes %llu\n",
                static_cast<unsigned long long>(c.pair_checks), static_cast<unsigned long long>(c.contacts),
                static_cast<unsigned long long>(c.wall_contacts),
                static_cast<unsigned long long>(c.position_updates), static_cast<unsigned long long>(c.reboxes));
    std::printf("unscaled model: %.6g cycles\n", model.raw_cycles(c));
    std::printf("fitted host.software_scale = %.9g (for %.0f s)\n", model.fit(c, kCalibrationSeconds),
                kCalibrationSeconds);
    return 0;
  });
}
