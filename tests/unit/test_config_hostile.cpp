// Hostile and broken input: sizes and physics bounded by validate before anything is
// allocated, each error naming the key and the limit; and the fuzz regressions and seed corpus
// (tests/fuzz/) replayed through the fuzz targets' own checks.
#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../fuzz/fuzz_checks.hpp"
#include "config/config.hpp"

using namespace demvp;

namespace {

#define EXPECT_HAS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) \
    << "missing '" << (part) << "' in: " << (text)

std::string refusal(const std::vector<std::string>& sets) {
  Config c;
  try {
    for (const std::string& s : sets) apply_override(c, s);
    validate(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << ::testing::PrintToString(sets);
  return "";
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') out.push_back(dir + "/" + e->d_name);
    closedir(d);
  }
  return out;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ConfigHostile, ParticlesBeyondTheSram) {
  const std::string m = refusal({"scenario.particles=250000"});
  EXPECT_HAS(m, "scenario.particles = 250000");
  // Default implosion: 39 rows, two lattice columns (78 particles) a column: 3206 columns, and
  // 4 x floor(2 MiB / (128 x 34 B)) - 2 = 1922 column areas.
  EXPECT_HAS(m, "need about 3206 columns");
  EXPECT_HAS(m, "but the SRAM holds 1922");
  EXPECT_HAS(refusal({"scenario.particles=20000001"}), "integer 2..20000000");
  // The largest SRAM the table allows holds the largest particle count: no overflow in the check.
  Config c;
  apply_override(c, "sram.bank_bytes=17179869184");
  apply_override(c, "sram.banks=16");
  apply_override(c, "platform.boards=1024");
  apply_override(c, "scenario.particles=20000000");
  EXPECT_HAS(refusal({"sram.bank_bytes=17179869184", "sram.banks=16", "platform.boards=1024",
                      "scenario.particles=20000000"}),
             "allowed: scenario.particles <= 16777216");  // the paper record's 24-bit id
  apply_override(c, "fpga.record_layout=full");
  apply_override(c, "fpga.slot_policy=first");
  EXPECT_NO_THROW(validate(c));
}

TEST(ConfigHostile, AbsurdStepCounts) {
  EXPECT_HAS(refusal({"run.steps=100000001"}), "integer 0..100000000");
  EXPECT_HAS(refusal({"run.steps=-1"}), "run.steps");
  EXPECT_HAS(refusal({"run.steps=99999999999999999999999"}), "out of range");
  EXPECT_HAS(refusal({"run.steps=1e9"}), "not an integer");
}

TEST(ConfigHostile, RadiusMustBePositive) {
  EXPECT_HAS(refusal({"physics.radius=0"}), "physics.radius' = 0 is out of range");
  EXPECT_HAS(refusal({"physics.radius=-0.5"}), "number in (0, 1000000]");
  EXPECT_HAS(refusal({"physics.mass=0"}), "physics.mass");
}

TEST(ConfigHostile, NanAndInfinityAnywhere) {
  for (const char* v : {"nan", "-nan", "NaN", "inf", "-inf", "infinity", "1e400", "-1e400"}) {
    EXPECT_HAS(refusal({std::string("physics.radius=") + v}), "physics.radius");
    EXPECT_HAS(refusal({std::string("scenario.height=") + v}), "scenario.height");
    EXPECT_HAS(refusal({std::string("physics.kn=") + v}), "physics.kn");
  }
  try {
    parse_config_text("[physics]\nmass = nan\n", "x.ini");
    ADD_FAILURE() << "nan accepted in a file";
  } catch (const ConfigError& e) {
    EXPECT_HAS(e.what(), "x.ini:2");
    EXPECT_HAS(e.what(), "not a finite number");
  }
}

TEST(ConfigHostile, TimeStepAndStiffnessPastStability) {
  EXPECT_HAS(refusal({"physics.dt_fraction=0.51"}), "number in (0, 0.5]");
  // kn = max is derived from the speed: speed 0 gives kn = 0 and dt = inf.
  std::string m = refusal({"scenario.speed=0"});
  EXPECT_HAS(m, "physics.kn = max");
  EXPECT_HAS(m, "not a positive finite stiffness");
  m = refusal({"scenario.speed=1e-300"});
  EXPECT_HAS(m, "physics.kn = max");
  // An explicit kn with speed 0 is fine.
  Config c;
  apply_override(c, "scenario.speed=0");
  apply_override(c, "physics.kn=100");
  EXPECT_NO_THROW(validate(c));
  // mass / kn underflowing: dt = 0.
  m = refusal({"physics.mass=1e-320", "physics.kn=1e15"});
  EXPECT_HAS(m, "time step");
  // Explicit kn past the datapath's hard limit (defaults: 10485.76 N/m at 1 m/s).
  m = refusal({"physics.kn=20000"});
  EXPECT_HAS(m, "physics.kn = 20000 N/m is stiffer");
  EXPECT_HAS(m, "= 10485.76");
  Config ok;
  apply_override(ok, "physics.kn=10000");
  EXPECT_NO_THROW(validate(ok));
  apply_override(ok, "scenario.kind=deposit");  // at rest: no speed limit on the stiffness
  apply_override(ok, "physics.kn=20000");
  EXPECT_NO_THROW(validate(ok));
}

TEST(ConfigHostile, DomainThatCannotHoldTheParticles) {
  EXPECT_HAS(refusal({"scenario.kind=random", "scenario.packing=0.85"}), "scenario.packing < 0.8");
  EXPECT_HAS(refusal({"scenario.spacing=50", "scenario.height=40"}), "one lattice row");
  // Columns wider than the position word: x is relative to the column's left boundary.
  std::string m = refusal({"scenario.height=1.01", "scenario.particles=1000"});
  EXPECT_HAS(m, "fpga.col_target = 100");
  EXPECT_HAS(m, "= 32 diameters");
  m = refusal({"scenario.kind=deposit", "scenario.packing=1e-6"});
  EXPECT_HAS(m, "diameters wide");
  m = refusal({"scenario.kind=deposit", "scenario.packing=0.51e-320"});
  EXPECT_HAS(m, "scenario.packing");
  // The generator refuses an infinite box by itself, too (the fuzzer's first finding).
  Config c;
  c.scenario.kind = ScenarioKind::deposit;
  c.scenario.particles = 314;
  c.scenario.height = 2;
  c.scenario.packing = 0.51e-320;
  EXPECT_THROW(generate(c), ConfigError);
}

TEST(ConfigHostile, SourceNameWithNewlineStillRoundTrips) {
  Config c = parse_config_text("[run]\nsteps = 7\n", "evil\nname.ini");
  const std::string text = print_config(c);
  Config back = parse_config_text(text, "back");
  EXPECT_EQ(back.run.steps, 7);
  EXPECT_HAS(text, "evil?name.ini");
}

// Every fuzz regression and seed input passes the fuzz targets' checks (they abort otherwise).
TEST(ConfigHostile, FuzzRegressionsAndCorpusReplay) {
  const std::string dir = DEMVP_SOURCE_DIR "/tests/fuzz/";
  size_t n = 0;
  for (const char* sub : {"regressions/config", "corpus/config"})
    for (const std::string& f : files_in(dir + sub)) {
      SCOPED_TRACE(f);
      fuzz::check_config_text(read(f));
      ++n;
    }
  for (const char* sub : {"regressions/override", "corpus/override"})
    for (const std::string& f : files_in(dir + sub)) {
      SCOPED_TRACE(f);
      fuzz::check_overrides(read(f));
      ++n;
    }
  EXPECT_GE(n, 20u);
}
