// Placeholder until the generators land.
#include "scenario/scenario.hpp"
namespace demvp {
Assembly generate(const Config&) { return {}; }
double expected_column_population(const Config&, double) { return 0; }
}  // namespace demvp
