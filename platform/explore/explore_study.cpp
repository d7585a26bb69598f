#include "explore/explore_study.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace demvp::explore {

int balanced_ccus(const std::vector<double>& cc, double mi) {
  for (size_t n = 0; n < cc.size(); ++n)
    if (cc[n] <= mi) return static_cast<int>(n + 1);
  return 0;
}

int knee_ccus(const std::vector<double>& t, double tol) {
  for (size_t n = 0; n < t.size(); ++n) {
    bool flat = true;
    for (size_t m = n + 1; m < t.size(); ++m)
      if (t[m] < (1.0 - tol) * t[n]) flat = false;
    if (flat) return static_cast<int>(n + 1);
  }
  return 0;
}

double eq8_seconds(double m, double slow_hz, double fast_hz) { return 6 * m / slow_hz + (17 * m / 2) / fast_hz; }

std::string fig9_csv(const std::vector<Fig9Row>& rows) {
  std::ostringstream o;
  const size_t n = rows.empty() ? 0 : rows[0].cc_s.size();
  o << "M,population,mi_s,eq8_s";
  for (size_t i = 0; i < n; ++i) o << ",cc" << i + 1 << "_s";
  o << ",balanced";
  const bool both = !rows.empty() && rows[0].cc_ordered_s.size() == n && rows[0].cc_unordered_s.size() == n;
  if (both) {
    for (size_t i = 0; i < n; ++i) o << ",ordered_cc" << i + 1 << "_s";
    for (size_t i = 0; i < n; ++i) o << ",unordered_cc" << i + 1 << "_s";
  }
  o << "\n";
  char buf[64];
  auto us = [&](double s) {  // seconds, to 0.1 ns (the table's precision)
    std::snprintf(buf, sizeof buf, "%.10g", std::round(s * 1e10) / 1e10);
    return std::string(buf);
  };
  for (const Fig9Row& r : rows) {
    std::snprintf(buf, sizeof buf, "%.2f", r.population);
    o << r.m << "," << buf << "," << us(r.mi_s) << "," << us(eq8_seconds(r.m));
    for (const double c : r.cc_s) o << "," << us(c);
    o << "," << r.balanced;
    if (both) {
      for (const double c : r.cc_ordered_s) o << "," << us(c);
      for (const double c : r.cc_unordered_s) o << "," << us(c);
    }
    o << "\n";
  }
  return o.str();
}

bool read_fig9_csv(const std::string& path, std::vector<Fig9Row>& rows, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = "cannot read '" + path + "'";
    return false;
  }
  std::string line;
  if (!std::getline(f, line)) {
    error = path + ": empty";
    return false;
  }
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) head.push_back(c);
  }
  rows.clear();
  int ln = 1;
  while (std::getline(f, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string c;
    Fig9Row r;
    size_t col = 0;
    while (std::getline(ss, c, ',')) {
      if (col >= head.size()) break;
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end) {
        error = path + ":" + std::to_string(ln) + ": '" + c + "' is not a number";
        return false;
      }
      const std::string& h = head[col++];
      // Times in seconds (NAME_s, what --study ccu writes) or microseconds (NAME_us).
      const bool micro = h.size() > 3 && h.compare(h.size() - 3, 3, "_us") == 0;
      const double t = micro ? v * 1e-6 : v;
      if (h == "M") r.m = static_cast<int>(v);
      else if (h == "population") r.population = v;
      else if (h == "mi_s" || h == "mi_us") r.mi_s = t;
      else if (h.rfind("cc", 0) == 0) r.cc_s.push_back(t);
      else if (h.rfind("ordered_cc", 0) == 0) r.cc_ordered_s.push_back(t);
      else if (h.rfind("unordered_cc", 0) == 0) r.cc_unordered_s.push_back(t);
    }
    if (r.cc_s.empty()) {
      error = path + ":" + std::to_string(ln) + ": no ccN_s (or ccN_us) columns";
      return false;
    }
    r.balanced = balanced_ccus(r.cc_s, r.mi_s);
    rows.push_back(r);
  }
  return true;
}

}  // namespace demvp::explore
