// Control unit (section 4.3.1, Fig. 8; the FSM's source is sc_models/modules/control_fsm.cpp,
// the module's and the registers' sc_models/modules/control_unit.cpp): an explicit FSM that sequences the columns of a step
// through the interface, contact check, force update and movement update units, owns the six
// block-RAM slots, and decides at run time which unit works on which column, under the
// functional engine's ordering rules (docs/architecture.md, "The column schedule"). Two
// schedules (fpga.schedule):
// - paper: fixed-cycle column periods ("it works as fixed-cycles state machines", section 5.2).
//   At a period's start the contact check, force update and movement update units each take
//   their next column; when the movement update unit has finished, the interface unit writes
//   that column back and reads the next column into its slot (sections 4.3.6, 4.3.9); the
//   period ends when every unit is done. The period's length comes out of the units' done
//   signals: max(t(cc), t(force), t(position) + t(interface)) for the service times they charge.
// - dataflow: every unit starts a column as soon as the data it needs is resident and the units
//   it depends on have finished; the interface unit streams beside the others.
// The contact check controller that splits a column's pairs over the n units (section 4.3.9) is
// its own module (sc_models/modules/contact_check_controller.hpp), a child of the control unit.
#pragma once

#include <array>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "modules/compute_units.hpp"
#include "modules/contact_check_controller.hpp"
#include "modules/reg.hpp"

namespace demvp::sc {

class ControlUnit : public FpgaUnit {
 public:
  enum class State : int { idle = 0, prime = 1, stream = 2, drain = 3, step_end = 4, done = 5 };
  static const char* state_name(State s);

  // The host's registers, the map's control unit block (sc_models/modules/board_registers.hpp:
  // CTRL, STEPS, STATUS, STEP), through the register file; one fast-clock cycle per access.
  tlm_utils::simple_target_socket<ControlUnit> t_regs;
  sc_core::sc_out<bool> irq_o;
  sc_core::sc_signal<int> s_state{"s_state", 0};
  sc_core::sc_signal<int> s_step{"s_step", 0};

  // The units the FSM drives (Fig. 3).
  struct Units {
    std::vector<BlockRam*> block_rams;
    std::vector<ContactCheckUnit*> contact_checks;
    ForceUpdateUnit* force_update = nullptr;
    MovementUpdateUnit* movement_update = nullptr;
    InterfaceUnit* interface = nullptr;
    WriteBackUnit* write_back = nullptr;
  };

  SC_HAS_PROCESS(ControlUnit);
  // The board's columns are [first_column, first_column + columns); with owns_step_end the
  // control unit ends the engine's step itself (one board), else the host does at its barrier.
  ControlUnit(sc_core::sc_module_name name, double clock_hz, hw::WorkSource& work,
              Units units, int first_column, int columns, bool owns_step_end,
              Schedule schedule = Schedule::paper);

  State state() const { return m_state; }
  // Asked after every step; true ends the run early (an abort from the host: SIGINT/SIGTERM).
  void set_stop_check(std::function<bool()> f) { m_stop = std::move(f); }
  // Called at every step boundary of a multi-step start, inside the FSM, with the steps done and
  // whether the run stops there: the state is then quiescent (every unit idle, every slot
  // free) and can be checkpointed. The stop check is asked once per step.
  void set_step_hook(std::function<void(int64_t steps_done, bool stopping)> f) { m_step_hook = std::move(f); }
  // The board's work source (FpgaUnit::set_work_source): each step begins and ends it.
  void set_work_source(hw::WorkSource& w) override {
    m_work = &w;
    m_ccc.set_work_source(w);
  }
  // Restart from a checkpoint taken inside a run: the run goes on for `steps` more steps, as
  // STEPS and CTRL's start bit had started it (they were written before the checkpoint was
  // taken), with no register access.
  void resume(uint32_t steps);
  // Statistics and step state for a checkpoint (between steps).
  void checkpoint(Archive& ar) override;
  const sc_core::sc_time& done_time() const { return m_done_time; }
  // Several boards: the step (0-based) in which the board's local column was last written back
  // to SRAM (-1: never), and an event at every write-back, so the host can send an edge column
  // once it is in SRAM.
  int64_t stored_in_step(int local) const {
    return m_store_step.empty() ? -1 : m_store_step[static_cast<size_t>(local)];
  }
  sc_core::sc_event& stored_event() { return m_stored_event; }
  int64_t steps_done() const { return m_steps_done; }
  // The shortest and longest step (zero before the first); kept as a range, not per step, so
  // that a long run's memory stays flat (docs/robustness.md, "Soak").
  sc_core::sc_time step_time_min() const { return m_step_time_min; }
  sc_core::sc_time step_time_max() const { return m_step_time_max; }
  // Time each unit spent waiting for work, by what it waited for (the FSM's view).
  const std::map<std::string, StallLedger>& starvation() const { return m_starve; }
  uint64_t slot_waits() const { return m_slot_waits; }
  Schedule schedule() const { return m_schedule; }
  // Paper schedule: the column periods run, by the unit that finished last in each
  // ("movement_update+interface" when that was the interface unit's job after the movement
  // update): the unit or path that sets the pace.
  const std::map<std::string, uint64_t>& period_ends() const { return m_period_ends; }

 private:
  enum Unit { kContactCheckUnit, kForceUpdateUnit, kMovementUpdateUnit, kInterfaceUnit, kUnits };
  void fsm();  // SC_METHOD: runs whenever a unit is done or the host starts the FPGA
  void begin_step();
  void end_run();
  void dispatch();
  void dispatch_period();
  void start_interface(int column, bool store, int load);
  void collect();
  void account_waits();
  void book_starve(int unit, const char* cause, const sc_core::sc_time& t);
  void set_state(State s);
  void drive_irq();  // SC_METHOD: the only writer of irq_o
  void set_irq(bool level);
  BlockRam* slot_of(int column) const;
  RamSet rams(int unit, int column) const;
  ColumnUnit* column_unit(int unit) const;  // null for the contact check units
  void start_units(std::array<int, kUnits> column, bool periods);
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) { m_regs.b_transport(gp, delay); }
  unsigned transport_dbg(tlm::tlm_generic_payload& gp) { return m_regs.transport_dbg(gp); }
  void write_ctrl(uint32_t v);

  Units m_u;
  const int m_first;        // global index of the board's first column
  const int m_ncols;        // the board's columns
  const bool m_owns_step_end;
  const Schedule m_schedule;
  State m_state = State::idle;
  uint32_t m_reg_steps = 0;  // STEPS (its reset value is the map's)
  bool m_done_flag = false;
  bool m_start_pending = false;
  sc_core::sc_time m_done_time;
  std::function<bool()> m_stop;
  std::function<void(int64_t, bool)> m_step_hook;
  std::vector<int64_t> m_store_step;
  sc_core::sc_event m_stored_event;
  bool m_irq_level = false;
  sc_core::sc_event m_irq_change;
  int64_t m_steps_done = 0;
  sc_core::sc_event m_start;
  ContactCheckController m_ccc;  // section 4.3.9

  // The run in progress (the steps the host's start asked for).
  bool m_running = false;
  uint32_t m_run_steps = 0, m_run_done = 0;
  sc_core::sc_time m_step_start;

  // Per-step schedule state.
  int m_cols = 0;
  std::vector<char> m_loaded, m_cc, m_fu, m_mu, m_stored;
  std::vector<int> m_slot;  // slot index of each resident column, -1 if none
  int m_next_load = 0, m_next_cc = 0, m_next_fu = 0, m_next_mu = 0, m_next_store = 0;
  int m_run[kUnits] = {-1, -1, -1, -1};
  bool m_if_store = false;
  int m_if_load = -1;       // the load column of the interface unit's swap (-1: none)
  // Paper schedule: a period is open; the column each unit took at its start; the interface
  // unit's store (and load) waiting for the movement update unit's end.
  bool m_period = false;
  int m_period_col[kUnits] = {-1, -1, -1, -1};
  int m_store_after_mu = -1, m_load_after_mu = -1;
  bool m_if_followed_mu = false;  // this period's interface job started at the movement unit's end
  int m_last_end = -1;            // the unit whose end was collected last in this period
  std::map<std::string, uint64_t> m_period_ends;
  const char* m_wait_cause[kUnits] = {nullptr, nullptr, nullptr, nullptr};  // string literals
  sc_core::sc_time m_wait_since[kUnits];
  std::map<std::string, StallLedger> m_starve;
  sc_core::sc_time m_step_time_min, m_step_time_max;
  // book_starve's pointers into m_starve, per unit; cleared at every step start.
  struct StarveCache {
    static constexpr int kCauses = 7;
    StallLedger* ledger = nullptr;
    const char* cause[kCauses] = {};
    sc_core::sc_time* slot[kCauses] = {};
    int n = 0;
  };
  StarveCache m_starve_cache[kUnits];
  uint64_t m_slot_waits = 0;

  // The control unit's rows of the map (r_: a register object).
  RegisterBank m_regs{name(), regs::Block::control_unit, period(), 4, 0};
  Register r_ctrl{m_regs, regs::kCtrl};
  Register r_steps{m_regs, regs::kSteps, &m_reg_steps};
  Register r_status{m_regs, regs::kStatus};
  Register r_step{m_regs, regs::kStep};
};

}  // namespace demvp::sc
