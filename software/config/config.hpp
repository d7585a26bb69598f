// The run's initialisation file (paper section 4.2: "the software reads an initialisation file
// where the system data is stored"). One struct, one key table (config.cpp) from which the
// parser, --print-config and docs/configuration.md are all produced, so they cannot drift.
// The bottom layer of the project: software/config includes nothing of the project but itself
// (software/CMakeLists.txt compiles it so that any other include fails).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace demvp {

// Any bad input: names the file, line, key and what is allowed. what() is the whole message.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ScenarioKind { implosion, random, deposit };
enum class WallKind { spring, reflect };
enum class OverflowPolicy { drop, abort };
enum class Rounding { zero, nearest, floor };  // movement-update position rounding
// The control unit's column schedule (docs/architecture.md, "The column schedule").
enum class Schedule { paper, dataflow };
// Pairs the contact check unit steps through in a column (section 4.3.2, docs/hardware-rules.md).
enum class CcPairs { ordered, unordered };
// Which neighbour slot a bounding-box candidate takes (section 4.3.2; docs/hardware-rules.md):
// first = the first free one, refused when all are in use; nearest = the same, but a candidate
// finding all in use displaces the farthest pair if it is nearer; sector = the slot of its
// direction sector (six 60-degree sectors), the nearer of two candidates keeping a sector.
enum class SlotPolicy { first, nearest, sector };
// Path of the edge columns between boards (section 6.1, Eq. 6): through host memory, or
// board to board.
enum class ExchangePath { host, peer };
// The SRAM record's byte layout (config/record_layout.hpp, docs/record-layout.md): full carries
// every field of the engine's record; paper is the paper's 17 16-bit items (section 6.1).
enum class RecordLayout { full, paper };

struct ScenarioConfig {
  ScenarioKind kind = ScenarioKind::implosion;
  int64_t particles = 5000;
  uint64_t seed = 1;
  double height = 40;      // domain height in disc diameters
  double spacing = 1.01;   // lattice spacing (implosion) in diameters
  double speed = 1.0;      // initial speed, m/s (implosion: towards the centre)
  double packing = 0.6;    // random / deposit: area fraction of the packing
};

struct PhysicsConfig {
  double radius = 0.5;       // m, all discs equal (paper section 2.2)
  double mass = 1.0;         // kg
  double kn = 0;             // N/m normal stiffness; 0 = "max": the 16-bit limit (docs/fixed-point.md)
  bool kn_is_max = true;     // true when the file says kn = max
  double kt_ratio = 2.0 / 7.0;  // shear stiffness / normal stiffness
  double friction = 0.5;     // Coulomb coefficient mu
  double local_damping = 0.1;   // Cundall local damping alpha, 0 allowed
  double gamma_n = 0.0;      // viscous normal contact damping, N s/m
  double gamma_t_ratio = 0.5;   // viscous tangential damping / gamma_n
  double dt_fraction = 0.1;  // dt = dt_fraction * sqrt(m / kn)
  double gravity = 0.0;      // m/s^2, acting in -y
  bool gravity_is_auto = true;  // "auto": 9.81 for deposit, 0 otherwise
  WallKind walls = WallKind::spring;
};

struct FpgaConfig {
  int ccus = 4;                      // contact check units in parallel (section 4.3.9)
  double fast_clock_hz = 30e6;       // control, CCU, write back, interface (section 5.1)
  double slow_clock_hz = 7.5e6;      // force update, movement update
  int bram_capacity = 128;           // particles per block-RAM column slot (section 4.3.9)
  int col_high = 120;                // adaptive boundary: contract a column above this count
  int col_low = 60;                  // adaptive boundary: expand a column below this count
  int col_target = 100;              // particles per column when the host lays out columns
  double col_min_width = 2.0;        // diameters; narrower columns would miss contacts
  int slots = 6;                     // neighbour slots per particle (section 4.3.2)
  SlotPolicy slot_policy = SlotPolicy::sector;  // the slot a candidate takes
  OverflowPolicy overflow = OverflowPolicy::drop;
  CcPairs cc_pairs = CcPairs::ordered;  // ordered: M^2 pairs per column (section 4.3.2); unordered: M(M-1)/2
  int word_bits = 16;                // datapath word length
  int pos_frac_bits = 10;            // fraction bits of positions, in diameters (y: +-32 d)
  int vel_frac_bits = 18;            // fraction bits of velocities/forces, in diameters per step
  int lut_bits = 10;                 // address bits of the distance look-up table
  Rounding movement_rounding = Rounding::zero;
  int min_step_lsb = 8;              // kn = max: LSB of motion per step at the benchmark speed
  int ccu_pipeline_depth = 3;        // fast-clock cycles
  int fu_pipeline_depth = 16;        // slow-clock cycles (Fig. 5 stages)
  int mu_pipeline_depth = 8;         // slow-clock cycles (Fig. 6 stages)
  double mu_cycles_per_particle = 6; // slow-clock cycles per particle, Eq. 8's 6M term
  RecordLayout record_layout = RecordLayout::paper;  // SRAM record (docs/record-layout.md)
  int wb_cycles_per_particle = 2;    // fast-clock cycles: two 256-bit BRAM entries per particle
  Schedule schedule = Schedule::paper;  // fixed-cycle column periods (section 5.2, Fig. 8)
};

struct SramConfig {
  int banks = 4;
  int64_t bank_bytes = 2 * 1024 * 1024;
  int word_bits = 32;
  double access_ns = 33.3;  // one 32-bit word, either side
};

struct PciConfig {
  double bus_bandwidth = 12e6;   // B/s sustained payload throughput of the shared bus
  double dma_bandwidth = 12e6;   // B/s cap of one board's DMA engine
  double transaction_overhead = 2e-6;  // s per transaction (arbitration, set-up)
  int burst_bytes = 4096;        // largest transaction; longer transfers are split
  double bridge_latency_ns = 250;  // per transaction through a board's PCI-PCI bridge (section 4.1)
};

struct PlatformConfig {
  int boards = 1;
  ExchangePath exchange = ExchangePath::host;  // edge columns through host memory (Eq. 6)
};

struct HostConfig {
  double cpu_hz = 1e9;  // Pentium III
  // Software cost model: cycles per arithmetic operation of Tables 1-3, one scale fitted to the
  // paper's single software figure (3120 s, 100,000 particles, 1000 steps).
  double cycles_add = 1, cycles_mul = 1, cycles_div = 20, cycles_sqrt = 20;
  double software_scale = 0;  // 0 = "fit": fitted at start-up (docs/host-cost-model.md)
  double interrupt_latency = 10e-6;  // s, driver wake-up after the done interrupt
};

struct RunConfig {
  int64_t steps = 100;
};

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
