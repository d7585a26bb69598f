#include "modules/unit_table.hpp"

#include <stdexcept>

namespace demvp::sc {

double clock_hz(const FpgaConfig& f, UnitClock c) { return c == UnitClock::fast ? f.fast_clock_hz : f.slow_clock_hz; }

namespace {

std::vector<UnitSpec> fpga_units() {
  std::vector<UnitSpec> t;
  {
    UnitSpec u;
    u.name = "contact_check_unit";
    u.module = "ccu";
    u.section = "section 4.3.2; pairs split by the controller, section 4.3.9";
    u.clock = UnitClock::fast;
    u.replicas = [](const FpgaConfig& f) { return f.ccus; };
    u.role = FsmRole::contact_check;
    u.fsm_name = "contact_check";
    u.bram_columns = {0, 1};
    u.start_rank = 2;
    u.stall_causes = {"bram_port", "write_back"};
    u.make = [](const UnitContext& c, const std::string& m, double hz) -> std::unique_ptr<FpgaUnit> {
      return std::make_unique<ContactCheckUnit>(m.c_str(), hz, c.fpga.ccu_pipeline_depth);
    };
    t.push_back(u);
  }
  {
    UnitSpec u;
    u.name = u.module = "force_update_unit";
    u.section = "section 4.3.3, Fig. 5";
    u.clock = UnitClock::slow;
    u.role = FsmRole::force_update;
    u.fsm_name = "force_update";
    u.bram_columns = {-1, 0, 1};
    u.start_rank = 1;
    u.stall_causes = {"bram_port", "write_back"};
    u.make = [](const UnitContext& c, const std::string& m, double hz) -> std::unique_ptr<FpgaUnit> {
      const FpgaConfig& f = c.fpga;
      return std::make_unique<ForceUpdateUnit>(m.c_str(), hz, f.fu_pipeline_depth, f.wb_cycles_per_particle,
                                               c.engine, *c.write_back);
    };
    t.push_back(u);
  }
  {
    UnitSpec u;
    u.name = u.module = "movement_update_unit";
    u.section = "section 4.3.4, Fig. 6, Eq. 8";
    u.clock = UnitClock::slow;
    u.role = FsmRole::movement_update;
    u.fsm_name = "movement_update";
    u.bram_columns = {0};
    u.start_rank = 0;
    u.stall_causes = {"bram_port", "write_back"};
    u.make = [](const UnitContext& c, const std::string& m, double hz) -> std::unique_ptr<FpgaUnit> {
      const FpgaConfig& f = c.fpga;
      return std::make_unique<MovementUpdateUnit>(m.c_str(), hz, f.mu_cycles_per_particle, f.mu_pipeline_depth,
                                                  c.engine, *c.write_back);
    };
    t.push_back(u);
  }
  {
    UnitSpec u;
    u.name = u.module = "interface_unit";
    u.section = "section 4.3.6";
    u.clock = UnitClock::fast;
    u.role = FsmRole::interface;
    u.fsm_name = "interface";
    u.bram_columns = {0};  // both ports of the slot for a swap (the FSM's start_interface)
    u.start_rank = 3;
    u.stall_causes = {"bram_port", "sram_bank"};
    u.make = [](const UnitContext& c, const std::string& m, double hz) -> std::unique_ptr<FpgaUnit> {
      return std::make_unique<InterfaceUnit>(m.c_str(), hz, c.record, c.engine, c.banks, c.bank_of);
    };
    t.push_back(u);
  }
  {
    UnitSpec u;
    u.name = u.module = "write_back_unit";
    u.section = "section 4.3.5";
    u.clock = UnitClock::fast;
    u.role = FsmRole::write_back;
    u.built_first = true;
    u.make = [](const UnitContext&, const std::string& m, double hz) -> std::unique_ptr<FpgaUnit> {
      return std::make_unique<WriteBackUnit>(m.c_str(), hz);
    };
    t.push_back(u);
  }
  return t;
}

std::vector<UnitSpec>& table() {
  static std::vector<UnitSpec> t = fpga_units();
  return t;
}

}  // namespace

const std::vector<UnitSpec>& unit_table() { return table(); }

void register_unit(UnitSpec spec) {
  for (const UnitSpec& u : table())
    if (u.name == spec.name || u.module == spec.module)
      throw std::logic_error("register_unit: a unit named " + spec.name + " is in the table");
  if (spec.role != FsmRole::none || !spec.make)
    throw std::logic_error("register_unit: " + spec.name + " needs a constructor and no FSM role");
  table().push_back(std::move(spec));
}

const UnitSpec& unit_with_role(FsmRole role) {
  for (const UnitSpec& u : table())
    if (u.role == role) return u;
  throw std::logic_error("the unit table has no unit of this FSM role");
}

}  // namespace demvp::sc
