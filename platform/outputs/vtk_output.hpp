// Particle and contact output for ParaView: legacy-VTK poly data, per
// output step a particles file (positions; velocity, speed, angular velocity, force, column,
// contact count, type and id per particle) and a contacts file (one line between the centres of
// each touching contact, the force chains; normal force, shear force and overlap per line), and
// .pvd collections that list them with their simulated time. From the platform (the engine's
// records and contact slots) and, with --debugger, from the float reference beside it
// (reference_* files). Files are written to FILE.tmp and renamed when complete
// (docs/visualisation.md).
#pragma once

#include <string>
#include <vector>

#include "engine/column_engine.hpp"
#include "reference/reference.hpp"

namespace demvp {

class VtkOutput {
 public:
  // The files a --vtk-dir holds after a run, as the output layer's patterns (`#`: the step's
  // digits; software/io/output_set.hpp), and whether a name is one of them.
  static const std::vector<std::string>& names();
  static bool writes(const std::string& name);
  VtkOutput(std::string dir, int64_t every);
  // Writes the platform's state after `step` steps if step is a multiple of `every`. Throws on
  // I/O errors.
  void maybe_write(const hw::EngineView& e, int64_t step);
  bool due(int64_t step) const { return step % m_every == 0; }
  // The same for the float reference (stepped to `step` by the caller).
  void maybe_write_reference(const ReferenceSim& ref, int64_t step);
  // Writes the .pvd collections. Throws on I/O errors.
  void finish();
  size_t files() const { return m_particles.size(); }

  // One line of a contacts file: the two discs (indices into the step's particles file), the
  // normal force (N, >= 0), the shear spring force (N, signed) and the overlap (m).
  struct Line {
    uint32_t a, b;
    double normal_force, shear_force, overlap;
  };

 private:
  using Collection = std::vector<std::pair<double, std::string>>;  // (time, file name)
  void write(const std::string& name, const std::string& text, double time, Collection& c);
  std::string m_dir;
  int64_t m_every;
  Collection m_particles, m_contacts, m_ref_particles, m_ref_contacts;
};

}  // namespace demvp
