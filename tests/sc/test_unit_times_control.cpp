// The control unit's column periods, to the picosecond (paper schedule: section 5.2, Fig. 8;
// docs/architecture.md, "The column schedule"). One step over C columns of M discs (two
// vertical lines of touching discs per column, nothing touching across lines or columns), every
// unit's service time computed here from the cycle rules of docs/architecture.md's unit table:
//   contact check: ceil(pairs / n) + fpga.ccu_pipeline_depth fast cycles, pairs = M^2 + S_k S_k+1
//   force update: one slow cycle per listed contact (both sides), at least one per particle,
//                 + fpga.fu_pipeline_depth
//   movement update: fpga.mu_cycles_per_particle M + fpga.mu_pipeline_depth slow cycles
//   interface: ceil(M fpga.record_bytes / 4) fast cycles (or sram.access_ns per word if slower);
//              a swap on two banks the longer of its two streams
// and the schedule from the same section: period q has the contact check on column q-3, the
// force update on q-4, the movement update on q-6 followed by the interface unit's swap (store
// q-6, load q-1); periods 1-5 load column q-1 at their start; C + 5 periods in all. A period
// lasts until its last unit is done, max(t(cc), t(force), t(position) + t(interface)), and the
// next one starts then. The test checks every unit's busy interval, the number of periods ended
// by each unit, the step's end (the done interrupt), the register write that set the step
// count (one fast-clock cycle per register access), and the FSM's books of its units' waits:
// each unit's "period" wait (the rest of every period after its column), each unit's wait for
// its first column, and the interface unit's wait for the movement update before each swap.
// With the argument one-cycle-more the movement update unit is built with one pipeline cycle
// more than the configuration the expected periods are computed from, which moves every period
// from the sixth on: the test must fail (CTest: WILL_FAIL).
#include "fpga_bench.hpp"

#include <algorithm>

using namespace demvp;
using sc_core::SC_SEC;
using sc_core::sc_time;

namespace {
constexpr int C = 8, M = 40, L = M / 2;  // columns, discs per column, discs per vertical line
}

struct Bench : demvp::test::FpgaBench {
  SC_HAS_PROCESS(Bench);
  Bench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e) : FpgaBench(n, cfg, e, 2) {
    SC_THREAD(run);
  }
  void run() {
    t0 = run_steps(1);
    done = true;
  }
  sc_time t0;
  bool done = false;
};

int sc_main(int argc, char* argv[]) {
  const bool mutated = argc > 1 && std::string(argv[1]) == "one-cycle-more";
  Config cfg = demvp::test::one_column_config();
  cfg.fpga.col_target = M;
  cfg.fpga.ccus = 4;
  const Assembly a = demvp::test::columns(C, M, 0.45);  // each line: discs 0.9 apart, touching
  hw::ColumnEngine e(cfg, a);
  SC_CHECK_EQ(e.columns(), C);
  Config unit = cfg;
  if (mutated) unit.fpga.mu_pipeline_depth += 1;
  Bench b("bench", unit, e);
  sc_core::sc_start();
  SC_CHECK(b.done);

  const FpgaConfig& f = cfg.fpga;
  auto fast = [&](double n) { return sc_time(n / f.fast_clock_hz, SC_SEC); };
  auto slow = [&](double n) { return sc_time(n / f.slow_clock_hz, SC_SEC); };
  const uint64_t n = static_cast<uint64_t>(f.ccus);
  // Pairs: M^2 within the column (fpga.cc_pairs = ordered) and, but for the last column, the
  // boundary strips: one line of L discs on each side within 2R of the boundary.
  auto pairs = [&](int k) { return uint64_t{M} * M + (k + 1 < C ? uint64_t{L} * L : 0); };
  auto ccu_time = [&](int k, uint64_t i) {
    const uint64_t share = pairs(k) / n + (i < pairs(k) % n ? 1 : 0);
    return fast(static_cast<double>(share + f.ccu_pipeline_depth));
  };
  auto t_cc = [&](int k) { return ccu_time(k, 0); };
  // Each line of L touching discs lists 2 (L - 1) contacts, both sides; every disc has one.
  const sc_time t_fu = slow(4.0 * (L - 1) + f.fu_pipeline_depth);
  const sc_time t_mu = slow(f.mu_cycles_per_particle * M + f.mu_pipeline_depth);
  const double words = static_cast<double>((uint64_t{M} * sram_record_bytes(cfg) + 3) / 4);
  const sc_time t_if = std::max(fast(words), sc_time(cfg.sram.access_ns, sc_core::SC_NS) * words);

  const std::vector<sc::FpgaUnit*> us = b.units();
  const size_t kFu = n, kMu = n + 1, kIf = n + 2;
  size_t next[16] = {};  // the next busy interval of each unit
  auto expect = [&](size_t u, int column, const sc_time& start, const sc_time& len, int q) {
    const std::vector<demvp::test::Busy>& v = b.busy(u);
    const std::string what = std::string(us[u]->basename()) + " in period " + std::to_string(q);
    if (!demvp::test::check(next[u] < v.size(), (what + ": a job").c_str(), __FILE__, __LINE__)) return;
    const demvp::test::Busy& got = v[next[u]++];
    demvp::test::check(got.column == column && got.start == start && got.end == start + len,
                       (what + ": column, start and end").c_str(), __FILE__, __LINE__,
                       "column " + std::to_string(got.column) + " [" + got.start.to_string() + ", " +
                           got.end.to_string() + "], expected column " + std::to_string(column) + " [" +
                           start.to_string() + ", " + (start + len).to_string() + "]");
  };
  sc_time start = b.t0;
  std::map<std::string, uint64_t> ends;
  // The FSM's books of what its units waited for: a unit that finished its column before the
  // period's end waits "period" for the rest of it (the contact check group: from its slowest
  // unit's end); the interface unit waits for the movement update before its swap.
  std::map<std::string, sc_time> period_wait, if_wait_mu;
  sc_time period_start[C + 6];
  for (int q = 1; q <= C + 5; ++q) {
    period_start[q] = start;
    const int cc = q - 3, fu = q - 4, mu = q - 6;
    sc_time len;
    std::string ender;
    auto ended = [&](const sc_time& t, const char* who) {
      if (t > len) len = t, ender = who;
    };
    if (cc >= 0 && cc < C) {
      for (uint64_t i = 0; i < n; ++i) expect(i, cc, start, ccu_time(cc, i), q);
      ended(t_cc(cc), "contact_check");
    }
    if (fu >= 0 && fu < C) {
      expect(kFu, fu, start, t_fu, q);
      ended(t_fu, "force_update");
    }
    if (mu >= 0 && mu < C) {
      expect(kMu, mu, start, t_mu, q);
      expect(kIf, mu, start + t_mu, t_if, q);  // the swap (or the last stores) after it
      ended(t_mu + t_if, "movement_update+interface");
    } else {
      expect(kIf, q - 1, start, t_if, q);  // a load at the period's start
      ended(t_if, "interface");
    }
    ++ends[ender];
    if (cc >= 0 && cc < C) period_wait["contact_check"] += len - t_cc(cc);
    if (fu >= 0 && fu < C) period_wait["force_update"] += len - t_fu;
    if (mu >= 0 && mu < C) {
      period_wait["movement_update"] += len - t_mu;
      period_wait["interface"] += len - t_mu - t_if;
      if_wait_mu["interface"] += t_mu;
    } else {
      period_wait["interface"] += len - t_if;
    }
    start += len;
  }
  for (size_t u = 0; u < us.size(); ++u)
    demvp::test::check(next[u] == b.busy(u).size(), (std::string(us[u]->basename()) + ": no other job").c_str(),
                       __FILE__, __LINE__, std::to_string(b.busy(u).size()) + " jobs");
  SC_CHECK(ends == b.cu->period_ends());
  SC_CHECK_EQ(b.register_write, fast(1));  // one fast-clock cycle per register access
  SC_CHECK_EQ(ends["movement_update+interface"], uint64_t{C});
  SC_CHECK_EQ(b.cu->done_time(), start);  // the step's end: the last period's last done
  // The FSM's waits: "period" as computed above; before its first column each unit waits for
  // the unit that feeds it (the contact check for the interface unit's first two loads, the
  // force update for the contact check, ...) from the start bit to its first period; the
  // interface unit waits for the movement update before each swap.
  const auto& starve = b.cu->starvation();
  auto waited = [&](const char* unit, const char* cause) {
    const auto it = starve.find(unit);
    if (it == starve.end()) return sc_time(-1, sc_core::SC_SEC);  // not booked at all
    const auto c = it->second.by_cause.find(cause);
    return c == it->second.by_cause.end() ? sc_core::SC_ZERO_TIME : c->second;
  };
  for (const char* u : {"contact_check", "force_update", "movement_update", "interface"})
    demvp::test::check(waited(u, "period") == period_wait[u], (std::string(u) + ": waiting for the period's end").c_str(),
                       __FILE__, __LINE__, waited(u, "period").to_string() + ", expected " + period_wait[u].to_string());
  SC_CHECK_EQ(waited("contact_check", "interface"), period_start[3] - b.t0);
  SC_CHECK_EQ(waited("force_update", "contact_check"), period_start[4] - b.t0);
  SC_CHECK_EQ(waited("movement_update", "force_update"), period_start[6] - b.t0);
  SC_CHECK_EQ(waited("interface", "movement_update"), if_wait_mu["interface"]);
  // Nothing waited for a port, a bank or the write back: the times are the units' own.
  for (sc::FpgaUnit* u : us) SC_CHECK_EQ(u->stalls().total(), sc_core::SC_ZERO_TIME);
  std::printf("%d periods, step %s (from the start bit at %s)\n", C + 5, (start - b.t0).to_string().c_str(),
              b.t0.to_string().c_str());
  return demvp::test::finish("unit_times_control");
}
