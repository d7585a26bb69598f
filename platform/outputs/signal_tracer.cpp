#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "outputs/signal_tracer.hpp"

#include "top/top.hpp"

namespace demvp {

void SignalTracer::spawn_watchers(const std::vector<const sc_core::sc_event*>& changed,
                                  const sc_core::sc_signal<int>* step, const char* prefix,
                                  std::function<void(size_t)> on_change, std::function<void()> on_step) {
  for (size_t i = 0; i < changed.size(); ++i) {
    sc_core::sc_spawn_options o;
    o.spawn_method();
    o.set_sensitivity(changed[i]);
    o.dont_initialize();
    sc_core::sc_spawn([on_change, i] { on_change(i); },
                      sc_core::sc_gen_unique_name((std::string(prefix) + "_watch").c_str()), &o);
  }
  if (step) {
    sc_core::sc_spawn_options o;
    o.spawn_method();
    o.set_sensitivity(&step->value_changed_event());
    o.dont_initialize();
    sc_core::sc_spawn(on_step, (std::string(prefix) + "_step").c_str(), &o);
  }
}

void trace_platform(PlatformTop& top, SignalTracer& t, int boards) {
  t.set_step_signal(top.board(0).control().s_step);
  std::map<int, std::string> states, owners, masters;
  for (int s = 0; s <= static_cast<int>(sc::ControlUnit::State::done); ++s)
    states[s] = sc::ControlUnit::state_name(static_cast<sc::ControlUnit::State>(s));
  for (sc::Owner o : {sc::Owner::host, sc::Owner::fpga}) owners[static_cast<int>(o)] = sc::to_string(o);
  // The bus's master index: each board's DMA engine in board order, then the host CPU (top.cpp).
  for (int b = 0; b < top.boards(); ++b) masters[b] = "board" + std::to_string(b) + ".dma";
  masters[top.boards()] = "host_cpu";

  for (int bi = 0; bi < boards; ++bi) {
    sc::Board& b = top.board(bi);
    b.enable_signals();
    const std::string p = "top.board" + std::to_string(bi) + ".";
    t.watch(b.control().s_state, p + "control_unit.state", 8);
    t.name_values(p + "control_unit.state", states);
    t.watch(b.control().s_step, p + "control_unit.step", 32);
    // The unit table's units, in its order: busy and column, then the unit's own signals.
    for (const sc::Board::Unit& bu : b.units()) {
      sc::FpgaUnit& u = *bu.unit;
      t.watch(u.s_busy, p + bu.name + ".busy");
      t.watch(u.s_column, p + bu.name + ".column", 16);
      if (!bu.spec->signals) continue;
      std::vector<sc::UnitSignal> own;
      bu.spec->signals(u, own);
      for (const sc::UnitSignal& s : own) {
        if (s.b) t.watch(*s.b, p + bu.name + "." + s.leaf);
        else if (s.i) t.watch(*s.i, p + bu.name + "." + s.leaf, s.bits);
      }
    }
    for (int i = 0; i < sc::Board::kBramSlots; ++i) {
      t.watch(b.bram(i).s_column, p + "bram" + std::to_string(i) + ".column", 16);
      t.watch(b.bram(i).s_ports, p + "bram" + std::to_string(i) + ".ports", 2);
    }
    for (int i = 0; i < b.banks(); ++i) {
      t.watch(b.bank(i).s_owner, p + "sram_bank" + std::to_string(i) + ".owner", 2);
      t.name_values(p + "sram_bank" + std::to_string(i) + ".owner", owners);
    }
    t.watch(b.dma().s_busy, p + "dma.busy");
  }
  t.watch(top.bus().s_owner, "top.pci_bus.owner", 8);
  t.name_values("top.pci_bus.owner", masters);
  t.watch(top.bus().s_burst_bytes, "top.pci_bus.burst_bytes", 16);
}

}  // namespace demvp
