// The host's shared 32-bit PCI bus (paper sections 4.1 and 6): the host CPU
// and every board's DMA engine are masters, host memory and every board's bridge are targets.
//
// The bus is the shared resource that sets the multi-board knee, so it is waited for for real:
// a transaction is split into bursts of at most burst_bytes, and for each burst the master joins a
// FIFO arbitration queue, then holds the bus for transaction_overhead + bytes / bus_bandwidth.
// Masters therefore interleave burst by burst in request order and together never exceed
// bus_bandwidth. The target's annotated delay is charged to the master after the bus is released
// (the PCI-PCI bridge posts writes and completes reads as delayed transactions, so target latency
// does not occupy the bus); a target that calls wait() does so while the bus is held.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include "config/params/pci.hpp"
#include "modules/archive_sc.hpp"

namespace demvp::sc {

class PciBus : public sc_core::sc_module {
 public:
  struct MasterStats {
    uint64_t bytes = 0;               // payload bytes moved by completed bursts
    uint64_t bursts = 0;
    uint64_t transactions = 0;
    uint64_t errors = 0;              // transactions that ended with an error response
    sc_core::sc_time wait_time;       // time spent in the arbitration queue
    void checkpoint(Archive& ar) { ar & bytes & bursts & transactions & errors & wait_time; }
  };

  tlm_utils::multi_passthrough_target_socket<PciBus> t_masters;    // host CPU, DMA engines
  tlm_utils::multi_passthrough_initiator_socket<PciBus> i_targets; // host memory, board bridges
  sc_core::sc_signal<int> s_owner;            // master index holding the bus, -1 idle
  sc_core::sc_signal<unsigned> s_burst_bytes; // bytes of the burst in flight, 0 idle

  // p.bus_bandwidth of sustained payload, p.transaction_overhead per burst (arbitration,
  // address), bursts of at most p.burst_bytes, longer transfers split (config/params/pci.hpp).
  explicit PciBus(sc_core::sc_module_name name, const PciConfig& p = {});

  // Address map (call before simulation): [base, base + size) goes to i_targets port
  // `target_port`, with base subtracted. Overlapping or empty regions are reported as errors.
  void map(unsigned target_port, uint64_t base, uint64_t size);

  // Time one burst of `bytes` holds the bus: transaction_overhead + bytes / bus_bandwidth
  // (the latter rounded up to the time resolution, so the bus is never faster than its rate).
  sc_core::sc_time burst_time(uint64_t bytes) const;

  double bus_bandwidth() const { return m_bandwidth; }
  sc_core::sc_time transaction_overhead() const { return m_overhead; }
  unsigned burst_bytes() const { return m_burst_bytes; }

  uint64_t total_bytes() const { return m_total_bytes; }
  sc_core::sc_time busy_time() const;  // time the bus has been held, including a burst in flight
  unsigned masters() const { return static_cast<unsigned>(m_master_stats.size()); }
  const MasterStats& master_stats(unsigned master) const;
  // Busy time so far divided by `over` (pass the elapsed time of interest, e.g. sc_time_stamp()).
  double utilisation(sc_core::sc_time over) const;
  // Statistics for a checkpoint, taken when the bus is idle.
  void checkpoint(Archive& ar);

  static constexpr const char* msg_type = "demvp/pci_bus";

 private:
  SC_HAS_PROCESS(PciBus);
  struct Region {
    unsigned port;
    uint64_t base;
    uint64_t size;
  };

  void b_transport(int master, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(int master, tlm::tlm_generic_payload& gp);
  void end_of_elaboration() override;
  const Region* decode(uint64_t addr, uint64_t len) const;
  void acquire();
  void release();
  void trace_bus();  // SC_METHOD: the only writer of s_owner and s_burst_bytes
  MasterStats& stats_of(int master);

  const double m_bandwidth;
  const sc_core::sc_time m_overhead;
  const unsigned m_burst_bytes;
  std::vector<Region> m_map;
  unsigned m_target_ports = 0;  // i_targets bindings, known at end of elaboration

  bool m_held = false;
  std::deque<uint64_t> m_queue;  // arbitration tickets, in request order
  uint64_t m_next_ticket = 0;
  sc_core::sc_event m_bus_free;
  sc_core::sc_event m_trace_event;
  int m_owner = -1;
  unsigned m_burst_in_flight = 0;

  uint64_t m_total_bytes = 0;
  sc_core::sc_time m_busy_time;        // completed bursts
  sc_core::sc_time m_granted_at;       // start of the burst in flight
  std::vector<MasterStats> m_master_stats;
};

}  // namespace demvp::sc
