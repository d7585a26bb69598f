// The SRAM's contents from the command line (docs/robustness.md, "Faults in the data path"):
// --inject-fault flips one stored bit at a step boundary, --dump-sram prints stored records
// decoded. Both are checked against the configuration before the run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "engine/sram_record.hpp"
#include "outputs/json.hpp"
#include "top/top.hpp"

namespace demvp {

// "bank=B,offset=O,bit=K,step=S[,board=N]": bank B of board N (0), byte O, bit K (0..7), after
// S steps (1 <= S < run.steps); or "bram=S,offset=O,bit=K,step=N[,board=N]": block-RAM slot S
// (0..5), byte O of its contents in the paper's record layout, bit K, when a column is loaded
// into it in step N (1 <= N <= run.steps). Throws ConfigError naming the option, the key and its
// range.
// Each key once, decimal numbers (software/io/numbers.hpp). On a restart from step
// `start_step` a fault must fall in the steps the run simulates (a later step).
FaultInjector::Fault parse_fault(const std::string& text, const Config& cfg, int64_t start_step = 0);

// "[N.]B:OFFSET:LEN": LEN bytes (1..65536) of bank B of board N (0) from byte OFFSET.
struct SramDump {
  int board = 0, bank = 0;
  uint64_t offset = 0, bytes = 0;
};
SramDump parse_dump(const std::string& text, const Config& cfg);
// "B:K" (--dump-column): column K of board B (the board that computes it), read after the run.
struct ColumnDump {
  int board = 0, column = 0;
};
ColumnDump parse_column_dump(const std::string& text, const Config& cfg);
// Throws ConfigError unless the built platform has column K and board B computes it.
void check_column_dump(PlatformTop& top, const ColumnDump& d);
// Column K's records in board B's SRAM, decoded in the run's record layout, with the bank and
// byte offset of its area (throws ConfigError when board B does not compute column K).
std::string dump_column(PlatformTop& top, const ColumnDump& d);
// The bytes in hex, 16 a line, then every whole record of the column area the range lies in
// that the range covers, decoded in the run's record layout; after the run (the host holds the
// banks again).
std::string dump_sram(PlatformTop& top, const SramDump& d);
// Where a fault landed: the column, the record, its id and the field, or "outside every record".
std::string describe_fault(PlatformTop& top, const FaultInjector::Fault& f);
// The field of the SRAM record layout (the record's field table, engine/sram_record.hpp) a
// landed SRAM or exchange fault's bit lies in, and the bit within it; null for padding, a
// block-RAM fault or a fault that hit no record.
const hw::SramRecord::Field* fault_field(PlatformTop& top, const FaultInjector::Fault& f, int& bit);
// The report's entry of a fault (docs/robustness.md, "Faults in the data path"): what, where,
// when, whether it was injected, the column, record, particle and field it hit, whether the
// hardware read the flipped bit before overwriting it, and the summary's line.
Json fault_json(PlatformTop& top, const FaultInjector::Fault& f);

}  // namespace demvp
