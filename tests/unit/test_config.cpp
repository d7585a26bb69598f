// The initialisation-file parser, overrides, print/parse round trip, cross-key validation and
// the generated docs/configuration.md.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace demvp {
namespace {

// Every declared field of one section (config/params/*.hpp) and its flag, compared exactly
// (doubles bit for bit via ==, enums as their values).
template <class S, size_t N>
void expect_same_section(const S& a, const S& b, const Param<S> (&params)[N]) {
  S& x = const_cast<S&>(a);  // the accessors are shared with the setters; read only here
  S& y = const_cast<S&>(b);
  for (const Param<S>& p : params) {
    switch (p.kind) {
      case ParamKind::i32:
        EXPECT_EQ(*static_cast<int*>(p.addr(x)), *static_cast<int*>(p.addr(y))) << p.name;
        break;
      case ParamKind::i64:
        EXPECT_EQ(*static_cast<int64_t*>(p.addr(x)), *static_cast<int64_t*>(p.addr(y))) << p.name;
        break;
      case ParamKind::u64:
        EXPECT_EQ(*static_cast<uint64_t*>(p.addr(x)), *static_cast<uint64_t*>(p.addr(y))) << p.name;
        break;
      case ParamKind::f64:
      case ParamKind::number_or_word:
        EXPECT_EQ(*static_cast<double*>(p.addr(x)), *static_cast<double*>(p.addr(y))) << p.name;
        break;
      case ParamKind::word:
        EXPECT_EQ(p.get_word(x), p.get_word(y)) << p.name;
        break;
    }
    if (p.flag) {
      EXPECT_EQ(*p.flag(x), *p.flag(y)) << p.name;
    }
  }
}

// Every field of Config except `source` and `origin`.
void expect_same(const Config& a, const Config& b) {
  expect_same_section(a.scenario, b.scenario, kScenarioParams);
  expect_same_section(a.physics, b.physics, kPhysicsParams);
  expect_same_section(a.fpga, b.fpga, kFpgaParams);
  expect_same_section(a.sram, b.sram, kSramParams);
  expect_same_section(a.pci, b.pci, kPciParams);
  expect_same_section(a.platform, b.platform, kPlatformParams);
  expect_same_section(a.host, b.host, kHostParams);
  expect_same_section(a.run, b.run, kRunParams);
}

// Every field changed from its default (and awkward doubles that need all 17 digits).
Config modified_config() {
  Config c;
  c.scenario.kind = ScenarioKind::deposit;
  c.scenario.particles = 123457;
  c.scenario.seed = 18446744073709551615ull;
  c.scenario.height = 33.333333333333336;
  c.scenario.spacing = 1.1;
  c.scenario.speed = 0.1 + 0.2;
  c.scenario.packing = 0.55;
  c.physics.radius = 1.0 / 3.0;
  c.physics.mass = 2.5e-3;
  c.physics.kn = 123456.789;
  c.physics.kn_is_max = false;
  c.physics.kt_ratio = 0.3;
  c.physics.friction = 0.7;
  c.physics.local_damping = 0.0;
  c.physics.gamma_n = 1e-9;
  c.physics.gamma_t_ratio = 0.25;
  c.physics.dt_fraction = 0.05;
  c.physics.gravity = 9.80665;
  c.physics.gravity_is_auto = false;
  c.physics.walls = WallKind::reflect;
  c.fpga.ccus = 7;
  c.fpga.fast_clock_hz = 33.333e6;
  c.fpga.slow_clock_hz = 8.25e6;
  c.fpga.bram_capacity = 256;
  c.fpga.col_high = 200;
  c.fpga.col_low = 50;
  c.fpga.col_target = 150;
  c.fpga.col_min_width = 2.5;
  c.fpga.slots = 8;
  c.fpga.overflow = OverflowPolicy::abort;
  c.fpga.word_bits = 18;
  c.fpga.pos_frac_bits = 10;
  c.fpga.vel_frac_bits = 16;
  c.fpga.lut_bits = 12;
  c.fpga.movement_rounding = Rounding::nearest;
  c.fpga.ccu_pipeline_depth = 4;
  c.fpga.fu_pipeline_depth = 17;
  c.fpga.mu_pipeline_depth = 9;
  c.fpga.mu_cycles_per_particle = 6.5;
  c.fpga.record_layout = RecordLayout::full;
  c.fpga.wb_cycles_per_particle = 3;
  c.sram.banks = 8;
  c.sram.bank_bytes = 4 * 1024 * 1024;
  c.sram.word_bits = 64;
  c.sram.access_ns = 10.1;
  c.pci.bus_bandwidth = 132e6;
  c.pci.dma_bandwidth = 100e6;
  c.pci.transaction_overhead = 1.5e-6;
  c.pci.burst_bytes = 256;
  c.platform.boards = 3;
  c.host.cpu_hz = 2.4e9;
  c.host.cycles_add = 2;
  c.host.cycles_mul = 3;
  c.host.cycles_div = 25;
  c.host.cycles_sqrt = 30;
  c.host.software_scale = 1.2345678901234567;
  c.host.interrupt_latency = 5e-6;
  c.run.steps = 1000;
  return c;
}

// Parses text expecting a ConfigError whose message contains every one of `parts`.
std::string error_of(const std::string& text, const std::string& name = "configs/x.ini") {
  try {
    parse_config_text(text, name);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return "";
}

std::string override_error(const std::string& assignment) {
  Config c;
  try {
    apply_override(c, assignment);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for --set " << assignment;
  return "";
}

std::string validate_error(const Config& c) {
  try {
    validate(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "validate accepted the configuration";
  return "";
}

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

std::string write_temp(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ConfigParse, EmptyTextGivesDefaults) {
  Config c = parse_config_text("", "empty.ini");
  expect_same(c, Config{});
  EXPECT_EQ(c.source, "empty.ini");
}

TEST(ConfigParse, SectionsKeysCommentsAndBlankLines) {
  const std::string text =
      "# a full-line comment\n"
      "; another one\n"
      "\n"
      "[scenario]   # trailing comment on a header\n"
      "  particles   =   12345   ; trailing comment\n"
      "height=50\n"
      "[fpga]\r\n"
      "ccus = 8 # eight units\r\n"
      "fast_clock_hz = 33e6\n"
      "[run]\n"
      "steps = 7";  // no final newline
  Config c = parse_config_text(text, "t.ini");
  EXPECT_EQ(c.scenario.particles, 12345);
  EXPECT_EQ(c.scenario.height, 50.0);
  EXPECT_EQ(c.fpga.ccus, 8);
  EXPECT_EQ(c.fpga.fast_clock_hz, 33e6);
  EXPECT_EQ(c.run.steps, 7);
  EXPECT_EQ(c.fpga.slots, Config{}.fpga.slots);  // untouched keys keep defaults
}

TEST(ConfigParse, EnumWords) {
  Config c = parse_config_text(
      "[scenario]\nkind = random\n[physics]\nwalls = reflect\n[fpga]\noverflow = abort\n"
      "movement_rounding = floor\n",
      "t.ini");
  EXPECT_EQ(c.scenario.kind, ScenarioKind::random);
  EXPECT_EQ(c.physics.walls, WallKind::reflect);
  EXPECT_EQ(c.fpga.overflow, OverflowPolicy::abort);
  EXPECT_EQ(c.fpga.movement_rounding, Rounding::floor);
  c = parse_config_text("[scenario]\nkind = deposit\n[fpga]\nmovement_rounding = nearest\n", "t");
  EXPECT_EQ(c.scenario.kind, ScenarioKind::deposit);
  EXPECT_EQ(c.fpga.movement_rounding, Rounding::nearest);
}

TEST(ConfigParse, SpecialWords) {
  Config c = parse_config_text("[physics]\nkn = 2.5e5\ngravity = 3\n[host]\nsoftware_scale = 1.5\n",
                               "t.ini");
  EXPECT_EQ(c.physics.kn, 2.5e5);
  EXPECT_FALSE(c.physics.kn_is_max);
  EXPECT_EQ(c.physics.gravity, 3.0);
  EXPECT_FALSE(c.physics.gravity_is_auto);
  EXPECT_EQ(c.host.software_scale, 1.5);
  apply_override(c, "physics.kn=max");
  apply_override(c, "physics.gravity=auto");
  apply_override(c, "host.software_scale=fit");
  EXPECT_TRUE(c.physics.kn_is_max);
  EXPECT_TRUE(c.physics.gravity_is_auto);
  EXPECT_EQ(c.host.software_scale, 0.0);
  EXPECT_HAS(error_of("[physics]\nkn = 0\n"), "allowed: max or number in (0,");
  EXPECT_HAS(error_of("[physics]\nkn = -5\n"), "out of range");
  EXPECT_HAS(error_of("[host]\nsoftware_scale = 0\n"), "allowed: fit or number in (0,");
}

TEST(ConfigErrors, OutOfRangeExactMessage) {
  EXPECT_EQ(error_of("[scenario]\nparticles = 100\n\n\n\n\n\n\n\n\n[fpga]\nccus = 0\n"),
            "configs/x.ini:12: key 'fpga.ccus' = 0 is out of range; allowed: integer 1..64");
  EXPECT_HAS(error_of("[fpga]\nccus = 65\n"), "configs/x.ini:2:");
  EXPECT_HAS(error_of("[scenario]\nparticles = 1\n"), "allowed: integer 2..20000000");
  EXPECT_HAS(error_of("[scenario]\nparticles = 99999999999999999999999\n"), "out of range");
  EXPECT_HAS(error_of("[scenario]\npacking = 1\n"), "allowed: number in (0, 1)");
  EXPECT_HAS(error_of("[physics]\nlocal_damping = 1\n"), "allowed: number in [0, 1)");
  EXPECT_HAS(error_of("[physics]\ndt_fraction = 0.6\n"), "physics.dt_fraction");
  EXPECT_HAS(error_of("[fpga]\nfast_clock_hz = 10\n"), "allowed: number in [1000, 1e+10]");
  EXPECT_HAS(error_of("[fpga]\nword_bits = 32\n"), "allowed: integer 8..24");
  EXPECT_HAS(error_of("[platform]\nboards = 1025\n"), "allowed: integer 1..1024");
  EXPECT_HAS(error_of("[run]\nsteps = -1\n"), "allowed: integer 0..100000000");
  EXPECT_HAS(error_of("[scenario]\nseed = -1\n"), "'scenario.seed' = -1 is out of range");
  EXPECT_HAS(error_of("[physics]\nradius = 1e999\n"), "out of range");
}

TEST(ConfigErrors, WrongTypeForIntegers) {
  for (const char* v : {"12.5", "1e3", "abc", "0x10", "4 4", "4u"}) {
    std::string m = error_of(std::string("[fpga]\nccus = ") + v + "\n");
    EXPECT_HAS(m, "configs/x.ini:2:");
    EXPECT_HAS(m, std::string("key 'fpga.ccus' = ") + v + " is not an integer");
    EXPECT_HAS(m, "allowed: integer 1..64");
  }
}

TEST(ConfigErrors, NumbersMustBeFinite) {
  for (const char* v : {"nan", "inf", "-inf", "NaN", "infinity", "1.5x", "--1", "."}) {
    std::string m = error_of(std::string("[physics]\nfriction = ") + v + "\n");
    EXPECT_HAS(m, "configs/x.ini:2:");
    EXPECT_HAS(m, "'physics.friction'");
    EXPECT_HAS(m, "is not a finite number");
    EXPECT_HAS(m, "allowed: number in [0, 10]");
  }
}

TEST(ConfigErrors, BadEnumWord) {
  std::string m = error_of("[scenario]\nkind = explosion\n");
  EXPECT_HAS(m, "configs/x.ini:2:");
  EXPECT_HAS(m, "'scenario.kind' = explosion");
  EXPECT_HAS(m, "allowed: one of implosion, random, deposit");
  EXPECT_HAS(error_of("[fpga]\noverflow = Drop\n"), "allowed: one of drop, abort");
  EXPECT_HAS(error_of("[fpga]\nmovement_rounding = up\n"), "one of zero, nearest, floor");
  EXPECT_HAS(error_of("[physics]\nwalls = none\n"), "one of spring, reflect");
}

TEST(ConfigErrors, UnknownSection) {
  std::string m = error_of("[scenario]\nparticles = 10\n[fgpa]\nccus = 4\n");
  EXPECT_HAS(m, "configs/x.ini:3:");
  EXPECT_HAS(m, "unknown section '[fgpa]'");
  EXPECT_HAS(m, "did you mean '[fpga]'");
  EXPECT_HAS(m, "sections: scenario, physics, fpga, sram, pci, platform, host, run");
  EXPECT_HAS(error_of("[fpga\n"), "missing its closing ']'");
}

TEST(ConfigErrors, UnknownKeySuggestsClosest) {
  std::string m = error_of("[fpga]\nccu = 4\n");
  EXPECT_HAS(m, "configs/x.ini:2:");
  EXPECT_HAS(m, "unknown key 'fpga.ccu'");
  EXPECT_HAS(m, "did you mean 'fpga.ccus'");
  // the right name in the wrong section
  EXPECT_HAS(error_of("[sram]\nboards = 2\n"), "did you mean 'platform.boards'");
  // nothing near: no suggestion
  m = error_of("[run]\nzzzzzzzzzzzzzzzz = 1\n");
  EXPECT_HAS(m, "unknown key 'run.zzzzzzzzzzzzzzzz'");
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
  EXPECT_HAS(m, "; keys of [run]: steps");
}

TEST(ConfigErrors, DuplicateKey) {
  std::string m = error_of("[fpga]\nccus = 4\n[sram]\nbanks = 4\n[fpga]\nccus = 5\n");
  EXPECT_HAS(m, "configs/x.ini:6:");
  EXPECT_HAS(m, "duplicate key 'fpga.ccus'");
  EXPECT_HAS(m, "line 2");
}

TEST(ConfigErrors, LineThatIsNotKeyValue) {
  std::string m = error_of("[fpga]\nccus 4\n");
  EXPECT_HAS(m, "configs/x.ini:2:");
  EXPECT_HAS(m, "is not 'key = value'");
  EXPECT_HAS(error_of("[fpga]\n= 4\n"), "no key");
  EXPECT_HAS(error_of("[fpga]\nccus =\n"), "key 'fpga.ccus' has no value; allowed: integer 1..64");
  EXPECT_HAS(error_of("[fpga]\nc cus = 4\n"), "configs/x.ini:2:");
  m = error_of("particles = 5\n");
  EXPECT_HAS(m, "configs/x.ini:1:");
  EXPECT_HAS(m, "before any [section]");
  EXPECT_HAS(m, "scenario.particles");
}

TEST(ConfigFile, MissingFile) {
  try {
    load_config_file("no/such/dir/x.ini");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "cannot open 'no/such/dir/x.ini': No such file or directory");
  }
  try {
    load_config_file(::testing::TempDir());  // a directory: opens, cannot be read
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_HAS(std::string(e.what()), "cannot");
  }
}

TEST(ConfigFile, LoadSetsSourceAndReportsPath) {
  std::string path = write_temp("demvp_cfg_ok.ini", "[fpga]\nccus = 6\n");
  Config c = load_config_file(path);
  EXPECT_EQ(c.source, path);
  EXPECT_EQ(c.fpga.ccus, 6);
  path = write_temp("demvp_cfg_bad.ini", "[fpga]\n\nccus = 6.5\n");
  try {
    load_config_file(path);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_HAS(std::string(e.what()), path + ":3: key 'fpga.ccus' = 6.5 is not an integer");
  }
}

TEST(ConfigOverride, WinsOverFile) {
  std::string path = write_temp("demvp_cfg_ovr.ini", "[fpga]\nccus = 6\n[run]\nsteps = 10\n");
  Config c = load_config_file(path);
  apply_override(c, "fpga.ccus=12");
  apply_override(c, " run.steps = 20 ");
  apply_override(c, "scenario.kind=random");
  EXPECT_EQ(c.fpga.ccus, 12);
  EXPECT_EQ(c.run.steps, 20);
  EXPECT_EQ(c.scenario.kind, ScenarioKind::random);
  apply_override(c, "fpga.ccus=3");  // repeated --set: the last one wins
  EXPECT_EQ(c.fpga.ccus, 3);
  EXPECT_EQ(c.source, path);
}

TEST(ConfigOverride, ErrorsNameTheSetArgument) {
  EXPECT_EQ(override_error("fpga.ccus=0"),
            "--set 'fpga.ccus=0': key 'fpga.ccus' = 0 is out of range; allowed: integer 1..64");
  EXPECT_HAS(override_error("fpga.ccu=4"), "--set 'fpga.ccu=4': unknown key 'fpga.ccu' "
                                           "(did you mean 'fpga.ccus'?)");
  EXPECT_HAS(override_error("fgpa.ccus=4"), "unknown section 'fgpa'");
  EXPECT_HAS(override_error("fgpa.ccus=4"), "did you mean 'fpga.ccus'");
  EXPECT_HAS(override_error("ccus=4"), "has no section");
  EXPECT_HAS(override_error("fpga.ccus"), "expected 'section.key=value'");
  EXPECT_HAS(override_error("fpga.ccus=1e3"), "is not an integer");
  EXPECT_HAS(override_error("physics.gravity=nan"), "is not a finite number");
}

TEST(ConfigOverride, LeavesConfigUnchangedOnError) {
  Config c;
  c.fpga.ccus = 9;
  EXPECT_THROW(apply_override(c, "fpga.ccus=100"), ConfigError);
  EXPECT_EQ(c.fpga.ccus, 9);
}

// Base files (docs/configuration.md, "Base files"): base first, then the file's own keys, then
// --set; each key's origin is the file and line that set it last.
std::string load_error(const std::string& path) {
  try {
    load_config_file(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for " << path;
  return "";
}

TEST(ConfigBase, PrecedenceAndOrigins) {
  const std::string dir = ::testing::TempDir() + "demvp_base/";
  ::mkdir(dir.c_str(), 0755);
  ::mkdir((dir + "sub").c_str(), 0755);
  write_temp("demvp_base/root.ini", "[fpga]\nccus = 6\nslots = 6\n[run]\nsteps = 10\n");
  // A base relative to the including file's directory, which itself has a base.
  write_temp("demvp_base/sub/mid.ini", "# middle\nbase = ../root.ini\n[fpga]\nccus = 8\n");
  const std::string top =
      write_temp("demvp_base/sub/top.ini", "base = mid.ini   # the chain\n\n[run]\nsteps = 20\n");
  Config c = load_config_file(top);
  EXPECT_EQ(c.source, top);
  EXPECT_EQ(c.fpga.ccus, 8);
  EXPECT_EQ(c.fpga.slots, 6);
  EXPECT_EQ(c.run.steps, 20);
  EXPECT_EQ(c.origin.at("fpga.slots"), dir + "sub/../root.ini:3");
  EXPECT_EQ(c.origin.at("fpga.ccus"), dir + "sub/mid.ini:4");
  EXPECT_EQ(c.origin.at("run.steps"), top + ":4");
  EXPECT_EQ(c.origin.count("scenario.kind"), 0u);
  apply_override(c, "fpga.ccus=3");
  EXPECT_EQ(c.fpga.ccus, 3);
  EXPECT_EQ(c.origin.at("fpga.ccus"), "--set 'fpga.ccus=3'");
  // The text with origins names each and reads back to the same configuration.
  const std::string a = print_config_with_origins(c);
  EXPECT_HAS(a, "\nslots = 6");
  EXPECT_HAS(a, "# " + dir + "sub/../root.ini:3\n");
  EXPECT_HAS(a, "# --set 'fpga.ccus=3'\n");
  EXPECT_HAS(a, "\nsteps = 20                          # " + top + ":4\n");
  EXPECT_HAS(a, "\nkind = implosion                    # default\n");
  const Config back = parse_config_text(a, "printed");
  expect_same(back, c);
  EXPECT_EQ(print_config(back).substr(print_config(back).find('\n')),
            print_config(c).substr(print_config(c).find('\n')));
  // A base's key an own key overrides is not a duplicate; a key twice in one file still is.
  const std::string dup = write_temp("demvp_base/dup.ini", "base = root.ini\n[fpga]\nccus = 2\nccus = 3\n");
  EXPECT_HAS(load_error(dup), dup + ":4: duplicate key 'fpga.ccus' (already set on line 3)");
}

TEST(ConfigBase, Refusals) {
  const std::string dir = ::testing::TempDir() + "demvp_base_bad/";
  ::mkdir(dir.c_str(), 0755);
  // Missing.
  std::string f = write_temp("demvp_base_bad/missing.ini", "\nbase = nowhere.ini\n");
  EXPECT_EQ(load_error(f), f + ":2: base 'nowhere.ini': cannot open '" + dir +
                               "nowhere.ini': No such file or directory");
  // A cycle of two, and a file its own base.
  const std::string a = write_temp("demvp_base_bad/a.ini", "base = b.ini\n");
  const std::string b = write_temp("demvp_base_bad/b.ini", "base = ./a.ini\n");
  std::string m = load_error(a);
  EXPECT_HAS(m, b + ":1: base './a.ini' is a cycle (" + a + " -> " + b + " -> " + dir + "./a.ini)");
  EXPECT_HAS(m, "(in the base named at " + a + ":1)");
  f = write_temp("demvp_base_bad/self.ini", "base = self.ini\n");
  EXPECT_HAS(load_error(f), f + ":1: base 'self.ini' is a cycle");
  // The chain's length is bounded.
  for (int i = 0; i < 9; ++i)
    write_temp("demvp_base_bad/c" + std::to_string(i) + ".ini",
               i < 8 ? "base = c" + std::to_string(i + 1) + ".ini\n" : "[fpga]\nccus = 2\n");
  EXPECT_NO_THROW(load_config_file(dir + "c1.ini"));  // c1 .. c8: eight files
  m = load_error(dir + "c0.ini");
  EXPECT_HAS(m, dir + "c7.ini:1: base 'c8.ini' would make a chain of 9 files");
  EXPECT_HAS(m, "allowed: at most 8");
  // Where a base may stand, how often, and in what.
  f = write_temp("demvp_base_bad/late.ini", "[fpga]\nbase = c8.ini\n");
  EXPECT_HAS(load_error(f), f + ":2: 'base = FILE' inside [fpga]; allowed: before the first [section]");
  f = write_temp("demvp_base_bad/two.ini", "base = c8.ini\nbase = c7.ini\n");
  EXPECT_HAS(load_error(f), f + ":2: a second 'base' (the first is on line 1)");
  f = write_temp("demvp_base_bad/empty.ini", "base =\n");
  EXPECT_HAS(load_error(f), f + ":1: 'base' has no file");
  EXPECT_HAS(error_of("base = benchmark.ini\n"), "configs/x.ini:1: 'base = benchmark.ini' in text that is no file");
  // An error in a base names the base's line and where it was named.
  write_temp("demvp_base_bad/badbase.ini", "[fpga]\nccus = 0\n");
  f = write_temp("demvp_base_bad/usesbad.ini", "base = badbase.ini\n");
  EXPECT_EQ(load_error(f), dir + "badbase.ini:2: key 'fpga.ccus' = 0 is out of range; allowed: integer "
                                 "1..64 (in the base named at " + f + ":1)");
}

// Each what-if preset is its base plus the few keys it changes, and validates.
TEST(ConfigBase, WhatIfsAreTheirBasePlusAFewKeys) {
  int presets = 0;
  for (const auto& e : std::filesystem::directory_iterator(DEMVP_SOURCE_DIR "/configs")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("whatif-", 0) != 0) continue;
    ++presets;
    Config c;
    ASSERT_NO_THROW(c = load_config_file(e.path().string())) << name;
    EXPECT_NO_THROW(validate(c)) << name;
    int own = 0, from_bases = 0;
    for (const auto& [key, at] : c.origin) (at.rfind(e.path().string() + ":", 0) == 0 ? own : from_bases)++;
    EXPECT_GE(own, 1) << name;
    EXPECT_LE(own, 10) << name << ": a what-if says what differs from its base";
    EXPECT_GE(from_bases, 1) << name << ": a what-if starts from a base";
  }
  EXPECT_GE(presets, 11);
}

// The key table by name (what the exploration sets and reads settings through).
TEST(ConfigKeys, GetAndSetByKey) {
  const std::vector<std::string> names = config_keys();
  EXPECT_EQ(names.front(), "scenario.kind");
  Config c;
  EXPECT_EQ(key_value(c, "fpga.ccus"), "4");
  EXPECT_EQ(key_value(c, "physics.kn"), "max");
  EXPECT_EQ(key_value(c, "fpga.schedule"), "paper");
  set_key(c, "fpga.ccus", "8", "dem_explore --sweep");
  EXPECT_EQ(c.fpga.ccus, 8);
  EXPECT_EQ(key_value(c, "fpga.ccus"), "8");
  EXPECT_EQ(c.origin.at("fpga.ccus"), "dem_explore --sweep");
  try {
    set_key(c, "fpga.ccus", "0", "here");
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "here: key 'fpga.ccus' = 0 is out of range; allowed: integer 1..64");
  }
  EXPECT_EQ(c.fpga.ccus, 8);  // unchanged on error
  EXPECT_THROW(set_key(c, "fpga.ccu", "2", "here"), ConfigError);
  EXPECT_THROW(set_key(c, "ccus", "2", "here"), ConfigError);
  EXPECT_THROW(key_value(c, "fpga.nope"), ConfigError);
  // Every key read from one configuration and set into another gives the same configuration.
  const Config m = modified_config();
  Config d;
  for (const std::string& k : names) set_key(d, k, key_value(m, k), "copy");
  expect_same(d, m);
}

TEST(ConfigPrint, RoundTripDefaults) {
  const Config d;
  const std::string text = print_config(d);
  Config back = parse_config_text(text, "printed");
  expect_same(back, d);
  const std::string again = print_config(back);
  EXPECT_EQ(again.substr(again.find('\n')), text.substr(text.find('\n')));
}

TEST(ConfigPrint, RoundTripModified) {
  const Config m = modified_config();
  const std::string text = print_config(m);
  Config back = parse_config_text(text, "printed");
  expect_same(back, m);
  // and every field really differs from the default, so the round trip covered each key
  const Config d;
  EXPECT_NE(text.substr(text.find('\n')), print_config(d).substr(print_config(d).find('\n')));
}

TEST(ConfigPrint, FormatAndWords) {
  const std::string text = print_config(Config{});
  EXPECT_HAS(text, "[scenario]\nkind = implosion\n");
  EXPECT_HAS(text, "\nkn = max\n");
  EXPECT_HAS(text, "\ngravity = auto\n");
  EXPECT_HAS(text, "\nsoftware_scale = fit\n");
  EXPECT_HAS(text, "\ndt_fraction = 0.1\n");            // shortest round trip, not 0.1000...01
  EXPECT_HAS(text, "\nfast_clock_hz = 30000000\n");
  EXPECT_HAS(text, "\nkt_ratio = 0.2857142857142857\n");  // 2/7 needs 16 digits
  for (const char* sec : {"[physics]", "[fpga]", "[sram]", "[pci]", "[platform]", "[host]",
                          "[run]"})
    EXPECT_HAS(text, std::string("\n\n") + sec + "\n");
}

TEST(ConfigValidate, DefaultsAndExamplesPass) {
  EXPECT_NO_THROW(validate(Config{}));
  for (const char* f : {"small.ini", "benchmark.ini", "random.ini", "deposit.ini"}) {
    Config c;
    ASSERT_NO_THROW(c = load_config_file(std::string(DEMVP_SOURCE_DIR "/configs/") + f)) << f;
    EXPECT_NO_THROW(validate(c)) << f;
  }
  Config b = load_config_file(DEMVP_SOURCE_DIR "/configs/benchmark.ini");
  EXPECT_EQ(b.scenario.kind, ScenarioKind::implosion);
  EXPECT_EQ(b.scenario.particles, 100000);
  EXPECT_EQ(b.run.steps, 1000);
  EXPECT_TRUE(b.physics.kn_is_max);
}

TEST(ConfigValidate, ColumnThresholds) {
  Config c;
  c.fpga.col_low = 120;
  EXPECT_HAS(validate_error(c), "fpga.col_low = 120 must be < fpga.col_high = 120");
  c = Config{};
  c.fpga.col_high = 129;
  EXPECT_HAS(validate_error(c), "fpga.col_high = 129 must be <= fpga.bram_capacity = 128");
  c = Config{};
  c.fpga.col_target = 121;
  EXPECT_HAS(validate_error(c), "fpga.col_target = 121");
  EXPECT_HAS(validate_error(c), "fpga.col_low..fpga.col_high = 60..120");
  c.source = "configs/y.ini";
  EXPECT_HAS(validate_error(c), "configs/y.ini: ");
}

TEST(ConfigValidate, FixedPointFormats) {
  Config c;
  c.fpga.word_bits = 16;
  c.fpga.pos_frac_bits = 16;
  EXPECT_HAS(validate_error(c), "fpga.pos_frac_bits = 16 must be < fpga.word_bits = 16");
  c = Config{};
  c.fpga.word_bits = 16;
  c.fpga.vel_frac_bits = 16;  // allowed
  EXPECT_NO_THROW(validate(c));
  c.fpga.vel_frac_bits = 25;
  EXPECT_HAS(validate_error(c), "fpga.vel_frac_bits = 25 must be <= fpga.word_bits + 8 = 24");
  c = Config{};
  c.sram.word_bits = 12;
  EXPECT_HAS(validate_error(c), "sram.word_bits = 12 must be a multiple of 8");
}

TEST(ConfigValidate, HeightMustFitThePositionWord) {
  Config c;
  c.fpga.word_bits = 16;
  c.fpga.pos_frac_bits = 9;
  c.scenario.height = 128;  // 128/2 = 64 = 2^(16-1-9): does not fit
  std::string m = validate_error(c);
  EXPECT_HAS(m, "scenario.height = 128");
  EXPECT_HAS(m, "2^(fpga.word_bits-1-fpga.pos_frac_bits) = 2^(16-1-9) = 64 diameters");
  EXPECT_HAS(m, "scenario.height < 128");
  c.scenario.height = 127.9;
  EXPECT_NO_THROW(validate(c));
  c.fpga.pos_frac_bits = 8;  // one fraction bit less doubles the span
  c.scenario.height = 255;
  EXPECT_NO_THROW(validate(c));
}

TEST(ConfigValidate, PaperRecordLimits) {
  Config c;
  EXPECT_EQ(c.fpga.record_layout, RecordLayout::paper);
  EXPECT_EQ(c.fpga.slot_policy, SlotPolicy::sector);
  EXPECT_NO_THROW(validate(c));
  c.fpga.slots = 8;
  std::string m = validate_error(c);
  EXPECT_HAS(m, "fpga.slot_policy = sector");
  EXPECT_HAS(m, "fpga.slots = 6 only");
  c.fpga.slots = 6;
  c.fpga.slot_policy = SlotPolicy::first;
  m = validate_error(c);
  EXPECT_HAS(m, "fpga.record_layout = paper");
  EXPECT_HAS(m, "fpga.slot_policy = sector only");
  c.fpga.record_layout = RecordLayout::full;
  EXPECT_NO_THROW(validate(c));
  c.fpga.record_layout = RecordLayout::paper;
  c.fpga.slot_policy = SlotPolicy::sector;
  c.platform.boards = 100000;
  c.scenario.particles = (int64_t{1} << 24) + 1;  // one more than a 24-bit id names
  m = validate_error(c);
  EXPECT_HAS(m, "scenario.particles = 16777217");
  EXPECT_HAS(m, "allowed: scenario.particles <= 16777216");
}

// The section-5 benchmark's largest assembly fits one board with the paper record (Eq. 9: 481
// column areas of 128 x 34 bytes per 2 MiB bank) and not with the full one; the refusal says
// how many columns and particles fit and which keys to change.
TEST(ConfigValidate, SramCapacityInColumns) {
  Config c;
  c.scenario.height = 21.5;
  c.scenario.spacing = 1.01;
  c.fpga.col_target = 110;
  c.scenario.particles = 200000;
  EXPECT_NO_THROW(validate(c));
  c.scenario.particles = 201000;  // 1915 columns of 105 particles, 4 x 481 - 2 = 1922 areas
  EXPECT_NO_THROW(validate(c));
  c.scenario.particles = 202000;  // 1924 columns
  std::string m = validate_error(c);
  EXPECT_HAS(m, "need about 1924 columns");
  EXPECT_HAS(m, "the SRAM holds 1922");
  EXPECT_HAS(m, "4 * 481 - 2 column areas");
  EXPECT_HAS(m, "about 201810 particles fit");
  EXPECT_HAS(m, "more platform.boards");
  c.scenario.particles = 125000;
  c.fpga.record_layout = RecordLayout::full;
  c.fpga.slot_policy = SlotPolicy::first;
  m = validate_error(c);
  EXPECT_HAS(m, "68 bytes of the full record");
  EXPECT_HAS(m, "the SRAM holds 958");
  c.platform.boards = 2;
  EXPECT_NO_THROW(validate(c));
}

TEST(ConfigValidate, ParticlesMustFitTheDomain) {
  Config c;
  c.scenario.kind = ScenarioKind::random;
  c.scenario.packing = 0.8;
  EXPECT_HAS(validate_error(c), "scenario.packing = 0.8");
  EXPECT_HAS(validate_error(c), "scenario.packing < 0.8");
  c.scenario.kind = ScenarioKind::deposit;
  EXPECT_HAS(validate_error(c), "scenario.packing < 0.8");
  c.scenario.kind = ScenarioKind::implosion;  // packing unused by implosion
  EXPECT_NO_THROW(validate(c));
  c.scenario.height = 1.5;
  c.scenario.spacing = 2;
  EXPECT_HAS(validate_error(c), "less than one lattice row of scenario.spacing = 2");
}

TEST(ConfigDocs, CommittedDocMatchesGenerator) {
  std::ifstream in(DEMVP_SOURCE_DIR "/docs/configuration.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/configuration.md is missing: run "
                     "`build/<dir>/software/gen_config_doc > docs/configuration.md`";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == configuration_doc())
      << "docs/configuration.md is stale: run "
         "`build/<dir>/software/gen_config_doc > docs/configuration.md` and commit it";
}

TEST(ConfigDocs, EveryPrintedKeyIsDocumented) {
  const std::string md = config_reference_markdown();
  std::istringstream in(print_config(Config{}));
  std::string line, section;
  int keys = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.size() - 2);
      EXPECT_HAS(md, "## [" + section + "]");
      continue;
    }
    const std::string key = line.substr(0, line.find(' '));
    EXPECT_HAS(md, "| `" + section + "." + key + "` |");
    ++keys;
  }
  EXPECT_EQ(keys, static_cast<int>(config_keys().size()));
}

}  // namespace
}  // namespace demvp
