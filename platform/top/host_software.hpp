// The software the host runs instead of the boards (dem_platform --software-on-host; section
// 4.2): the 32-bit float reference (software/reference), each step costing the host the time the
// host cost model gives for the work it did (software/host/cost_model.hpp, docs/host-cost-model.md).
#pragma once

#include <memory>

#include "config/config.hpp"
#include "host/cost_model.hpp"
#include "modules/host_cpu.hpp"
#include "reference/reference.hpp"
#include "scenario/scenario.hpp"

namespace demvp {

class ReferenceOnHost final : public sc::HostSoftware {
 public:
  ReferenceOnHost(const Config& cfg, Assembly assembly) : m_cfg(cfg), m_assembly(std::move(assembly)), m_cost(cfg.host) {}
  void start() override { m_reference = std::make_unique<ReferenceSim>(m_cfg, m_assembly); }
  void step() override { m_reference->step(); }
  double seconds() const override { return m_cost.seconds(m_reference->counts()); }
  // The reference's run, once started (null before).
  const ReferenceSim* reference() const { return m_reference.get(); }

 private:
  const Config& m_cfg;
  Assembly m_assembly;
  HostCostModel m_cost;
  std::unique_ptr<ReferenceSim> m_reference;
};

}  // namespace demvp
