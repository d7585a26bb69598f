// What a tracer of the platform's signals implements (the VCD writer, the timeline writer), and
// the one place that decides which signals are traced and under which dotted names.
#pragma once

#include <map>
#include <string>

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
};

// Enables the unit, block-RAM and bank signals of boards 0 .. boards-1 and hands them to `t` as
// top.board<b>.<unit>.<signal>, with the PCI bus's as top.pci_bus.<signal>; board 0's step
// counter sets the window.
void trace_platform(PlatformTop& top, SignalTracer& t, int boards);

}  // namespace demvp
