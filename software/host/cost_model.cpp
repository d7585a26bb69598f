#include "host/cost_model.hpp"

namespace demvp {

HostCostModel::HostCostModel(const HostConfig& h)
    : m_h(h), m_scale(h.software_scale > 0 ? h.software_scale : kFittedScale) {}

double HostCostModel::raw_cycles(const ReferenceCounts& c) const {
  auto cyc = [&](const OpMix& o) {
    return o.adds * m_h.cycles_add + o.muls * m_h.cycles_mul + o.divs * m_h.cycles_div +
           o.sqrts * m_h.cycles_sqrt;
  };
  return static_cast<double>(c.pair_checks) * cyc(kPairCheckOps) +
         static_cast<double>(c.contacts) * cyc(kContactOps) +
         static_cast<double>(c.wall_contacts) * cyc(kWallOps) +
         static_cast<double>(c.position_updates) * cyc(kUpdateOps) +
         static_cast<double>(c.reboxes) * cyc(kReboxOps);
}

double HostCostModel::seconds(const ReferenceCounts& c) const {
  return m_scale * raw_cycles(c) / m_h.cpu_hz;
}

double HostCostModel::fit(const ReferenceCounts& counts, double seconds) const {
  const double raw = raw_cycles(counts);
  return raw > 0 ? seconds * m_h.cpu_hz / raw : 0;
}

}  // namespace demvp
