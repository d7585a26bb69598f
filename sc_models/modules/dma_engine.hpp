// The RC1000-PP's DMA controller (paper sections 4.1 and 6): a PCI bus master that moves
// data between a PCI address (host memory, or another board's bridge window for the
// board-to-board exchange of section 6) and one of its own board's SRAM banks, which it reaches
// on the board's local bus, not over PCI.
//
// It acts for the host: before a job it requests the bank for Owner::host (waiting while the
// FPGA holds it) and keeps it; the caller releases it when it wants the FPGA to have it.
// Timing per burst: the PCI transaction (arbitrated, real waits on the bus) and the local-bus
// SRAM access stream through the controller's FIFO and overlap, and the burst never completes
// faster than bytes / dma_bandwidth after it started (the paper's ~12 MB/s sustained DMA).
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "config/params/pci.hpp"
#include "modules/archive_sc.hpp"
#include "modules/sram_bank.hpp"

namespace demvp::sc {

struct DmaJob {
  enum Dir { to_board, from_board };
  Dir dir = to_board;
  uint64_t bus_addr = 0;     // PCI address: host memory or another board's window
  unsigned bank = 0;         // local bank index
  uint64_t bank_offset = 0;  // byte offset in that bank
  uint64_t bytes = 0;
};

class DmaEngine : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<DmaEngine> i_pci;  // bound to PciBus::t_masters
  sc_core::sc_signal<bool> s_busy;                      // a job is queued or running

  // At most p.dma_bandwidth, p.burst_bytes per PCI transaction (config/params/pci.hpp).
  explicit DmaEngine(sc_core::sc_module_name name, const PciConfig& p = {});

  // The board's banks, reached on the local bus. Index = DmaJob::bank.
  void bind_bank(unsigned index, SramBank& bank);
  void bind_banks(const std::vector<SramBank*>& banks);

  // Queues a job (any process, or before simulation). Jobs run one at a time in order.
  void start(const DmaJob& job);
  // Notified (delta) after every job, successful or not.
  sc_core::sc_event& done_event() { return m_done; }
  bool busy() const { return m_active || !m_queue.empty(); }
  uint64_t jobs_done() const { return m_jobs_done; }       // finished, including failed ones
  uint64_t jobs_failed() const { return m_jobs_failed; }
  tlm::tlm_response_status last_status() const { return m_last_status; }

  double dma_bandwidth() const { return m_bandwidth; }
  uint64_t bytes_moved() const { return m_bytes; }
  sc_core::sc_time busy_time() const { return m_busy_time; }
  // Statistics for a checkpoint, taken when no job is queued or running.
  void checkpoint(Archive& ar);

  static constexpr const char* msg_type = "demvp/dma_engine";

 private:
  SC_HAS_PROCESS(DmaEngine);
  void worker();  // SC_THREAD
  tlm::tlm_response_status run(const DmaJob& job);
  void fail(const DmaJob& job, const char* why) const;

  const double m_bandwidth;
  const unsigned m_burst_bytes;
  std::vector<SramBank*> m_banks;
  std::deque<DmaJob> m_queue;
  sc_core::sc_event m_job_queued;
  sc_core::sc_event m_done;
  bool m_active = false;
  uint64_t m_jobs_done = 0;
  uint64_t m_jobs_failed = 0;
  tlm::tlm_response_status m_last_status = tlm::TLM_OK_RESPONSE;
  uint64_t m_bytes = 0;
  sc_core::sc_time m_busy_time;
};

}  // namespace demvp::sc
