// Prints the SRAM record's byte tables (sc_models/engine/sram_record.hpp) as Markdown:
//   build/release/sc_models/sram_record_table [--set section.key=value]... [--layout paper|full]
// Without --layout: the tables of docs/record-layout.md (hw::markdown_tables) at the
// configuration's formats and fpga.slots, the defaults without --set; with it, that layout's
// byte table only.
#include <iostream>
#include <string>
#include <vector>

#include "cli/front_end.hpp"
#include "io/numbers.hpp"
#include "config/config.hpp"
#include "datapath/formats.hpp"
#include "engine/sram_record.hpp"

int main(int argc, char** argv) {
  using namespace demvp;
  namespace po = boost::program_options;
  std::vector<std::string> sets;
  std::string layout;
  const cli::Program program{
      "sram_record_table", "[--set SECTION.KEY=VALUE]... [--layout paper|full]",
      "Prints the SRAM record's byte tables (software/config/record_layout.hpp) as Markdown: without\n"
      "--layout the tables of docs/record-layout.md at the configuration's formats, fpga.slots and\n"
      "scenario.particles,\n"
      "with it that layout's byte table only.",
      {"sram_record_table --set scenario.particles=100000", "sram_record_table --layout paper",
       "sram_record_table --set fpga.slots=10 --set fpga.slot_policy=first --set fpga.record_layout=full --layout full"},
      {},
      false};
  po::options_description desc("options");
  desc.add_options()
      ("set", po::value(&sets)->composing(), "override section.key=value (repeatable)")
      ("layout", po::value(&layout), "paper or full: that layout's byte table only");
  return cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    if (!layout.empty() && layout != "paper" && layout != "full")
      throw cli::UsageError("--layout '" + echo_value(layout) + "': allowed: paper, full");
    Config cfg;
    for (const std::string& s : sets) apply_override(cfg, s);
    validate(cfg);
    const hw::Formats fmt = hw::make_constants(cfg, resolve_physics(cfg, 100, 20)).fmt;
    const uint64_t max_id = static_cast<uint64_t>(cfg.scenario.particles - 1);
    if (layout.empty())
      std::cout << hw::markdown_tables(fmt, cfg.fpga.slots, max_id);
    else
      std::cout << hw::markdown_table(hw::SramRecord(
          layout == "full" ? hw::RecordLayout::full : hw::RecordLayout::paper, fmt, cfg.fpga.slots, max_id));
    return std::cout.flush() ? 0 : 1;
  });
}
