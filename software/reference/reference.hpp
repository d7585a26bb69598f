// The 32-bit float software reference (paper section 5: "an optimised software simulator"):
// Cundall-Strack discs (paper section 2, docs/physics.md), Eigen vector arithmetic, cell-list domain
// decomposition with reboxing. The oracle for bulk behaviour of the hardware datapath.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/physics.hpp"
#include "scenario/scenario.hpp"

namespace demvp {

// Work done, for the host CPU's cost model (software/host) and the reports.
struct ReferenceCounts {
  uint64_t steps = 0;
  uint64_t pair_checks = 0;       // candidate pairs examined with Eq. 1
  uint64_t contacts = 0;          // pairs with overlap > 0 (force evaluations)
  uint64_t wall_contacts = 0;
  uint64_t position_updates = 0;  // particle updates (Table 3)
  uint64_t reboxes = 0;           // particles that changed cell
};

struct Energy {
  double kinetic = 0, rotational = 0, normal_spring = 0, shear_spring = 0, wall_spring = 0;
  double potential_gravity = 0;
  double total() const {
    return kinetic + rotational + normal_spring + shear_spring + wall_spring + potential_gravity;
  }
};

// One touching contact of the current state (for output: force chains), SI.
struct ReferenceContact {
  uint32_t id_a, id_b;  // id_a < id_b
  double normal_force;  // N, >= 0 (spring minus dashpot, never attractive)
  double shear_force;   // N, the shear spring force (signed, Coulomb-limited)
  double overlap;       // m, > 0
};

class ReferenceSim {
 public:
  ReferenceSim(const Config& cfg, const Assembly& assembly);
  // As above with an explicit cell edge in m (raised to at least 2R); <= 0 = the measured
  // default (docs/reference.md). For tests and the cell-size benchmark.
  ReferenceSim(const Config& cfg, const Assembly& assembly, double cell_size);
  ~ReferenceSim();
  ReferenceSim(const ReferenceSim&) = delete;
  ReferenceSim& operator=(const ReferenceSim&) = delete;

  void step();
  void run(int64_t steps);

  int64_t steps_done() const;
  const Physics& physics() const;
  Snapshot snapshot() const;           // ordered by id, SI, velocities at the latest half step
  const ReferenceCounts& counts() const;
  Energy energy() const;
  // The touching contacts at the current positions, with the forces the next step will apply
  // (the same look-ahead pass as energy(); nothing is changed). Ordered by (id_a, id_b).
  std::vector<ReferenceContact> contacts() const;
  double cell_size() const;            // the decomposition's cell edge, m
  int cells_x() const;                 // grid columns (x) and rows (y)
  int cells_y() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace demvp
