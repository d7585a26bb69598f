// One of the FPGA's six dual-port block RAMs (section 4.3.8, Fig. 3): holds one column of at
// most `capacity` particles; two ports, a third user waits for a port to come free.
#pragma once

#include <stdexcept>
#include <string>

#include <systemc>

#include "modules/fpga_unit.hpp"

namespace demvp::sc {

class BlockRam : public sc_core::sc_module {
 public:
  sc_core::sc_signal<int> s_column{"s_column", -1};  // column held, -1 free (VCD)
  sc_core::sc_signal<int> s_ports{"s_ports", 0};     // ports in use (VCD)

  SC_HAS_PROCESS(BlockRam);
  BlockRam(sc_core::sc_module_name name, int capacity_particles, int ports = 2)
      : sc_core::sc_module(name), p_capacity(capacity_particles), p_ports(ports) {
    SC_METHOD(drive_ports);  // the only writer of s_ports
    sensitive << m_ports_changed;
    dont_initialize();
  }

  int capacity() const { return p_capacity; }
  void enable_signals(bool on) { m_signals = on; }  // see FpgaUnit::enable_signals
  int column() const { return m_column; }
  bool free() const { return m_column < 0; }

  // The control unit assigns and frees the slot.
  void assign(int column) {
    m_column = column;
    m_since = sim_now();
    if (m_signals) s_column.write(column);
  }
  void clear() {
    m_occupied += sim_now() - m_since;
    m_column = -1;
    if (m_signals) s_column.write(-1);
  }

  // A unit takes one port for the duration of its work; waits if both are taken. Returns the
  // time it waited (a stall of cause "bram_port" for the caller). For SC_THREADs (tests); the
  // FPGA's units are methods and use try_acquire / wait_begin / wait_end.
  sc_core::sc_time acquire() {
    if (try_acquire()) return sc_core::SC_ZERO_TIME;  // a free port: no wait (the usual case)
    const sc_core::sc_time t0 = sim_now();
    wait_begin();
    while (!try_acquire()) sc_core::wait(m_port_freed);
    const sc_core::sc_time waited = sim_now() - t0;
    wait_end(waited);
    return waited;
  }
  // Takes a port if one is free.
  bool try_acquire() {
    if (m_in_use >= p_ports) return false;
    ++m_in_use;
    if (m_signals) m_ports_changed.notify(sc_core::SC_ZERO_TIME);
    return true;
  }
  // A method that found both ports taken: wait_begin(), then try_acquire() at every
  // port_freed_event() until it succeeds, then wait_end() with the time it waited.
  void wait_begin() { ++m_waiters; }
  void wait_end(const sc_core::sc_time& waited) {
    --m_waiters;
    m_port_wait += waited;
    if (waited > sc_core::SC_ZERO_TIME) ++m_conflicts;
  }
  const sc_core::sc_event& port_freed_event() const { return m_port_freed; }
  void release() {
    --m_in_use;
    if (m_signals) m_ports_changed.notify(sc_core::SC_ZERO_TIME);
    if (m_waiters) m_port_freed.notify(sc_core::SC_ZERO_TIME);
  }
  int ports_in_use() const { return m_in_use; }
  // Statistics for a checkpoint: only between steps, when the slot is free.
  void checkpoint(Archive& ar) {
    if (!ar.is_loading() && (m_column >= 0 || m_in_use))
      throw std::logic_error(std::string(name()) + ": checkpoint of a block RAM in use");
    ar & m_occupied & m_port_wait & m_conflicts;
  }

  sc_core::sc_time occupied_time() const {
    return m_occupied + (m_column >= 0 ? sim_now() - m_since : sc_core::SC_ZERO_TIME);
  }
  const sc_core::sc_time& port_wait() const { return m_port_wait; }
  uint64_t conflicts() const { return m_conflicts; }

 private:
  void drive_ports() { s_ports.write(m_in_use); }
  sc_core::sc_event m_ports_changed;
  const int p_capacity;  // particles (fpga.bram_capacity)
  const int p_ports;     // dual port
  int m_column = -1;
  int m_in_use = 0;
  int m_waiters = 0;
  bool m_signals = false;
  sc_core::sc_event m_port_freed;
  sc_core::sc_time m_since, m_occupied, m_port_wait;
  uint64_t m_conflicts = 0;
};

}  // namespace demvp::sc
