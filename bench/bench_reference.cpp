// Float reference benchmark (docs/reference.md, "Performance"): the implosion workload that can be
// held against established DEM codes. d = 1, m = 1, square lattice of spacing 1.01 d, 50 rows and
// N/50 columns, initial speed 5 towards the box centre, kn = 1e5, kt = 2/7 kn, gamma_n = 50
// (gamma_t = 25), friction 0.5, no local damping, dt = 0.05 sqrt(m/kn), reflecting walls.
//
//   bench_reference [--particles N]... [--steps S] [--cell C]
// N defaults to 50000 and 200000, S to 1000; C is the cell edge in diameters (default: the
// reference's own choice). One core, no threads.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "cli/front_end.hpp"
#include "io/numbers.hpp"
#include "config/config.hpp"
#include "reference/reference.hpp"
#include "scenario/scenario.hpp"

namespace {

demvp::Config bench_config() {
  demvp::Config cfg;
  cfg.physics.radius = 0.5;
  cfg.physics.mass = 1.0;
  cfg.physics.kn = 1e5;
  cfg.physics.kn_is_max = false;
  cfg.physics.kt_ratio = 2.0 / 7.0;
  cfg.physics.friction = 0.5;
  cfg.physics.local_damping = 0.0;
  cfg.physics.gamma_n = 50.0;
  cfg.physics.gamma_t_ratio = 0.5;
  cfg.physics.dt_fraction = 0.05;
  cfg.physics.gravity = 0.0;
  cfg.physics.gravity_is_auto = false;
  cfg.physics.walls = demvp::WallKind::reflect;
  return cfg;
}

demvp::Assembly bench_assembly(long n) {
  const int rows = 50;
  const long cols = n / rows;
  const double a = 1.01;  // lattice spacing, m (d = 1)
  demvp::Assembly as;
  as.domain.width = cols * a;
  as.domain.height = rows * a;
  const double cxm = 0.5 * as.domain.width, cym = 0.5 * as.domain.height;
  uint32_t id = 0;
  for (long c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) {
      demvp::ParticleInit p{};
      p.id = id++;
      p.x = (c + 0.5) * a;
      p.y = (r + 0.5) * a;
      const double ex = cxm - p.x, ey = cym - p.y, e = std::hypot(ex, ey);
      p.vx = e > 0 ? 5.0 * ex / e : 0.0;
      p.vy = e > 0 ? 5.0 * ey / e : 0.0;
      p.omega = 0;
      p.fixed = false;
      as.particles.push_back(p);
    }
  return as;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  std::vector<long> sizes;
  long steps = 1000;
  double cell = 0;
  const demvp::cli::Program program{
      "bench_reference", "[--particles N]... [--steps S] [--cell C]",
      "Benchmark of the float reference on the implosion workload that can be held against\n"
      "established DEM codes (d = 1, m = 1, kn = 1e5; docs/reference.md, \"Performance\"), one core.",
      {"bench_reference", "bench_reference --particles 20000 --steps 100", "bench_reference --particles 50000 --cell 1.25"},
      {},
      false};
  po::options_description desc("options");
  desc.add_options()
      ("particles", po::value(&sizes)->composing(), "discs of one run (repeatable; default 50000 and 200000)")
      ("steps", demvp::io::integer_value(&steps, 0, 100000000, "--steps"), "steps per run (default 1000)")
      ("cell", demvp::io::real_value(&cell, 0, 1000, "--cell"), "the cell edge in diameters (default: the reference's own choice)");
  return demvp::cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
  for (long n : sizes)
    if (n < 50) throw demvp::cli::UsageError("--particles " + std::to_string(n) + ": allowed: N >= 50 (50 rows)");
  if (steps < 0 || !(cell >= 0)) throw demvp::cli::UsageError("--steps >= 0 and --cell >= 0 are allowed");
  if (sizes.empty()) sizes = {50000, 200000};
  // ns/part-step is wall time; cpu_ns the thread's CPU time (the same on an idle machine, and
  // the better figure when other processes share the cores).
  std::printf("%9s %6s %6s %9s %12s %8s %11s %11s %10s %8s\n", "N", "steps", "cell_d", "seconds",
              "ns/part-step", "cpu_ns", "checks/part", "contacts/p", "reboxes/p", "walls/p");
  for (long n : sizes) {
    const demvp::Config cfg = bench_config();
    const demvp::Assembly as = bench_assembly(n);
    demvp::ReferenceSim sim(cfg, as, cell);
    const long np = static_cast<long>(as.particles.size());
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(steps);
    const auto t1 = std::chrono::steady_clock::now();
    const double cpu = cpu_seconds() - c0;
    const double sec = std::chrono::duration<double>(t1 - t0).count();
    const auto& c = sim.counts();
    const double ps = static_cast<double>(np) * static_cast<double>(steps);
    std::printf("%9ld %6ld %6.3f %9.3f %12.2f %8.2f %11.3f %11.4f %10.5f %8.5f\n", np, steps,
                sim.cell_size() / 1.0, sec, 1e9 * sec / ps, 1e9 * cpu / ps, c.pair_checks / ps,
                c.contacts / ps, c.reboxes / ps, c.wall_contacts / ps);
    std::fflush(stdout);
  }
  return 0;
});
}
