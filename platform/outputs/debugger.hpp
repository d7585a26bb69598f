// The paper's debugger (section 4.3.10, dem_platform --debugger): the float reference stepped
// beside the platform, one CSV row of their differences per step (docs/visualisation.md).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "config/config.hpp"
#include "engine/column_engine.hpp"
#include "reference/reference.hpp"
#include "scenario/scenario.hpp"
#include "top/report.hpp"

namespace demvp {

class Debugger {
 public:
  Debugger(const Config& cfg, const Assembly& a, const std::string& csv)
      : m_ref(cfg, a), m_out(open_tmp_for_writing(csv)), m_path(csv) {
    write("step,mean_position_diff_m,max_position_diff_m,mean_velocity_diff_mps,"
          "centroid_diff_m,hw_mean_speed_mps,sw_mean_speed_mps,hw_particles,sw_particles,"
          "hw_kinetic_energy_J,sw_kinetic_energy_J,hw_gyration_radius_m,sw_gyration_radius_m,"
          "hw_centroid_y_m,sw_centroid_y_m,hw_contacts,sw_contacts\n");
  }
  ~Debugger() {
    if (m_out) std::fclose(m_out);
  }
  Debugger(const Debugger&) = delete;
  Debugger& operator=(const Debugger&) = delete;
  bool ok() const { return m_out != nullptr; }
  // Flushes and closes the CSV; false if any write failed (a full disk).
  bool close() {
    if (!m_out) return false;
    const bool good = std::fflush(m_out) == 0 && !std::ferror(m_out) && m_good;
    const bool closed = std::fclose(m_out) == 0;
    m_out = nullptr;
    return good && closed;
  }
  const std::string& path() const { return m_path; }
  // The reference stepped to `steps_done` and one CSV row of the differences to the platform's
  // particles `e` (both ordered by id; particles one side lost drop out).
  void step(int64_t steps_done, const hw::EngineView& e);
  const ReferenceSim& reference() const { return m_ref; }

 private:
  void write(const std::string& text) {
    if (m_out && std::fwrite(text.data(), 1, text.size(), m_out) != text.size()) m_good = false;
  }
  ReferenceSim m_ref;
  std::FILE* m_out;
  bool m_good = true;
  std::string m_path;
};

}  // namespace demvp
