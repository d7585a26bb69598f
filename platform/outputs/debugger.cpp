#include "outputs/debugger.hpp"

#include <algorithm>
#include <cmath>

#include "top/bulk_measures.hpp"

namespace demvp {

void Debugger::step(int64_t steps_done, const hw::EngineView& e) {
  while (m_ref.steps_done() < steps_done) m_ref.step();
  const Snapshot h = e.snapshot(), s = m_ref.snapshot();
  double sum = 0, mx = 0, vsum = 0, hcx = 0, hcy = 0, scx = 0, scy = 0, hs = 0, ss = 0;
  size_t i = 0, j = 0, n = 0;
  const double m = e.physics().mass;
  BulkSums hb, sb;  // platform / reference, over the particles both hold (platform/top/bulk_measures.hpp)
  while (i < h.size() && j < s.size()) {  // both ordered by id; lost particles drop out
    if (h.id[i] < s.id[j]) { ++i; continue; }
    if (s.id[j] < h.id[i]) { ++j; continue; }
    const double d = std::hypot(h.x[i] - s.x[j], h.y[i] - s.y[j]);
    sum += d;
    mx = std::max(mx, d);
    vsum += std::hypot(h.vx[i] - s.vx[j], h.vy[i] - s.vy[j]);
    hcx += h.x[i]; hcy += h.y[i]; scx += s.x[j]; scy += s.y[j];
    hs += std::hypot(h.vx[i], h.vy[i]);
    ss += std::hypot(s.vx[j], s.vy[j]);
    hb.add(m, h.x[i], h.y[i], h.vx[i], h.vy[i]);
    sb.add(m, s.x[j], s.y[j], s.vx[j], s.vy[j]);
    ++n; ++i; ++j;
  }
  const double dn = n ? static_cast<double>(n) : 1.0;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu\n",
                static_cast<long long>(steps_done), sum / dn, mx, vsum / dn,
                std::hypot(hcx / dn - scx / dn, hcy / dn - scy / dn), hs / dn, ss / dn, h.size(),
                s.size(), hb.ke, sb.ke, hb.gyration_radius(), sb.gyration_radius(), hb.centroid_y(),
                sb.centroid_y(), engine_contacts(e), m_ref.contacts().size());
  write(buf);
}

}  // namespace demvp
