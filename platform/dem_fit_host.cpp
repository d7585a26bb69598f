// dem_fit_host: fits the host cost model's one scale to the paper's one software figure
// (3120 s for 100,000 particles and 1000 steps on the 1 GHz Pentium III, section 5) by running
// the float reference on the benchmark configuration and counting its work.
// Usage: dem_fit_host [--config configs/benchmark.ini] [--set k=v ...]
#include <cstdio>
#include <iostream>

#include <boost/program_options.hpp>

#include "host/cost_model.hpp"
#include "reference/reference.hpp"

namespace po = boost::program_options;
using namespace demvp;

int main(int argc, char** argv) {
  std::string config;
  std::vector<std::string> sets;
  po::options_description desc("dem_fit_host");
  desc.add_options()("config", po::value(&config), "benchmark configuration")(
      "set", po::value(&sets)->composing(), "override section.key=value");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
    Config cfg = config.empty() ? Config{} : load_config_file(config);
    for (const auto& s : sets) apply_override(cfg, s);
    cfg.scenario.particles = kCalibrationParticles;
    cfg.run.steps = kCalibrationSteps;
    validate(cfg);
    const Assembly a = generate(cfg);
    ReferenceSim ref(cfg, a);
    ref.run(cfg.run.steps);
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
  } catch (const std::exception& e) {
    std::cerr << "dem_fit_host: " << e.what() << "\n";
    return 2;
  }
}
