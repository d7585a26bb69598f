// Placeholder until the float reference lands.
#include "reference/reference.hpp"
namespace demvp {
struct ReferenceSim::Impl { Physics p{}; ReferenceCounts c; };
ReferenceSim::ReferenceSim(const Config&, const Assembly&) : m_impl(new Impl) {}
ReferenceSim::~ReferenceSim() = default;
void ReferenceSim::step() {}
void ReferenceSim::run(int64_t) {}
int64_t ReferenceSim::steps_done() const { return 0; }
const Physics& ReferenceSim::physics() const { return m_impl->p; }
Snapshot ReferenceSim::snapshot() const { return {}; }
const ReferenceCounts& ReferenceSim::counts() const { return m_impl->c; }
Energy ReferenceSim::energy() const { return {}; }
double ReferenceSim::cell_size() const { return 0; }
}  // namespace demvp
