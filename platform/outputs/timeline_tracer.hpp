// A Chrome trace-event JSON of the platform's activity for the Perfetto UI (--timeline FILE):
// the signals a VCD would hold, as slices and counters instead of value
// changes, so a long --trace-steps window stays readable and compact. One process per board
// (pid b + 1; pid 0 is the PCI bus), one track (tid) per unit, block RAM, SRAM bank and DMA
// engine. A unit's busy periods are "X" slices named by their column, the control unit's FSM
// states and the bank owners slices named by value, block-RAM residency slices named by
// column, and ports, step and PCI burst bytes "C" counters. Times are simulated, in µs.
// Written to FILE.tmp and renamed when complete; a file that would pass the byte cap is
// abandoned with an error (docs/traces.md).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <systemc>

#include "outputs/signal_tracer.hpp"

namespace demvp {

class TimelineTracer : public sc_core::sc_module, public SignalTracer {
 public:
  // Opens FILE.tmp now, so that an unwritable path fails before the run (std::runtime_error).
  TimelineTracer(sc_core::sc_module_name name, std::string path, int64_t first_step,
                 int64_t last_step, uint64_t max_bytes);
  ~TimelineTracer() override;

  void set_step_signal(const sc_core::sc_signal<int>& step) override { m_step = &step; }
  void watch(const sc_core::sc_signal_in_if<bool>& s, const std::string& path) override;
  void watch(const sc_core::sc_signal_in_if<int>& s, const std::string& path, int bits) override;
  void watch(const sc_core::sc_signal_in_if<unsigned>& s, const std::string& path, int bits) override;
  void name_values(const std::string& path, const std::map<int, std::string>& names) override;

  // Closes the open slices and the file and renames it into place; false (with `error`) if it
  // could not be written or passed the cap.
  bool finish(std::string& error);
  uint64_t bytes() const { return m_bytes; }

 private:
  struct Var {
    std::string path, leaf;
    size_t track;
    const sc_core::sc_signal_in_if<bool>* b = nullptr;
    const sc_core::sc_signal_in_if<int>* i = nullptr;
    const sc_core::sc_signal_in_if<unsigned>* u = nullptr;
    std::map<int, std::string> names;
    bool counter = false;
    int64_t value() const;
  };
  struct Track {
    int pid, tid;
    std::string name;                  // the thread's name: unit, RAM, bank
    long busy = -1, column = -1, named = -1;  // the vars that make its slices (-1: none)
    bool open = false;
    std::string slice;                 // name of the open slice
    uint64_t start_ps = 0;
    int64_t start_step = 0;
  };
  void add(Var v);
  void start_of_simulation() override;
  void on_change(size_t var);
  void on_step();
  bool active() const;
  void update(Track& t);
  void close(Track& t);
  void counter(const Var& v);
  void event(const std::string& json);
  void put(const std::string& s, bool last = false);
  void fail(const std::string& why);

  std::string m_path, m_tmp;
  int64_t m_first, m_last;
  uint64_t m_max_bytes, m_bytes = 0;
  const sc_core::sc_signal<int>* m_step = nullptr;
  std::vector<Var> m_vars;
  std::vector<Track> m_tracks;
  std::map<std::string, size_t> m_track_of;      // scope -> track
  std::map<int, std::string> m_processes;         // pid -> name
  std::FILE* m_file = nullptr;
  bool m_window = false, m_failed = false, m_first_event = true;
  std::string m_error;
};

}  // namespace demvp
