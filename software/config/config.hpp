// The run's initialisation file (paper section 4.2: "the software reads an initialisation file
// where the system data is stored"). One struct of the sections' parameter structs, one key table
// (config.cpp, made of the params headers' declarations) from which the parser, --print-config and
// docs/configuration.md are all produced, so they cannot drift.
// The bottom layer of the project: software/config includes nothing of the project but itself
// (software/CMakeLists.txt compiles it so that any other include fails).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "config/params/fpga.hpp"
#include "config/params/host.hpp"
#include "config/params/param.hpp"
#include "config/params/pci.hpp"
#include "config/params/physics.hpp"
#include "config/params/platform.hpp"
#include "config/params/run.hpp"
#include "config/params/scenario.hpp"
#include "config/params/sram.hpp"

namespace demvp {

// The sections of the file, each a parameter struct declared with its key table in its params
// header (config/params/*.hpp); the modules take these structs, never Config.
struct Config {
  ScenarioConfig scenario;
  PhysicsConfig physics;
  FpgaConfig fpga;
  SramConfig sram;
  PciConfig pci;
  PlatformConfig platform;
  HostConfig host;
  RunConfig run;
  std::string source = "<defaults>";  // file the config came from, for messages
  // Where each key that is not a default was set: "FILE:LINE" of the file or of the base that set
  // it last, or "--set '...'" (a checkpoint's configuration reads as FILE:LINE of the
  // checkpoint). Cross-key errors and print_config_with_origins name it.
  std::map<std::string, std::string> origin;
};

// The largest normal stiffness the fixed-point datapath allows (docs/fixed-point.md), the value
// physics.kn = max stands for: at the benchmark's initial speed v, one time step
// dt = f sqrt(m/kn) must move a disc by at least q = fpga.min_step_lsb LSB of position, so that
// the movement update's rounding loses at most 1/q of a step's motion per axis (q = 1 is the
// hard limit: beyond it a disc at the benchmark speed does not move at all), so
//   v f sqrt(m / kn) >= q d 2^-F   =>   kn <= m (v f 2^F / (q d))^2.
// A function of the configuration alone; common/physics.hpp's resolve_physics uses it.
double max_stiffness(const Config& cfg);

// Bytes of one particle's SRAM record in fpga.record_layout's layout for this configuration:
// record_layout_table(c).bytes (config/record_layout.hpp).
int sram_record_bytes(const Config& c);
// A user's value as it goes into a message: control bytes escaped (\xNN), at most 80 characters.
std::string echo_value(const std::string& text);
// Levenshtein distance, for the nearest-name suggestions of unknown keys and options.
size_t edit_distance(const std::string& a, const std::string& b);

// Parses an INI-style file ("[section]", "key = value", '#' comments). A `base = FILE` line
// before the first [section] reads FILE (relative to this file's directory) first, this file's
// keys then overriding it; a base may name its own base, at most eight files in a chain, no
// cycle (docs/configuration.md, "Base files"). Throws ConfigError naming file and line.
Config load_config_file(const std::string& path);
// Parses text as if it were a file called `name` (no base: the text has no directory).
Config parse_config_text(const std::string& text, const std::string& name);
// Applies one "section.key=value" override (command line --set): set_key with the assignment as
// its origin. Throws ConfigError.
void apply_override(Config& cfg, const std::string& assignment);
// The key table by name, for whatever sets or reads a setting by its key (the exploration):
// every key's "section.key" in table order; the value of one as print_config writes it ("4",
// "max", "dataflow"); and one set from text through the table's parser and range check, its
// origin `where` (what the messages name). Unknown keys and bad values throw ConfigError naming
// where, the key and what is allowed; set_key leaves cfg unchanged then.
std::vector<std::string> config_keys();
std::string key_value(const Config& cfg, const std::string& key);
void set_key(Config& cfg, const std::string& key, const std::string& value, const std::string& where);
// Cross-key checks (particles fit the domain and the SRAM, thresholds ordered...). Throws.
void validate(const Config& cfg);
// The fully resolved configuration in the file's own format; reading it back gives the same run.
std::string print_config(const Config& cfg);
// The same with each value's origin in a trailing comment (`# configs/benchmark.ini:29`,
// `# --set 'fpga.ccus=8'`, `# default`): what dem_platform --print-config shows. Reading it back
// gives the same configuration as print_config's text.
std::string print_config_with_origins(const Config& cfg);
// Markdown table of every key: default, unit, allowed range, description.
std::string config_reference_markdown();
// The whole of docs/configuration.md: an introduction followed by config_reference_markdown().
// tools/gen_config_doc prints it; a unit test checks the committed file still equals it.
std::string configuration_doc();

}  // namespace demvp
