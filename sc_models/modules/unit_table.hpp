// The FPGA's units (section 4.3, Fig. 3) in one table: per unit its name, its clock, how many
// the board has, what the control unit's FSM does with it, the block RAMs it takes, the stalls
// it may book, its trace signals and its report figures, and how it is built. The board builds
// its units from this table (sc_models/modules/board.cpp) and checkpoints them in its order; the
// FSM takes its unit names, its wait causes, the block RAMs of each start and the order of its
// starts from it (sc_models/modules/control_unit.cpp); the report's per-unit blocks
// (platform/top/report.cpp) and the tracers' signals (platform/outputs/signal_tracer.cpp) list
// what it lists, in its order. docs/architecture.md, "Adding a unit, changing a unit's timing".
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/params/fpga.hpp"
#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"
#include "modules/compute_units.hpp"

namespace demvp::sc {

// What the control unit's FSM (section 4.3.1) does with a unit: it dispatches the contact check
// (through its controller, section 4.3.9), force update, movement update and interface units;
// the write back unit is the shared resource the others post to; a unit with no role is built,
// traced, reported and checkpointed but not dispatched.
enum class FsmRole { contact_check, force_update, movement_update, interface, write_back, none };
enum class UnitClock { fast, slow };  // fpga.fast_clock_hz, fpga.slow_clock_hz
double clock_hz(const FpgaConfig& f, UnitClock c);

// What a unit's constructor may use.
struct UnitContext {
  const FpgaConfig& fpga;
  hw::ColumnEngine& engine;
  const hw::SramRecord& record;
  std::vector<SramBank*> banks;
  std::vector<BlockRam*> slots;  // the six block RAMs (section 4.3.8)
  InterfaceUnit::BankMap bank_of;
  WriteBackUnit* write_back = nullptr;  // set once the write back unit is built
};

// One signal of a unit for the tracers: <board>.<unit>.<leaf>.
struct UnitSignal {
  std::string leaf;
  const sc_core::sc_signal_in_if<bool>* b = nullptr;
  const sc_core::sc_signal_in_if<int>* i = nullptr;
  int bits = 1;
};

// A count of the unit's own in its report block, besides the figures every unit has.
struct UnitFigure {
  std::string name;
  uint64_t value = 0;
};

struct UnitSpec {
  std::string name;    // the report's key and the VCD's scope ("force_update_unit"); replicas + index
  std::string module;  // the SystemC module's name under the board ("ccu" -> ccu0, ccu1, ...)
  std::string section;  // where the paper describes it
  UnitClock clock = UnitClock::fast;
  std::function<int(const FpgaConfig&)> replicas;  // how many (empty: one)
  FsmRole role = FsmRole::none;
  // The FSM's name of the unit: its waits are "waiting_for_<unit>" of the units that wait for it,
  // its own waits are booked under it, and it names the column periods it ends (paper schedule).
  std::string fsm_name;
  std::vector<int> bram_columns;  // the block RAMs of a job on column k: k + each (in slot order)
  int start_rank = -1;  // the FSM starts the units it starts at one instant in this order (the
                        // write back's priority among jobs posted then, the order of port claims)
  std::vector<std::string> stall_causes;  // what it may book in its own stall ledger
  bool built_first = false;   // the units after it post their results to it (the write back)
  bool binding_candidate = true;  // may be the report's busiest unit (replica 0 stands for all)
  std::function<std::unique_ptr<FpgaUnit>(const UnitContext&, const std::string& module, double clock_hz)> make;
  std::function<void(FpgaUnit&, std::vector<UnitSignal>&)> signals;  // beyond busy and column
  std::function<std::vector<UnitFigure>(const FpgaUnit&)> figures;   // its report block's own counts
  int count(const FpgaConfig& f) const { return replicas ? replicas(f) : 1; }
};

// The FPGA's units, in the order the board builds the others after the built_first ones, checkpoints,
// reports and traces them.
const std::vector<UnitSpec>& unit_table();
// Appends a unit to the table (before the first board is built): a test-only unit
// (tests/sc/test_unit_table_extra.cpp).
void register_unit(UnitSpec spec);
// The unit with the given FSM role (one each of the first five roles).
const UnitSpec& unit_with_role(FsmRole role);

}  // namespace demvp::sc
