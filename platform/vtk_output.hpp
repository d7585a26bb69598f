// Particle output for ParaView (issue 6, section 4): legacy-VTK poly data, one file per output
// step (positions; velocity, angular velocity, force, column, contact count and type per
// particle), and a .pvd collection that lists them with their simulated time. Files are written
// to FILE.tmp and renamed when complete.
#pragma once

#include <string>
#include <vector>

#include "engine/column_engine.hpp"

namespace demvp {

class VtkOutput {
 public:
  VtkOutput(std::string dir, int64_t every);
  // Writes the state after `step` steps if step is a multiple of `every`. Throws on I/O errors.
  void maybe_write(const hw::ColumnEngine& e, int64_t step);
  // Writes the .pvd collection. Throws on I/O errors.
  void finish();
  size_t files() const { return m_entries.size(); }

 private:
  std::string m_dir;
  int64_t m_every;
  std::vector<std::pair<double, std::string>> m_entries;  // (time, file name)
};

}  // namespace demvp
