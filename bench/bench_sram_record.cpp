// Benchmark (not a test): ns per record of SramRecord's pack and unpack (sc_models/engine/
// sram_record.hpp) over a real engine state, beside the engine's own ns per particle-step on
// that state, one core, in one run (the ratio is the figure to quote).
//
// Usage: bench_sram_record [--particles N] [--steps S] [--set section.key=value]... [--repeat N]
//   The default scenario (the section-5 implosion) with N particles, run for S
//   steps so that the records carry contacts; then every column is packed into and unpacked from
//   one buffer, N times (best and median reported), for the paper and the full layout at the
//   configuration's formats (the paper layout only with six slots). The engine's time for 20 more
//   steps gives the ns/particle-step beside it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli/front_end.hpp"
#include "io/numbers.hpp"
#include "config/config.hpp"
#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"
#include "scenario/scenario.hpp"

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace demvp;
  namespace po = boost::program_options;
  std::vector<std::string> sets;
  int repeat = 5;
  int64_t n = 20000, steps = 200;
  const cli::Program program{
      "bench_sram_record", "[--particles N] [--steps S] [--set SECTION.KEY=VALUE]... [--repeat N]",
      "Benchmark: ns per record of the SRAM record's pack and unpack over a real engine state, beside\n"
      "the engine's ns per particle-step on that state, one core (docs/record-layout.md).",
      {"bench_sram_record --particles 20000 --steps 200 --repeat 9"},
      {},
      false};
  po::options_description desc("options");
  desc.add_options()
      ("particles", demvp::io::integer_value(&n, 2, 20000000, "--particles"), "scenario.particles (default 20000)")
      ("steps", demvp::io::integer_value(&steps, 0, 100000000, "--steps"), "steps run before the timing, so that records carry contacts (default 200)")
      ("set", po::value(&sets)->composing(), "override section.key=value (repeatable)")
      ("repeat", demvp::io::integer_value(&repeat, 1, 1000, "--repeat"), "pack and unpack N times; best and median (default 5)");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    if (n < 1 || steps < 0 || repeat < 1)
      throw cli::UsageError("--particles >= 1, --steps >= 0 and --repeat >= 1 are allowed");
    Config cfg;
    for (const std::string& s : sets) apply_override(cfg, s);
    cfg.scenario.particles = n;
    validate(cfg);
    const Assembly a = generate(cfg);
    hw::ColumnEngine e(cfg, a);
    e.run(steps);
    const double t0 = now();
    e.run(20);
    const double engine_ns = (now() - t0) * 1e9 / (20.0 * static_cast<double>(e.particles()));
    size_t records = 0, in_use = 0, max_col = 0;  // the state the layouts are timed on
    for (int k = 0; k < e.columns(); ++k) {
      records += e.column(k).size();
      max_col = std::max(max_col, e.column(k).size());
      for (const hw::Record& r : e.column(k))
        for (const hw::Slot& s : r.slots) in_use += s.state != hw::SlotState::empty;
    }
    std::printf("engine: %zu records in %d columns, %.2f slots in use per record, "
                "%.1f ns/particle-step\n",
                records, e.columns(), static_cast<double>(in_use) / static_cast<double>(records),
                engine_ns);
    std::vector<hw::RecordLayout> layouts = {hw::RecordLayout::full};
    const hw::Formats& fmt = e.constants().fmt;
    if (cfg.fpga.slots == 6) layouts.insert(layouts.begin(), hw::RecordLayout::paper);
    for (hw::RecordLayout lay : layouts) {
      const hw::SramRecord L(lay, fmt, cfg.fpga.slots, e.max_id());
      std::vector<std::vector<hw::Record>> cols(static_cast<size_t>(e.columns()));
      for (int k = 0; k < e.columns(); ++k) cols[static_cast<size_t>(k)] = e.column(k);
      std::vector<uint8_t> buf(max_col * L.bytes());
      std::vector<hw::Record> back;
      back.reserve(max_col);
      std::vector<double> tp, tu, tc;
      uint64_t check = 0;
      for (int rep = 0; rep < repeat; ++rep) {
        double pack = 0, unpack = 0, copy = 0;
        for (const std::vector<hw::Record>& c : cols) {
          const double a0 = now();
          L.pack_column(c.data(), c.size(), buf.data());
          const double a1 = now();
          L.unpack_column(buf.data(), c.size(), back);
          const double a2 = now();
          std::copy(c.begin(), c.end(), back.begin());  // the records as they are, for scale
          const double a3 = now();
          pack += a1 - a0;
          unpack += a2 - a1;
          copy += a3 - a2;
          check += buf[0] + static_cast<uint64_t>(back.empty() ? 0 : back[0].x);
        }
        const double per = 1e9 / static_cast<double>(records);
        tp.push_back(pack * per);
        tu.push_back(unpack * per);
        tc.push_back(copy * per);
      }
      std::printf("%s layout (%d-bit words, %d slots, %zu bytes; Record is %zu bytes): "
                  "pack %.1f ns/record (best %.1f), unpack %.1f ns/record (best %.1f), "
                  "copy of the Record %.1f ns; pack + unpack = %.1f%% of an engine "
                  "particle-step [check %llu]\n",
                  hw::to_string(lay), fmt.w, cfg.fpga.slots, L.bytes(), sizeof(hw::Record),
                  median(tp), *std::min_element(tp.begin(), tp.end()), median(tu),
                  *std::min_element(tu.begin(), tu.end()), median(tc),
                  100.0 * (median(tp) + median(tu)) / engine_ns,
                  static_cast<unsigned long long>(check % 1000));
    }
    return 0;
  });
}
