// Writes the parameters of one RTL unit for a configuration, as Verilator options (-GNAME=value,
// one a line) or as a Yosys script's `chparam` arguments: the formats, the rounding modes and
// the constants its constant-coefficient multipliers hold (hw::make_constants). The units are
// synthesised per configuration, as the paper's KCMs are.
//   rtl_params --config FILE --unit ccu|fu|mu [--yosys] --out FILE
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "rtl_constants.hpp"

using namespace demvp;

int main(int argc, char** argv) {
  std::string config, unit, out;
  bool yosys = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) config = argv[++i];
    else if (a == "--unit" && i + 1 < argc) unit = argv[++i];
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--yosys") yosys = true;
    else {
      std::cerr << "rtl_params: unknown argument '" << a
                << "' (usage: rtl_params --config FILE --unit ccu|fu|mu [--yosys] --out FILE)\n";
      return 2;
    }
  }
  if (config.empty() || out.empty() || (unit != "ccu" && unit != "fu" && unit != "mu")) {
    std::cerr << "rtl_params: usage: rtl_params --config FILE --unit ccu|fu|mu [--yosys] --out FILE\n";
    return 2;
  }
  try {
    const hw::Constants k = rtl::constants_of(config);
    std::vector<std::pair<std::string, long long>> p;
    p.emplace_back("W", k.fmt.w);
    p.emplace_back("PF", k.fmt.pos.f);
    if (k.fmt.pos.w != k.fmt.w || k.fmt.vel.w != k.fmt.w || k.fmt.nrm.w != k.fmt.w ||
        k.fmt.nrm.f != k.fmt.w - 2 || k.diameter != (1LL << k.fmt.pos.f))
      throw std::runtime_error("the RTL takes one word length for every format and 2R = 2^pos.f");
    auto kcm = [&](const char* name, const fx::Kcm& c) {
      if (c.raw < 0) throw std::runtime_error(std::string("the RTL's KCMs take constants >= 0; ") + name + " is negative");
      p.emplace_back(std::string(name) + "_RAW", c.raw);
      p.emplace_back(std::string(name) + "_F", c.f);
    };
    if (unit != "ccu") {
      p.emplace_back("VF", k.fmt.vel.f);
      p.emplace_back("PROD_MODE", rtl::mode_number(k.fmt.prod));
    }
    if (unit == "fu") {
      int lut_bits = 0;
      while ((size_t{1} << lut_bits) < k.lut.size()) ++lut_bits;
      p.emplace_back("LUT_BITS", lut_bits);
      kcm("KN", k.kn);
      kcm("KT", k.kt);
      kcm("CN", k.cn);
      kcm("CT", k.ct);
      kcm("MU", k.mu);
    }
    if (unit == "mu") {
      p.emplace_back("MOVE_MODE", rtl::mode_number(k.fmt.move));
      kcm("ALPHA", k.alpha);
      kcm("O2A", k.omega_to_angle);
      p.emplace_back("GRAVITY", k.gravity);
    }
    std::ofstream f(out, std::ios::trunc);
    for (const auto& [name, v] : p) {
      if (yosys) f << " -set " << name << " " << v;
      else f << "-G" << name << "=" << v << "\n";
    }
    if (yosys) f << "\n";
    f.close();
    if (!f) throw std::runtime_error("cannot write '" + out + "'");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "rtl_params: " << e.what() << "\n";
    return 1;
  }
}
