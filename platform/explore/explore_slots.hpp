// The contact-slot study (dem_explore --study slots, docs/results.md "Contact slots"): the
// neighbour slots of section 4.3.2 (fpga.slots) and what happens to a candidate when they are all
// in use (fpga.slot_policy = first: refused; nearest: it displaces the farthest pair), on the
// dense 2,000-disc implosion and the deposit of the word-length study, against the float reference
// (the debugger), with the overflows, the true contacts lost, the FPGA cost from the resource model
// (sc_models/resources/resources.hpp) and the simulated time per step.
#pragma once

#include <string>
#include <vector>

#include "explore/explore_sweep.hpp"

namespace demvp::explore {

struct SlotsSpec {
  std::vector<int> slots{6, 7, 8, 10};           // fpga.slots
  std::vector<std::string> policies{"first", "nearest"};
  std::vector<int> bits{16, 24};                 // fpga.word_bits (formats as word_formats())
  std::vector<std::string> scenarios{"implosion", "deposit"};
  long implosion_particles = 2000, deposit_particles = 500;
  int implosion_steps = 1000, deposit_steps = 800;
  int realisations = 3;  // lattice spacings 1.01..1.0n (implosion), seeds 1..n (deposit)
};

// Runs the study into p.out (points/..., slots.csv, slots.png/svg); returns 0 when every point ran.
int slots_study(Plan p, const SlotsSpec& spec, int jobs, bool progress, bool quiet,
                const std::string& gnuplot_script);

}  // namespace demvp::explore
