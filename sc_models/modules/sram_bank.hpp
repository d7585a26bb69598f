// One RC1000-PP SRAM bank (paper section 4.1): 2 MB of 32-bit words, owned
// either by the host side (PCI: memory-mapped access through the board's bridge, or the board's
// DMA engine acting for the host) or by the FPGA, one owner at a time.
//
// Ownership is the shared resource and is waited for for real: request() blocks the calling
// SC_THREAD until the other side has released (an SC_METHOD uses request_or_queue() and waits on
// granted_event()), and waiting requests are granted in request order (FIFO) so that neither
// side starves. Inside the bank nothing else is shared, so accesses only add words x access_time
// to the annotated delay.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "config/params/sram.hpp"
#include "modules/archive_sc.hpp"
#include "modules/sparse_memory.hpp"

namespace demvp::sc {

// Who holds a bank. The values are those traced on SramBank::s_owner.
enum class Owner : int { none = 0, host = 1, fpga = 2 };
const char* to_string(Owner who);

class SramBank : public sc_core::sc_module {
 public:
  // Per-side counters (index with SramBank::stats(Owner::host / Owner::fpga)).
  struct SideStats {
    uint64_t bytes_read = 0;
    uint64_t bytes_written = 0;
    uint64_t requests = 0;            // request(), request_or_queue() and try_request() calls,
                                      // including ones for a bank already held
    uint64_t grants = 0;              // times ownership passed to this side (start-up not counted)
    sc_core::sc_time wait_time;       // total time this side's requests waited for a grant
    void checkpoint(Archive& ar) { ar & bytes_read & bytes_written & requests & grants & wait_time; }
  };

  tlm_utils::simple_target_socket<SramBank> t_host;  // host-side accesses, via the board's bridge
  sc_core::sc_signal<int> s_owner;                    // 0 free, 1 host, 2 fpga (for VCD tracing)

  // p.bank_bytes of capacity, words of p.word_bits, p.access_ns per word from either side
  // (config/params/sram.hpp).
  explicit SramBank(sc_core::sc_module_name name, const SramConfig& p = {});

  // --- ownership protocol ---------------------------------------------------------------------
  // Blocks the calling SC_THREAD until `who` owns the bank; returns at once if it already does.
  void request(Owner who);
  // Non-blocking variant for SC_METHODs: true if `who` owns the bank on return. Never jumps the
  // queue: a free bank with a waiting requester is not granted to `who`.
  bool try_request(Owner who);
  // As request() for an SC_METHOD: true if `who` owns the bank on return; else `who` is queued
  // (as request() queues it) and the caller waits for granted_event() until owner() == who.
  // The wait is booked in the side's wait_time when the grant comes, as for request().
  bool request_or_queue(Owner who);
  const sc_core::sc_event& granted_event() const { return m_granted; }
  // Hands the bank to the longest-waiting requester (or leaves it free). Error if `who` is not
  // the owner.
  void release(Owner who);
  Owner owner() const { return m_owner; }

  // --- timing ----------------------------------------------------------------------------------
  // Time of moving `bytes` (rounded up to whole words) through the bank's port.
  sc_core::sc_time word_time(uint64_t bytes) const;
  // FPGA side: time of `bytes`, counted in the FPGA statistics. SC_ERROR if the FPGA is not the
  // owner (the time is returned regardless so the caller's schedule stays defined).
  sc_core::sc_time fpga_access(uint64_t bytes, bool write) { return side_access(Owner::fpga, bytes, write); }
  // Host side on the board's local bus (the DMA engine): as fpga_access, for the host side.
  sc_core::sc_time local_bus_access(uint64_t bytes, bool write) { return side_access(Owner::host, bytes, write); }
  sc_core::sc_time side_access(Owner side, uint64_t bytes, bool write);

  // --- data movement by the side that owns the bank (no time, no counting: the caller charges
  // time with fpga_access / local_bus_access). False and SC_ERROR if `side` is not the owner or
  // the range is outside the bank.
  bool read(Owner side, uint64_t offset, void* dst, uint64_t bytes) const;
  bool write(Owner side, uint64_t offset, const void* src, uint64_t bytes);
  bool fpga_read(uint64_t offset, void* dst, uint64_t bytes) const { return read(Owner::fpga, offset, dst, bytes); }
  bool fpga_write(uint64_t offset, const void* src, uint64_t bytes) { return write(Owner::fpga, offset, src, bytes); }
  // The same without the copy where it can: read_view gives the bytes [offset, offset + bytes)
  // in place when they lie in one 64 KiB page of the store, else copies them into `buf`
  // (resized to `bytes`) and gives buf.data(). write_with calls fill(dst) to write the range's
  // `bytes` bytes at dst, in place when the range lies in one page, else into `buf`, which it
  // then writes. The bytes read and written are read()'s and write()'s. When `side` does not
  // own the bank or the range is outside it: SC_ERROR as read() and write(), and read_view
  // gives buf.data() (resized, its contents left), write_with fills `buf` and writes nothing.
  // If fill throws, the range's bytes are unspecified. A view shows the bytes until the next
  // write to the bank.
  const uint8_t* read_view(Owner side, uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf) const;
  template <class Fill>
  bool write_with(Owner side, uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf, Fill&& fill);
  const uint8_t* fpga_read_view(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf) const {
    return read_view(Owner::fpga, offset, bytes, buf);
  }
  template <class Fill>
  bool fpga_write_with(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf, Fill&& fill) {
    return write_with(Owner::fpga, offset, bytes, buf, std::forward<Fill>(fill));
  }

  // Debug access (tests, loaders, the validation debugger): no time, no ownership check.
  // False if the range is outside the bank.
  bool dbg_read(uint64_t offset, void* dst, uint64_t bytes) const;
  bool dbg_write(uint64_t offset, const void* src, uint64_t bytes);
  // read_view and write_with on the debug path (the functional work on worker threads,
  // engine/work_ahead.hpp): null and false, nothing moved, when the range is outside the bank.
  const uint8_t* dbg_read_view(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf) const;
  template <class Fill>
  bool dbg_write_with(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf, Fill&& fill);

  // --- parameters and statistics -----------------------------------------------------------------
  uint64_t size_bytes() const { return m_mem.size(); }
  unsigned word_bytes() const { return m_word_bytes; }
  sc_core::sc_time access_time() const { return m_access_time; }
  const SideStats& stats(Owner side) const;
  // Owner and statistics for a checkpoint, taken between steps (nobody waiting). The
  // contents are not saved: the particle data lives in the functional engine, which the
  // checkpoint holds (docs/robustness.md).
  void checkpoint(Archive& ar);

  static constexpr const char* msg_type = "demvp/sram_bank";

  // Watches on single bytes (a flipped bit, --inject-fault): the first access after watch() by
  // the owner, the boards' worker threads or the host's bus cycles that covers the byte decides
  // whether it was read (kRead) or written over (kWritten) first; the debug path (dbg_read,
  // dbg_write, transport_dbg: observers, loaders) does not count. At most kWatches a bank:
  // watch() returns the watch's index, or -1 when they are taken.
  static constexpr int kWatches = 8;
  enum WatchState { kPending = 0, kRead = 1, kWritten = 2 };
  int watch(uint64_t offset);
  int watch_state(int index) const { return m_watch_state[static_cast<size_t>(index)].load(); }
  // A read of the range the board's logic makes through the debug path (the halo areas' records
  // read into the engine at a step boundary): counted by the watches as a read.
  void note_read(uint64_t offset, uint64_t bytes) const { touched(offset, bytes, kRead); }

 private:
  SC_HAS_PROCESS(SramBank);
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp);
  void trace_owner();  // SC_METHOD: the only writer of s_owner
  void grant(Owner who);
  bool must_wait(Owner who) const;
  bool take_if_free(Owner who);
  bool valid_side(Owner who, const char* what) const;
  // read() and write()'s checks: true if `side` owns the bank and the range lies inside it,
  // else false and SC_ERROR.
  bool valid_access(Owner side, uint64_t offset, uint64_t bytes, const char* what) const;
  uint64_t words_spanned(uint64_t offset, uint64_t bytes) const;

  const unsigned m_word_bytes;
  const sc_core::sc_time m_access_time;
  // The range's bytes, in place when they lie in one page, else through `buf` (checked before).
  const uint8_t* view_range(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf) const;
  template <class Fill>
  void fill_range(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf, Fill& fill);
  SparseMemory m_mem;
  // The watches (set on the SystemC thread between steps; read from worker threads).
  void touched(uint64_t offset, uint64_t bytes, WatchState how) const {
    const int n = m_watches.load(std::memory_order_acquire);
    for (int i = 0; i < n; ++i) {
      const uint64_t at = m_watch_at[static_cast<size_t>(i)];
      if (at < offset || at - offset >= bytes) continue;
      int pending = kPending;
      m_watch_state[static_cast<size_t>(i)].compare_exchange_strong(pending, how);
    }
  }
  std::array<uint64_t, kWatches> m_watch_at{};
  mutable std::array<std::atomic<int>, kWatches> m_watch_state{};
  std::atomic<int> m_watches{0};
  Owner m_owner = Owner::host;        // start-up owner: the host loads the particles
  std::deque<Owner> m_waiting;        // sides waiting for a grant, in request order
  std::array<sc_core::sc_time, 2> m_waiting_since;  // when each queued side asked
  sc_core::sc_event m_granted;        // ownership changed hands
  sc_core::sc_event m_owner_changed;  // wakes trace_owner()
  std::array<SideStats, 2> m_stats;   // [0] host, [1] fpga
};

template <class Fill>
bool SramBank::write_with(Owner side, uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf,
                          Fill&& fill) {
  if (!valid_access(side, offset, bytes, "write")) {
    buf.resize(bytes);
    fill(buf.data());
    return false;
  }
  fill_range(offset, bytes, buf, fill);
  return true;
}

template <class Fill>
void SramBank::fill_range(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf, Fill& fill) {
  touched(offset, bytes, kWritten);
  if (bytes > 0 && SparseMemory::in_one_page(offset, bytes)) {
    fill(m_mem.view_for_write(offset));
    return;
  }
  buf.resize(bytes);
  fill(buf.data());
  m_mem.write(offset, buf.data(), bytes);
}

template <class Fill>
bool SramBank::dbg_write_with(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf, Fill&& fill) {
  if (!m_mem.contains(offset, bytes)) return false;
  fill_range(offset, bytes, buf, fill);
  return true;
}

}  // namespace demvp::sc
