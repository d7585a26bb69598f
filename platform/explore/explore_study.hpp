// The contact-check-unit study (the paper's Fig. 9) and the binding / knee search.
// The searches are pure functions of measured tables.
#pragma once

#include <string>
#include <vector>

namespace demvp::explore {

// cc[n-1] = contact-check time of a column with n CCUs, mi = movement + interface time of the
// column: the smallest n with cc <= mi, or 0 when no tabulated count balances.
int balanced_ccus(const std::vector<double>& cc, double mi);

// t[n-1] = time per step with n CCUs: the smallest n past which adding units shortens the step by
// less than tol (relative): t(m) >= (1 - tol) t(n) for every tabulated m > n.
int knee_ccus(const std::vector<double>& t, double tol = 0.01);

struct Fig9Row {
  int m = 0;                // particles per column (target)
  double population = 0;    // measured mean particles per column
  double mi_s = 0;          // movement + interface (store half) per column, measured
  std::vector<double> cc_s; // contact check per column with 1..n CCUs, measured, with the
                            // configured fpga.cc_pairs
  int balanced = 0;
  // The same with fpga.cc_pairs = ordered and = unordered (section 4.3.2), both measured; empty
  // when not run (a table read back from a CSV without them).
  std::vector<double> cc_ordered_s, cc_unordered_s;
};

// Eq. 8: 6M slow cycles + 17M/2 fast cycles.
double eq8_seconds(double m, double slow_hz = 7.5e6, double fast_hz = 30e6);

// fig9.csv (wide: M, population, mi_us, eq8_us, cc1_us..ccN_us, balanced, then
// ordered_cc1_us..ordered_ccN_us and unordered_cc1_us..unordered_ccN_us when measured) and back.
std::string fig9_csv(const std::vector<Fig9Row>& rows);
bool read_fig9_csv(const std::string& path, std::vector<Fig9Row>& rows, std::string& error);

}  // namespace demvp::explore
