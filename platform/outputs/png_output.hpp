// Pictures of the assembly without a viewer (--png-every N --png-dir DIR):
// one PNG per output step, discs filled and coloured by speed on a fixed scale (legend in the
// image), column boundaries as vertical lines (board boundaries wider), the walls as the
// domain's frame. With the debugger, the float reference is drawn beside the hardware at the
// same step. Files step_NNNNNNNN.png, written to FILE.tmp and renamed (docs/traces.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/physics.hpp"
#include "engine/column_engine.hpp"

namespace demvp {

// One panel: a state in SI units and the column boundaries to draw over it (m).
struct PngPanel {
  std::string title;
  const Snapshot* state = nullptr;
  std::vector<double> boundaries_m, board_boundaries_m;
};

struct PngStyle {
  int size_px = 1024;      // the domain's longer side, in pixels
  double speed_max = 1.0;  // m/s at the top of the colour scale
};

// The image of `panels` side by side (same domain and scale), with header and legend.
std::string render_png(const std::vector<PngPanel>& panels, const Physics& phys,
                       const PngStyle& style, const std::string& header);

// The top of the colour scale when none is given: the fastest disc of the initial state, or
// the free-fall speed over the domain's height if all are at rest, or 1 m/s.
double default_speed_max(const Snapshot& initial, const Physics& phys);

class PngOutput {
 public:
  // The files a --png-dir holds after a run, as the output layer's patterns (`#`: the step's
  // digits; software/io/output_set.hpp), and whether a name is one of them.
  static const std::vector<std::string>& names();
  static bool writes(const std::string& name);
  PngOutput(std::string dir, int64_t every, PngStyle style);
  // Writes the image after `step` steps if step is a multiple of `every`; with `reference`,
  // its state is drawn on the right. Throws on I/O errors.
  void maybe_write(const hw::EngineView& e, int64_t step, const Snapshot* reference = nullptr);
  bool due(int64_t step) const { return step % m_every == 0; }
  size_t files() const { return m_files; }
  const PngStyle& style() const { return m_style; }

 private:
  std::string m_dir;
  int64_t m_every;
  PngStyle m_style;
  size_t m_files = 0;
};

}  // namespace demvp
