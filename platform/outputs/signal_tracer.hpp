// What a tracer of the platform's signals implements (the VCD writer, the timeline writer), and
// the one place that decides which signals are traced and under which dotted names.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <systemc>

namespace demvp {

class PlatformTop;

class SignalTracer {
 public:
  virtual ~SignalTracer() = default;
  // The step counter that opens and closes the --trace-steps window (steps completed so far).
  virtual void set_step_signal(const sc_core::sc_signal<int>& step) = 0;
  virtual void watch(const sc_core::sc_signal_in_if<bool>& s, const std::string& path) = 0;
  virtual void watch(const sc_core::sc_signal_in_if<int>& s, const std::string& path, int bits) = 0;
  virtual void watch(const sc_core::sc_signal_in_if<unsigned>& s, const std::string& path, int bits) = 0;
  // Names of an integer signal's values (FSM states, bank owners, bus masters); values without a
  // name mean "nothing" (idle, free). A VCD ignores them (GTKWave has translate files).
  virtual void name_values(const std::string& /*path*/, const std::map<int, std::string>& /*names*/) {}

 protected:
  // For start_of_simulation: one method per watched signal, run on its value-changed event
  // (`on_change(i)` for the i-th), and one on the step counter if there is one.
  static void spawn_watchers(const std::vector<const sc_core::sc_event*>& changed,
                             const sc_core::sc_signal<int>* step, const char* prefix,
                             std::function<void(size_t)> on_change, std::function<void()> on_step);
  // The value-changed event of whichever of a variable's three signal pointers is set.
  template <class Var>
  static const sc_core::sc_event* changed_event(const Var& v) {
    return v.b ? &v.b->value_changed_event() : v.i ? &v.i->value_changed_event() : &v.u->value_changed_event();
  }
};

// Enables the unit, block-RAM and bank signals of boards 0 .. boards-1 and hands them to `t` as
// top.board<b>.<unit>.<signal>, with the PCI bus's as top.pci_bus.<signal>; board 0's step
// counter sets the window.
void trace_platform(PlatformTop& top, SignalTracer& t, int boards);

}  // namespace demvp
