// The host PC's RAM as a PCI target (paper section 4.2: the host PC). DMA
// engines read particles from it and write results back. Sparse storage; the PCI bus dominates
// the timing, so the access delay defaults to zero and is only annotated (nothing shared here).
#pragma once

#include <cstdint>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "modules/archive_sc.hpp"
#include "modules/sparse_memory.hpp"

namespace demvp::sc {

class HostMemory : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<HostMemory> t_pci;  // bound to a PciBus::i_targets port

  HostMemory(sc_core::sc_module_name name,
             uint64_t size_bytes = 1'300'000'000,                         // the paper's 1.3 GB
             sc_core::sc_time access_delay = sc_core::SC_ZERO_TIME);      // per transaction

  // Debug access (host software model, tests): no time. False if out of range.
  bool dbg_read(uint64_t offset, void* dst, uint64_t bytes) const;
  bool dbg_write(uint64_t offset, const void* src, uint64_t bytes);
  // The host software frees [offset, offset + bytes) of its buffer: it reads as zeros, and the
  // memory it took is given back (SparseMemory::discard). False when out of range.
  bool release(uint64_t offset, uint64_t bytes) { return m_mem.discard(offset, bytes); }
  uint64_t pages_allocated() const { return m_mem.pages_allocated(); }

  uint64_t size_bytes() const { return m_mem.size(); }
  uint64_t bytes_read() const { return m_bytes_read; }
  uint64_t bytes_written() const { return m_bytes_written; }
  // Counters for a checkpoint; the contents are not saved (docs/robustness.md).
  void checkpoint(Archive& ar) { ar & m_bytes_read & m_bytes_written; }

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp);

  const sc_core::sc_time m_access_delay;
  SparseMemory m_mem;
  uint64_t m_bytes_read = 0;
  uint64_t m_bytes_written = 0;
};

}  // namespace demvp::sc
