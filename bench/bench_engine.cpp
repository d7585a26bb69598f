// Benchmark (not a test): ns per particle-step of the untimed 16-bit functional engine on the
// paper's section-5 implosion, one core.
//
// Usage: bench_engine [--particles N] [--steps S] [--config FILE] [--set section.key=value]...
//                     [--hash] [--shuffle-ids] [--repeat N] [--reference]
//   --config    an INI file (software/config); absent: the defaults. The scenario kind is the
//               config's (default implosion); scenario.particles is always --particles.
//   --set       an override applied after the file (as the main program's --set).
//   --hash      also print a 64-bit FNV-1a hash of the final state: every field of every record
//               (records(), by id), each column's population and id order, the boundaries, the
//               step and every statistics counter, saturations and lost particles included. Two
//               builds with the same hash computed the same thing, bit for bit.
//   --shuffle-ids  permute the particle ids (fixed seed), so that neighbours' 16-bit slot
//               references alias (a test of the engine's aliasing rule; ids of the scenarios
//               follow position, so neighbours rarely share their low 16 bits).
//   --repeat N  run the whole case N times (fresh engine each time) and report best and median.
//   --reference after each engine run, run the float reference (software/reference, the paper's
//               "optimised software simulator" of section 5) on the same configuration, assembly
//               and steps in this process, and print the engine / reference ratio of each pair of
//               runs and their median: both sides see the machine at nearly the same moment.
// ns/particle-step is wall time (the figure the goal refers to); the CPU time is printed too.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "cli/front_end.hpp"
#include "io/numbers.hpp"
#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"
#include "reference/reference.hpp"

namespace {

struct Fnv1a {
  uint64_t h = 0xcbf29ce484222325ull;
  void byte(uint8_t b) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  // Every value as a little-endian int64, so that the hash does not depend on field widths.
  void put(int64_t v) {
    const uint64_t u = static_cast<uint64_t>(v);
    for (int i = 0; i < 8; ++i) byte(static_cast<uint8_t>(u >> (8 * i)));
  }
  void put_str(const std::string& s) {
    put(static_cast<int64_t>(s.size()));
    for (char c : s) byte(static_cast<uint8_t>(c));
  }
};

// CPU time of this process: on a shared machine the wall time also counts time spent waiting
// for a core; the CPU time does not (cache sharing with other processes still shows).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

uint64_t state_hash(const demvp::hw::ColumnEngine& e) {
  using namespace demvp::hw;
  Fnv1a f;
  // The state the machine holds: each record as its SRAM record carries it (fpga.record_layout),
  // with the identity, and under fpga.slot_policy = nearest the distance fields and touch bits,
  // that the engine keeps beside the bytes (the sector policy's are scratch of one step).
  std::vector<Record> rs = e.records();
  const demvp::Config& cfg = e.config();
  const SramRecord& codec = e.codec();
  std::vector<uint8_t> bytes(codec.bytes());
  for (Record& r : rs) {
    Record back;
    codec.pack(r, bytes.data());
    codec.unpack(bytes.data(), back);
    back.id = r.id;
    if (cfg.fpga.slot_policy == demvp::SlotPolicy::nearest) {
      back.dist = r.dist;
      back.touch = r.touch;
    }
    r = back;
  }
  f.put(static_cast<int64_t>(rs.size()));
  for (const Record& r : rs) {
    f.put(r.id);
    f.put(r.type);
    f.put(r.x);
    f.put(r.y);
    f.put(r.theta);
    f.put(r.vx);
    f.put(r.vy);
    f.put(r.w);
    f.put(r.fx);
    f.put(r.fy);
    f.put(r.m);
    // The first eight slots always, further ones only when in use, and the distance fields and
    // true-contact bits of fpga.slot_policy = nearest only when set: so that the hash does not
    // depend on kMaxSlots (sc_models/engine/record.hpp) and `first` hashes as before.
    for (size_t i = 0; i < r.slots.size(); ++i) {
      const Slot& s = r.slots[i];
      if (i >= 8 && s.state == SlotState::empty && s.id == 0 && s.fn == 0 && s.fs == 0) continue;
      f.put(s.id);
      f.put(static_cast<int64_t>(s.state));
      f.put(s.fn);
      f.put(s.fs);
    }
    for (size_t i = 0; i < r.dist.size(); ++i)
      if (r.dist[i] != 0) {
        f.put(static_cast<int64_t>(i));
        f.put(r.dist[i]);
      }
    if (r.touch != 0) f.put(r.touch);
  }
  f.put(e.step());
  f.put(e.columns());
  for (int k = 0; k <= e.columns(); ++k) f.put(e.boundary(k));
  for (int k = 0; k < e.columns(); ++k) {
    f.put(e.population(k));
    for (const Record& r : e.column(k)) f.put(r.id);
  }
  const EngineStats& s = e.stats();
  for (uint64_t v : {s.pair_checks, s.candidates, s.contacts_evaluated, s.touching,
                     s.wall_contacts, s.reboxed, s.boundary_moves, s.boundary_clamps,
                     s.slot_overflows, s.slot_overflow_touching, s.ref_aliases,
                     s.max_column_population})
    f.put(static_cast<int64_t>(v));
  for (uint64_t v : s.saturations.n) f.put(static_cast<int64_t>(v));
  if (s.slot_replacements != 0 || s.slot_replaced_touching != 0) {
    f.put(static_cast<int64_t>(s.slot_replacements));
    f.put(static_cast<int64_t>(s.slot_replaced_touching));
  }
  f.put(static_cast<int64_t>(s.lost.size()));
  for (const LostParticle& l : s.lost) {
    f.put(l.id);
    f.put(l.step);
    f.put(l.column);
    f.put_str(l.reason);
  }
  return f.h;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace demvp;
  namespace po = boost::program_options;
  cli::ConfigOptions config;
  bool want_hash = false, shuffle_ids = false, with_reference = false;
  int repeat = 1;
  int64_t n = 200000, steps = 1000;
  const cli::Program program{
      "bench_engine", "[--particles N] [--steps S] [--config FILE] [--set SECTION.KEY=VALUE]... [OPTION]...",
      "Benchmark: ns per particle-step of the untimed 16-bit functional engine on the section-5\n"
      "implosion, one core; with --reference the float reference beside it and their ratio\n"
      "(docs/performance.md).",
      {"bench_engine --particles 200000 --steps 1000 --config configs/benchmark.ini --reference --repeat 3",
       "bench_engine --particles 2000 --steps 20 --hash"},
      {}};
  po::options_description desc("options");
  desc.add_options()
      ("particles", demvp::io::integer_value(&n, 2, 20000000, "--particles"), "scenario.particles (default 200000)")
      ("steps", demvp::io::integer_value(&steps, 1, 100000000, "--steps"), "steps per run (default 1000)")
      ("hash", po::bool_switch(&want_hash), "print a 64-bit FNV-1a hash of the final state (every field)")
      ("shuffle-ids", po::bool_switch(&shuffle_ids), "permute the particle ids (fixed seed)")
      ("repeat", demvp::io::integer_value(&repeat, 1, 1000, "--repeat"), "run the whole case N times; best and median (default 1)")
      ("reference", po::bool_switch(&with_reference), "run the float reference after each engine run; the ratio");
  config.add_to(desc);
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    if (n < 1 || steps < 0 || repeat < 1)
      throw cli::UsageError("--particles >= 1, --steps >= 0 and --repeat >= 1 are allowed");
    Config cfg = config.load();
    cfg.scenario.particles = n;
    validate(cfg);
    Assembly a = generate(cfg);
    if (shuffle_ids) {
      std::vector<uint32_t> perm(a.particles.size());
      std::iota(perm.begin(), perm.end(), 0u);
      std::mt19937_64 rng(12345);
      for (size_t i = perm.size(); i > 1; --i)  // Fisher-Yates, not std::shuffle: fixed order
        std::swap(perm[i - 1], perm[static_cast<size_t>(rng() % i)]);
      for (size_t i = 0; i < a.particles.size(); ++i) a.particles[i].id = perm[i];
    }
    std::vector<double> times, cpus, ref_times, ref_cpus, ratios, cpu_ratios;
    for (int rep = 0; rep < repeat; ++rep) {
      hw::ColumnEngine e(cfg, a);
      const double c0 = cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      e.run(steps);
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = cpu_seconds() - c0;
      times.push_back(s);
      cpus.push_back(cpu);
      const double ps = static_cast<double>(n) * static_cast<double>(steps);
      std::printf("engine: %lld particles, %lld steps, %d columns: %.1f ns/particle-step, "
                  "%.2f contacts/particle (evaluations per particle-step), %.3f s "
                  "(CPU time %.3f s: %.1f ns/particle-step)\n",
                  static_cast<long long>(n), static_cast<long long>(steps), e.columns(),
                  s * 1e9 / ps, static_cast<double>(e.stats().contacts_evaluated) / ps, s, cpu,
                  cpu * 1e9 / ps);
      if (want_hash && rep == 0)
        std::printf("state hash: %016llx (step %lld, %lld particles, %llu contacts evaluated, "
                    "%llu reboxed, %llu slot overflows, %llu reference aliases, %llu "
                    "saturations, %zu lost)\n",
                    static_cast<unsigned long long>(state_hash(e)),
                    static_cast<long long>(e.step()), static_cast<long long>(e.particles()),
                    static_cast<unsigned long long>(e.stats().contacts_evaluated),
                    static_cast<unsigned long long>(e.stats().reboxed),
                    static_cast<unsigned long long>(e.stats().slot_overflows),
                    static_cast<unsigned long long>(e.stats().ref_aliases),
                    static_cast<unsigned long long>(e.stats().saturations.total()),
                    e.stats().lost.size());
      if (with_reference) {
        ReferenceSim ref(cfg, a);
        const double rc0 = cpu_seconds();
        const auto rt0 = std::chrono::steady_clock::now();
        ref.run(steps);
        const double rs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - rt0).count();
        const double rcpu = cpu_seconds() - rc0;
        ref_times.push_back(rs);
        ref_cpus.push_back(rcpu);
        ratios.push_back(s / rs);
        cpu_ratios.push_back(cpu / rcpu);
        std::printf("reference: %lld particles, %lld steps: %.1f ns/particle-step, %.2f "
                    "contacts/particle-step, %.3f s (CPU time %.3f s: %.1f ns/particle-step); "
                    "engine / reference: %.2f (CPU time %.2f)\n",
                    static_cast<long long>(n), static_cast<long long>(steps), rs * 1e9 / ps,
                    static_cast<double>(ref.counts().contacts) / ps, rs, rcpu, rcpu * 1e9 / ps,
                    s / rs, cpu / rcpu);
      }
      std::fflush(stdout);
    }
    if (repeat > 1) {
      const double ps = static_cast<double>(n) * static_cast<double>(steps);
      auto best_median = [&](std::vector<double> v, double& best, double& med) {
        std::sort(v.begin(), v.end());
        const size_t h = v.size() / 2;
        best = v.front() * 1e9 / ps;
        med = (v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2) * 1e9 / ps;
      };
      double wb, wm, cb, cm;
      best_median(times, wb, wm);
      best_median(cpus, cb, cm);
      std::printf("best %.1f ns/particle-step, median %.1f over %d runs (CPU time: best %.1f, "
                  "median %.1f)\n", wb, wm, repeat, cb, cm);
    }
    if (with_reference) {
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const size_t h = v.size() / 2;
        return v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2;
      };
      const auto [rlo, rhi] = std::minmax_element(ratios.begin(), ratios.end());
      std::printf("engine / reference: median %.2f (range %.2f .. %.2f) over %d pairs of runs; "
                  "CPU time: median %.2f\n",
                  median(ratios), *rlo, *rhi, repeat, median(cpu_ratios));
    }
    return 0;
  });
}
