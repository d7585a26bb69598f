// A VCD writer for a window of time steps (--vcd, --trace-steps A:B): watches signals of the
// platform and writes their changes only while the step counter is inside the window, so the
// file stays small. Written to FILE.tmp and renamed when complete; a file that would exceed the
// byte cap is abandoned with an error instead of being left half-written.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <systemc>

#include "outputs/signal_tracer.hpp"

namespace demvp {

class VcdTracer : public sc_core::sc_module, public SignalTracer {
 public:
  VcdTracer(sc_core::sc_module_name name, std::string path, int64_t first_step, int64_t last_step,
            uint64_t max_bytes);
  ~VcdTracer() override;

  // The step counter that opens and closes the window (steps completed so far).
  void set_step_signal(const sc_core::sc_signal<int>& step) override { m_step = &step; }
  void watch(const sc_core::sc_signal_in_if<bool>& s, const std::string& path) override;
  void watch(const sc_core::sc_signal_in_if<int>& s, const std::string& path, int bits = 32) override;
  void watch(const sc_core::sc_signal_in_if<unsigned>& s, const std::string& path, int bits = 32) override;

  // Closes the file and renames it into place; false (with `error`) if it could not be written.
  bool finish(std::string& error);
  uint64_t bytes() const { return m_bytes; }

 private:
  struct Var {
    std::string path, id;
    int bits;
    const sc_core::sc_signal_in_if<bool>* b = nullptr;
    const sc_core::sc_signal_in_if<int>* i = nullptr;
    const sc_core::sc_signal_in_if<unsigned>* u = nullptr;
  };
  void start_of_simulation() override;
  void on_change(size_t var);
  void on_step();
  bool active() const;
  void emit_value(const Var& v);
  void emit_time();
  void header();
  void put(const std::string& s);

  std::string m_path, m_tmp;
  int64_t m_first, m_last;
  uint64_t m_max_bytes, m_bytes = 0;
  const sc_core::sc_signal<int>* m_step = nullptr;
  std::vector<Var> m_vars;
  std::FILE* m_file = nullptr;
  bool m_was_active = false, m_failed = false, m_header_done = false;
  std::string m_error;
  sc_core::sc_time m_last_time;
  bool m_time_written = false;
  bool m_closed = false;  // the window has closed, at m_closed_time
  sc_core::sc_time m_closed_time;
};

}  // namespace demvp
