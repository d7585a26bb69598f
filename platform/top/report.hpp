// The run's report: the same figures as JSON (--report) and as the printed summary.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "io/output_set.hpp"
#include "outputs/json.hpp"
#include "reference/reference.hpp"
#include "top/top.hpp"

namespace demvp {

// Kinetic, rotational and gravitational energy of the engine's state (SI, J; the gravity
// potential from the domain's floor; contact springs left out).
struct MechanicalEnergy {
  double kinetic = 0, rotational = 0, potential_gravity = 0;
  double total() const { return kinetic + rotational + potential_gravity; }
};
MechanicalEnergy mechanical_energy(const hw::EngineView& e);

struct RunInfo {
  std::string config_text;        // print_config of the effective configuration
  std::vector<std::string> warnings;
  bool software_run = false;
  double software_time_s = 0;     // host cost model on the float reference's work
  ReferenceCounts software_counts;
  double wall_time_s = 0;
  bool complete = true;
  bool software_on_host = false;  // the host ran the float reference instead of the boards
  MechanicalEnergy energy_at_start;  // the engine's state before the first step
  // Particles whose float-reference state (position, velocity, spin) is not finite at the end;
  // -1 when the reference did not run.
  int64_t reference_nonfinite = -1;
  Json run;  // the report's "run" object (program, version, commit, command line, date, host, threads)
};

// Failures that change the physics (docs/robustness.md): lost particles, true contacts refused
// for want of a slot, saturations, reference aliases, domain exits, position clamps, steps with
// overlaps but no contacts found, a non-finite float reference, energy gained by a damped closed
// system. One phrase each ("3 lost particles"), empty when there are none. Candidates refused
// beyond the slots that do not touch change nothing and are not among them. --strict fails on
// exactly these; the summary prints each as a warning.
std::vector<std::string> physics_failures(const Json& report);

Json make_report(PlatformTop& top, const RunInfo& info);
std::string summary_text(const Json& report);
// The atomic writes of the output layer (software/io/output_set.hpp).
using io::finish_atomic;
using io::open_tmp_for_writing;
using io::write_file_atomic;

}  // namespace demvp
