// The host CPU's cost model for the software reference (paper section 5): the time the 1 GHz
// Pentium III would take for the work the float reference did, counted in the arithmetic
// operations of the paper's Tables 1-3 and weighted by cycles per operation, times one scale
// fitted to the paper's single software figure and nothing else (docs/host-cost-model.md):
// 3120 s for 100,000 particles and 1000 steps.
#pragma once

#include "config/config.hpp"
#include "reference/reference.hpp"

namespace demvp {

struct OpMix {
  double adds = 0, muls = 0, divs = 0, sqrts = 0;
};
// Per unit of work (Tables 1, 2, 3); a rebox is charged as one cell-index computation.
constexpr OpMix kPairCheckOps{5, 2, 0, 1};     // Table 1
constexpr OpMix kContactOps{20, 18, 2, 1};     // Table 2
constexpr OpMix kUpdateOps{8, 12, 3, 0};       // Table 3
constexpr OpMix kReboxOps{2, 2, 0, 0};
constexpr OpMix kWallOps{3, 2, 0, 0};

// The paper's software calibration point (paper section 5.1).
constexpr double kCalibrationSeconds = 3120.0;
constexpr int64_t kCalibrationParticles = 100000;
constexpr int64_t kCalibrationSteps = 1000;
// host.software_scale = fit uses this value: the scale that makes the model give 3120 s on
// configs/benchmark.ini at 100,000 particles x 1000 steps. Reproduce with
// `build/release/platform/dem_fit_host --config configs/benchmark.ini`; a test re-derives it.
constexpr double kFittedScale = 161.944106;  // dem_fit_host on configs/benchmark.ini

class HostCostModel {
 public:
  explicit HostCostModel(const HostConfig& h);
  // Cycles of unscaled model for the given work.
  double raw_cycles(const ReferenceCounts& c) const;
  double seconds(const ReferenceCounts& c) const;
  double scale() const { return m_scale; }
  // The scale that makes `counts` cost `seconds` on this host.
  double fit(const ReferenceCounts& counts, double seconds) const;

 private:
  HostConfig m_h;
  double m_scale;
};

}  // namespace demvp
