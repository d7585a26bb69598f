// Invariants the fuzz targets (tests/fuzz/fuzz_*.cpp) and the regression unit test
// (tests/unit/test_config_hostile.cpp) check on whatever configuration an input produces.
// A violated invariant calls std::abort() after printing why: libFuzzer reports it as a crash
// and keeps the input. Header-only so both the clang++ fuzz build and the g++ unit test use it.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "scenario/scenario.hpp"

namespace demvp::fuzz {

[[noreturn]] inline void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n%s\n", what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

// Largest scenario the checks generate: bigger assemblies are valid but would make each fuzz
// input slow (the generators are linear; random packing is up to ~2000 tries per disc).
constexpr int64_t kGenerateMaxParticles = 400;

// Is `cfg` (as parsed) consistent: validate's verdict, the print/parse round trip, and, when
// it validates, the resolved physics and (for small scenarios) the generated assembly.
inline void check_config(const Config& cfg) {
  // 1. Whatever parses must print, and the printed text must parse back to a config that
  //    prints identically (print_config is the equality: it shows every key).
  const std::string p1 = print_config(cfg);
  Config back;
  try {
    back = parse_config_text(p1, "printed");
  } catch (const ConfigError& e) {
    violated("print_config output does not parse back", std::string(e.what()) + "\n" + p1);
  }
  back.source = cfg.source;
  back.origin = cfg.origin;  // where each key was set: provenance, like the source name
  const std::string p2 = print_config(back);
  if (p1 != p2) violated("print_config round trip differs", p1 + "\n----\n" + p2);
  //    The text with each value's origin (--print-config's) reads back to the same values.
  const std::string annotated = print_config_with_origins(cfg);
  try {
    const std::string p3 = print_config(parse_config_text(annotated, "printed"));
    if (p3.substr(p3.find('\n')) != p1.substr(p1.find('\n')))
      violated("print_config_with_origins reads back to another configuration", annotated + "\n----\n" + p3);
  } catch (const ConfigError& e) {
    violated("print_config_with_origins output does not parse back", std::string(e.what()) + "\n" + annotated);
  }

  // 2. validate must give the same verdict on both.
  std::string v1, v2;
  try { validate(cfg); } catch (const ConfigError& e) { v1 = e.what(); }
  try { validate(back); } catch (const ConfigError& e) { v2 = e.what(); }
  if (v1 != v2) violated("validate differs after the round trip", v1 + "\n----\n" + v2);
  if (!v1.empty()) {
    if (v1.find(cfg.source) != 0) violated("validate's error does not name the source", v1);
    return;
  }

  // 3. A validated configuration resolves to finite, positive physics.
  const double kn = cfg.physics.kn_is_max ? max_stiffness(cfg) : cfg.physics.kn;
  const double dt = cfg.physics.dt_fraction * std::sqrt(cfg.physics.mass / kn);
  if (!(kn > 0) || !std::isfinite(kn) || !(dt > 0) || !std::isfinite(dt))
    violated("validate accepted a non-finite stiffness or time step",
             "kn = " + std::to_string(kn) + ", dt = " + std::to_string(dt) + "\n" + p1);
  if (cfg.scenario.particles > kGenerateMaxParticles) return;

  // 4. Small scenarios are generated: either a ConfigError, or every disc inside the domain,
  //    finite, ids 0..N-1, and (random / deposit) no two discs overlapping.
  Assembly a;
  try {
    a = generate(cfg);
  } catch (const ConfigError& e) {
    if (std::string(e.what()).find(cfg.source) != 0)
      violated("generate's error does not name the source", e.what());
    return;
  }
  const double r = cfg.physics.radius, w = a.domain.width, h = a.domain.height;
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h))
    violated("generated domain is not positive and finite", p1);
  if (a.particles.size() != static_cast<size_t>(cfg.scenario.particles))
    violated("generated the wrong number of particles", p1);
  const double eps = 1e-9 * (w + h);
  for (size_t i = 0; i < a.particles.size(); ++i) {
    const ParticleInit& q = a.particles[i];
    if (q.id != i) violated("generated ids are not 0..N-1 in order", p1);
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.vx) ||
        !std::isfinite(q.vy) || !std::isfinite(q.omega))
      violated("generated a non-finite particle", p1);
    if (q.x < r - eps || q.x > w - r + eps || q.y < r - eps || q.y > h - r + eps)
      violated("generated a disc outside the domain",
               "id " + std::to_string(i) + " at (" + std::to_string(q.x) + ", " +
                   std::to_string(q.y) + ") in " + std::to_string(w) + " x " +
                   std::to_string(h) + "\n" + p1);
  }
  if (cfg.scenario.kind != ScenarioKind::implosion) {
    const double d2 = 4 * r * r * (1 - 1e-12);
    for (size_t i = 0; i < a.particles.size(); ++i)
      for (size_t j = i + 1; j < a.particles.size(); ++j) {
        const double dx = a.particles[i].x - a.particles[j].x;
        const double dy = a.particles[i].y - a.particles[j].y;
        if (dx * dx + dy * dy < d2)
          violated("generated overlapping discs",
                   std::to_string(i) + " and " + std::to_string(j) + "\n" + p1);
      }
  }
}

// The file fuzz target: the input is an initialisation file.
inline void check_config_text(const std::string& text) {
  Config cfg;
  try {
    cfg = parse_config_text(text, "fuzz.ini");
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz.ini:", 0) != 0) violated("parse error does not name file:line", m);
    return;
  }
  check_config(cfg);
}

// The --set fuzz target: the input is a list of assignments, one a line, applied in order to
// the defaults. A refused assignment must leave the configuration unchanged.
inline void check_overrides(const std::string& text) {
  Config cfg;
  size_t pos = 0;
  int applied = 0;
  while (pos <= text.size() && applied < 64) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const std::string line = text.substr(pos, eol - pos);
    pos = eol + 1;
    const std::string before = print_config(cfg);
    try {
      apply_override(cfg, line);
      ++applied;
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      if (m.rfind("--set '", 0) != 0) violated("--set error does not name the argument", m);
      if (print_config(cfg) != before)
        violated("a refused --set changed the configuration", line);
    }
  }
  check_config(cfg);
}

}  // namespace demvp::fuzz
