// dem_reference: the 32-bit float reference (software/reference) alone, with per-step measures,
// and the same run written as a LAMMPS input deck (docs/reference.md, "Against LAMMPS").
//
// Usage: dem_reference --config FILE [--set k=v ...] [--steps N] [--every K]
//                      [--measures FILE] [--lammps-data FILE --lammps-in FILE
//                       --lammps-out FILE [--lammps-kn-factor F]] [--jitter A --jitter-seed S]
//
// --measures: CSV "step,mean_speed,kinetic,contacts" every K steps from step 0, where
//   mean_speed = mean over the discs of |v(T - dt/2)| (the leapfrog's stored velocity),
//   kinetic    = Energy::kinetic, (m/2) sum v(T - dt/2) . v(T + dt/2) (docs/reference.md, "Energy"),
//   contacts   = touching pairs (overlap > 0) at x(T).
// --lammps-data / --lammps-in: the reference's initial state (its float values, read back as
//   doubles, so both codes start from the same numbers) as a LAMMPS data file, and an input
//   deck that runs gran/hooke/history with the same kn, kt, normal damping, mu, dt and
//   reflecting walls, printing the same three measures every K steps into --lammps-out.
//   --lammps-kn-factor scales kn in the deck only (a deliberately wrong stiffness, to show
//   that the comparison can fail).
// --jitter A --jitter-seed S: moves every initial position by a uniform random amount in [-A, A]
//   per axis before the run (and before the deck is written, so both codes start from the same
//   jittered state): an ensemble of starts one round-off apart (scripts/lammps_compare.sh).
// Only what LAMMPS represents identically is accepted (no local damping, reflecting walls,
// no tangential dashpot, no gravity, no fixed particles); anything else is an error before
// the run that names the key.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "cli/front_end.hpp"
#include "io/numbers.hpp"
#include "io/output_set.hpp"
#include "reference/reference.hpp"

namespace po = boost::program_options;
using namespace demvp;

namespace {

// Every digit of a double (the LAMMPS deck and the messages give the values exactly).
std::string exact(double v) { return io::format_number(v, "%.17g"); }

// The configurations the LAMMPS deck reproduces term by term (docs/reference.md).
void check_lammps_representable(const Config& cfg, const Physics& p, const Assembly& a) {
  const std::string at = cfg.source + ": ";
  if (p.local_damping != 0)
    throw ConfigError(at + "physics.local_damping = " + exact(p.local_damping) +
                      ": LAMMPS's gran/hooke/history has no Cundall local damping; allowed for "
                      "--lammps-in: 0");
  if (p.walls != WallKind::reflect)
    throw ConfigError(at + "physics.walls = spring: the LAMMPS deck uses fix wall/reflect; "
                      "allowed for --lammps-in: reflect");
  if (p.gamma_t != 0)
    throw ConfigError(at + "physics.gamma_t_ratio = " + exact(cfg.physics.gamma_t_ratio) +
                      " with physics.gamma_n > 0: LAMMPS limits spring plus dashpot together and "
                      "rescales the stored shear displacement, this project clamps the spring "
                      "first (docs/physics.md); allowed for --lammps-in: 0");
  if (p.gravity != 0)
    throw ConfigError(at + "physics.gravity = " + exact(p.gravity) +
                      ": the LAMMPS deck has no gravity; allowed for --lammps-in: 0 (or auto "
                      "with a scenario other than deposit)");
  for (const auto& q : a.particles)
    if (q.fixed)
      throw ConfigError(at + "scenario.kind: the assembly has fixed particles, which the "
                        "LAMMPS deck does not model; allowed for --lammps-in: implosion or random");
}

void write_lammps(const Config& cfg, const Physics& p, const Snapshot& s, const Assembly& a,
                  const std::string& data_path, const std::string& in_path,
                  const std::string& out_path, int64_t steps, int64_t every, double kn_factor) {
  const double W = a.domain.width, H = a.domain.height, R = p.radius;
  {
    std::ostringstream f;
    f << "LAMMPS data file: the initial assembly of " << cfg.source
      << " as the float reference holds it (dem_reference)\n\n"
      << s.size() << " atoms\n1 atom types\n\n"
      << "0 " << exact(W) << " xlo xhi\n0 " << exact(H) << " ylo yhi\n"
      << exact(-R) << " " << exact(R) << " zlo zhi\n\n"
      // atom_style sphere: id type diameter density x y z. The mass is set by the deck.
      << "Atoms # sphere\n\n";
    for (size_t k = 0; k < s.size(); ++k)
      f << s.id[k] + 1 << " 1 " << exact(p.diameter) << " 1 " << exact(s.x[k]) << " " << exact(s.y[k])
        << " 0\n";
    f << "\nVelocities\n\n";
    for (size_t k = 0; k < s.size(); ++k)
      f << s.id[k] + 1 << " " << exact(s.vx[k]) << " " << exact(s.vy[k]) << " 0 0 0 "
        << exact(s.omega[k]) << "\n";
    io::write_file_atomic(data_path, f.str());
  }
  // gran/hooke/history: Fn = kn delta - meff gamma_n vn with meff = m_i m_j / (m_i + m_j) =
  // m / 2, so LAMMPS's gamma_n (1/time) is the project's (N s/m) divided by m / 2.
  const double meff = p.mass / 2;
  const double kn = p.kn * kn_factor, kt = p.kt * kn_factor;
  std::ostringstream f;
  f << "# The float reference's run of " << cfg.source << " in LAMMPS (written by dem_reference;\n"
    << "# docs/reference.md, \"Against LAMMPS\"). kn = " << exact(p.kn) << " N/m";
  if (kn_factor != 1) f << " scaled by " << exact(kn_factor) << " (deliberately wrong)";
  f << "\nunits si\ndimension 2\natom_style sphere\nboundary f f p\ncomm_modify vel yes\n"
    << "read_data " << data_path << "\n"
    << "set group all mass " << exact(p.mass) << "\n"
    << "pair_style gran/hooke/history " << exact(kn) << " " << exact(kt) << " "
    << exact(p.gamma_n / meff) << " 0 " << exact(p.friction) << " 0 limit_damping\n"
    << "pair_coeff * *\n"
    << "neighbor " << exact(0.2 * p.diameter) << " bin\n"
    << "neigh_modify delay 0 every 1 check yes\n"
    << "timestep " << exact(p.dt) << "\n"
    // Velocity Verlet with forces from v(t - dt/2): the leapfrog of docs/physics.md, step for
    // step; disc: I = m R^2 / 2.
    << "fix integrate all nve/sphere disc\n"
    << "fix plane all enforce2d\n"
    // Reflection of the centre about the plane at R from each wall, as physics.walls = reflect.
    << "fix walls all wall/reflect xlo " << exact(R) << " xhi " << exact(W - R) << " ylo " << exact(R)
    << " yhi " << exact(H - R) << "\n"
    // The reference's measures: at the end of step T LAMMPS holds v(T) = v(T - dt/2) + a with
    // a = F(T) dt / (2 m); so v(T - dt/2) = v - a and v(T - dt/2) . v(T + dt/2) = |v|^2 - |a|^2.
    << "variable ha atom 0.5*dt/mass\n"
    << "variable sp atom sqrt((vx-fx*v_ha)^2+(vy-fy*v_ha)^2)\n"
    << "variable ek atom 0.5*mass*(vx*vx+vy*vy-(fx*v_ha)^2-(fy*v_ha)^2)\n"
    << "compute msp all reduce ave v_sp\n"
    << "compute eks all reduce sum v_ek\n"
    << "compute cn all contact/atom\n"
    << "compute cns all reduce sum c_cn\n"
    << "variable st equal step\n"
    << "variable ms equal c_msp\n"
    << "variable ke equal c_eks\n"
    << "variable nc equal c_cns/2\n"
    << "fix measures all print " << every << " \"${st} ${ms} ${ke} ${nc}\" file " << out_path
    << " screen no title \"step mean_speed kinetic contacts\"\n"
    << "thermo " << std::max<int64_t>(every, steps / 10) << "\n"
    << "run " << steps << "\n";
  io::write_file_atomic(in_path, f.str());
}

}  // namespace

int main(int argc, char** argv) {
  io::ignore_sigpipe();
  cli::ConfigOptions config;
  std::string measures, lmp_data, lmp_in, lmp_out = "lammps_measures.txt";
  int64_t steps = -1, every = 50;
  double kn_factor = 1, jitter = 0;
  uint64_t jitter_seed = 1;
  bool force = false;
  const cli::Program program{
      "dem_reference",
      "--config FILE [--set SECTION.KEY=VALUE]... [--steps N] [--every K] [--measures FILE]\n"
      "                     [--lammps-data FILE --lammps-in FILE [--lammps-out FILE] [--lammps-kn-factor F]]\n"
      "                     [--jitter A [--jitter-seed S]]",
      "Runs the 32-bit float reference (software/reference) alone, with per-step measures, and writes\n"
      "the same run as a LAMMPS input deck (docs/reference.md, \"Against LAMMPS\").",
      {"dem_reference --config tests/configs/lammps.ini --steps 50 --measures m.csv",
       "dem_reference --config tests/configs/lammps.ini --measures m.csv --lammps-data a.data --lammps-in in.lammps"},
      {}};
  po::options_description desc("options");
  config.add_to(desc, "initialisation file (INI; required)");
  desc.add_options()(
      "steps", io::integer_value(&steps, 0, 1000000000, "--steps"), "steps (default run.steps)")(
      "every", io::integer_value(&every, 1, 1000000000, "--every"), "measure every this many steps (default 50)")(
      "measures", po::value(&measures), "CSV of step,mean_speed,kinetic,contacts")(
      "lammps-data", po::value(&lmp_data), "the initial state as a LAMMPS data file")(
      "lammps-in", po::value(&lmp_in), "the run as a LAMMPS input deck")(
      "lammps-out", po::value(&lmp_out), "where the deck makes LAMMPS print its measures")(
      "lammps-kn-factor", io::real_value(&kn_factor, 1e-6, 1e6, "--lammps-kn-factor"), "scale kn and kt in the deck only")(
      "jitter", io::real_value(&jitter, 0, 1, "--jitter"), "move each initial position by up to this many m per axis")(
      "jitter-seed", io::unsigned_value(&jitter_seed, 0, UINT64_MAX, "--jitter-seed"), "seed of --jitter (std::mt19937_64)")(
      "force", po::bool_switch(&force), "replace existing read-only output files");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    Config cfg = config.load_checked(true);
    if (steps < 0) steps = cfg.run.steps;
    if (every < 1 || every > 1000000000)
      throw ConfigError("--every = " + std::to_string(every) + " is out of range; allowed: 1..1e9");
    if (!(kn_factor > 0) || !std::isfinite(kn_factor))
      throw ConfigError("--lammps-kn-factor must be a positive number");
    if (lmp_data.empty() != lmp_in.empty())
      throw ConfigError("--lammps-data and --lammps-in go together");
    if (!(jitter >= 0) || !(jitter <= 0.01 * 2 * cfg.physics.radius))
      throw ConfigError("--jitter must be in [0, 0.01 diameters]");
    {  // every path, before the run (software/io/output_set.hpp)
      io::OutputSet out;
      out.force(force);
      out.input("--config", config.file);
      out.file("--measures", measures);
      out.file("--lammps-data", lmp_data);
      out.file("--lammps-in", lmp_in);
      out.check();
    }
    cli::catch_stop_signals();
    Assembly a = generate(cfg);
    if (jitter > 0) {
      std::mt19937_64 rng(jitter_seed);
      auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53 * 2 - 1; };  // [-1, 1)
      for (auto& q : a.particles) {
        q.x += jitter * u();
        q.y += jitter * u();
      }
    }
    ReferenceSim sim(cfg, a);
    const Physics& p = sim.physics();
    if (!lmp_in.empty()) {
      check_lammps_representable(cfg, p, a);
      write_lammps(cfg, p, sim.snapshot(), a, lmp_data, lmp_in, lmp_out, steps, every, kn_factor);
    }
    std::string m = "step,mean_speed,kinetic,contacts\n";
    auto measure = [&] {
      const Snapshot s = sim.snapshot();
      double sum = 0;
      for (size_t k = 0; k < s.size(); ++k) sum += std::hypot(s.vx[k], s.vy[k]);
      char line[160];
      std::snprintf(line, sizeof line, "%lld,%.12g,%.12g,%zu\n",
                    static_cast<long long>(sim.steps_done()), sum / static_cast<double>(s.size()),
                    sim.energy().kinetic, sim.contacts().size());
      m += line;
    };
    for (int64_t t = 0; t <= steps; ++t) {
      if (!measures.empty() && t % every == 0) measure();
      if (t < steps) sim.step();
      if (cli::stop_signal()) break;
    }
    if (cli::stop_signal()) {  // stopped: nothing half-written
      std::fprintf(stderr, "dem_reference: stopped by signal %d after %lld of %lld steps; no measures written\n",
                   cli::stop_signal(), static_cast<long long>(sim.steps_done()), static_cast<long long>(steps));
      return 128 + cli::stop_signal();
    }
    if (!measures.empty()) io::write_file_atomic(measures, m);
    std::printf("float reference: %zu particles, %lld steps, kn = %.9g N/m, dt = %.9g s\n",
                a.particles.size(), static_cast<long long>(steps), p.kn, p.dt);
    return 0;
  });
}
