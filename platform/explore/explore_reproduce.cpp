// The section-5 reproduction: points, table (Tables 5 and 6 layout) and CSV. docs/results.md.
#include "explore/explore_reproduce.hpp"

#include <cstdio>
#include <stdexcept>

#include "io/numbers.hpp"

namespace demvp::explore {

std::vector<long> section5_particles() {
  std::vector<long> v;
  for (long n = 50000; n <= 200000; n += 25000) v.push_back(n);
  return v;
}

std::vector<long> parse_particle_list(const std::string& text) {
  std::vector<long> v;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos || item.size() > 9)
      throw std::invalid_argument("--particles '" + text + "': a comma-separated list of positive integers");
    const long n = std::stol(item);
    if (n <= 0) throw std::invalid_argument("--particles '" + text + "': counts must be positive");
    v.push_back(n);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (v.empty()) throw std::invalid_argument("--particles: empty list");
  return v;
}

std::vector<Point> section5_points(const std::vector<long>& particles) {
  std::vector<Point> pts;
  for (const long n : particles)
    for (const int boards : {1, 2}) {
      Point pt;
      pt.shown = {{"scenario.particles", std::to_string(n)}, {"platform.boards", std::to_string(boards)}};
      pt.sets = pt.shown;
      pt.software = boards == 1;
      pt.id = point_id({{"particles", std::to_string(n)}, {"boards", std::to_string(boards)}});
      pts.push_back(pt);
    }
  return pts;
}

namespace {

long count(const Json& rep, const char* key) { return static_cast<long>(num(rep, key)); }

// 50000 -> "50,000"
std::string grouped(long n) {
  std::string s = std::to_string(n), out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

}  // namespace

std::vector<Section5Row> section5_rows(const std::vector<Point>& points, const std::vector<PointResult>& results) {
  if (points.size() != results.size() || points.size() % 2)
    throw std::runtime_error("section 5: points and results do not pair up");
  std::vector<Section5Row> rows;
  for (size_t i = 0; i < points.size(); i += 2) {
    const Json& a = results[i].report;
    const Json& b = results[i + 1].report;
    if (results[i].status != "ok" || results[i + 1].status != "ok")
      throw std::runtime_error("section 5: point " + points[i].id + " or " + points[i + 1].id + " not ok");
    if (field(a, "software_time_s").is_null())
      throw std::runtime_error("section 5: " + points[i].id + " has no software_time_s");
    Section5Row r;
    r.particles = count(a, "particles_at_start");
    r.columns = count(a, "columns");
    r.software_s = num(a, "software_time_s");
    r.hw1_s = num(a, "simulated_time_s");
    r.compute1_s = num(a, "phases", "compute_s");
    r.speedup1 = r.hw1_s > 0 ? r.software_s / r.hw1_s : 0;
    r.hw2_s = num(b, "simulated_time_s");
    r.compute2_s = num(b, "phases", "compute_s");
    r.speedup2 = r.hw2_s > 0 ? r.hw1_s / r.hw2_s : 0;
    r.binding_unit1 = text(a, "binding_unit");
    r.binding_resource2 = text(b, "binding_resource");
    r.lost1 = count(a, "lost_particles");
    r.overflows1 = count(a, "slot_overflows");
    r.lost2 = count(b, "lost_particles");
    r.overflows2 = count(b, "slot_overflows");
    rows.push_back(r);
  }
  return rows;
}

std::string section5_csv(const std::vector<Section5Row>& rows) {
  std::string s =
      "particles,columns,software_s,hw1_s,compute1_s,speedup1,speedup1_compute,hw2_s,compute2_s,speedup2,"
      "binding_unit1,binding_resource2,lost1,slot_overflows1,lost2,slot_overflows2\n";
  for (const Section5Row& r : rows) {
    s += std::to_string(r.particles) + "," + std::to_string(r.columns) + "," +
         io::format_number(r.software_s, "%.6g") + "," + io::format_number(r.hw1_s, "%.6g") + "," +
         io::format_number(r.compute1_s, "%.6g") + "," + io::format_number(r.speedup1, "%.6g") +
         "," + io::format_number(r.compute1_s > 0 ? r.software_s / r.compute1_s : 0, "%.6g") + "," +
         io::format_number(r.hw2_s, "%.6g") + "," + io::format_number(r.compute2_s, "%.6g") + "," +
         io::format_number(r.speedup2, "%.6g") + "," + r.binding_unit1 + "," + r.binding_resource2 +
         "," + std::to_string(r.lost1) + "," + std::to_string(r.overflows1) + "," +
         std::to_string(r.lost2) + "," + std::to_string(r.overflows2) + "\n";
  }
  return s;
}

std::string section5_markdown(const std::vector<Section5Row>& rows, long steps, const std::string& command) {
  std::string s = "# Section 5 reproduction (Tables 5 and 6 layout)\n\n";
  if (steps != 1000)
    s += "**SHORTENED RUN: " + std::to_string(steps) +
         " steps, not the paper's 1000. Times are for " + std::to_string(steps) + " steps.**\n\n";
  else
    s += "1000 steps, the paper's benchmark (configs/benchmark.ini).\n\n";
  s += "Command: `" + command + "`\n\n";
  s += "| particles | columns | software (s), host cost model | hardware, 1 board (s) | of which compute (s) "
       "| speedup | speedup, compute only | hardware, 2 boards (s) | of which compute (s) | 2-board speedup over 1 "
       "board | lost particles (1 / 2 boards) | slot overflows (1 / 2 boards) |\n";
  s += "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Section5Row& r : rows) {
    s += "| " + grouped(r.particles) + " | " + std::to_string(r.columns) + " | " +
         io::format_number(r.software_s, "%.1f") + " | " + io::format_number(r.hw1_s, "%.3f") +
         " | " + io::format_number(r.compute1_s, "%.3f") + " | " +
         io::format_number(r.speedup1, "%.1f") + " | " +
         io::format_number(r.compute1_s > 0 ? r.software_s / r.compute1_s : 0, "%.1f") + " | " +
         io::format_number(r.hw2_s, "%.3f") + " | " + io::format_number(r.compute2_s, "%.3f") +
         " | " + io::format_number(r.speedup2, "%.3f") + " | " + std::to_string(r.lost1) + " / " +
         std::to_string(r.lost2) + " | " + std::to_string(r.overflows1) + " / " +
         std::to_string(r.overflows2) + " |\n";
  }
  s += "\nHardware time is the report's simulated_time_s (host download + compute + read-back over PCI); "
       "compute is phases.compute_s. Speedup = software / hardware; the 2-board speedup is the 1-board "
       "hardware time over the 2-board hardware time.\n";
  auto summary = [&rows](const char* what, std::string Section5Row::*field) {
    bool same = true;
    for (const Section5Row& r : rows) same &= r.*field == rows[0].*field;
    std::string t = std::string(what) + ": ";
    if (same) return t + rows[0].*field + " at every particle count.\n";
    for (size_t i = 0; i < rows.size(); ++i) t += (i ? ", " : "") + grouped(rows[i].particles) + " " + rows[i].*field;
    return t + ".\n";
  };
  if (!rows.empty()) {
    s += "\n" + summary("Binding unit, 1 board", &Section5Row::binding_unit1);
    s += "\n" + summary("Binding resource, 2 boards", &Section5Row::binding_resource2);
  }
  return s;
}

}  // namespace demvp::explore
