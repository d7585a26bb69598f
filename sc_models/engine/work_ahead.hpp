// Each board's functional work of a step on worker threads (dem_platform --threads N, N >= 2),
// ahead of the timed units that replay it. A board's step is the same engine calls in the
// sequential order of ColumnEngine::run_columns, with the interface unit's bytes around them:
// a load unpacks the column's records from its SRAM area into the engine (then the load hook:
// block-RAM faults), a store packs the kept records back. The work each call returned is kept
// per column; the board's SystemC units then take those records at their simulated times
// instead of calling the engine. The engine's ordering rules (engine/column_engine.hpp) make
// every call's result independent of the order the calls come in, so physics, work and
// therefore every simulated time are those of the units calling the engine themselves
// (tests/cli/test_threads.sh compares reports for N = 1, 2, 3).
//
// Threads: one per board's engine chain (the boards share no engine state), and spare threads
// unpack a board's next columns ahead of its engine and pack its stored ones behind it, so one
// board uses two cores. The replaying side waits for a column's record when it is not ready
// yet. No SystemC here: the board binds its SRAM through the Io callbacks, which touch only
// that board's memories (SramBank's debug path: untimed, the timed units charge the time).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/column_engine.hpp"

namespace demvp::hw {

class WorkPool;

// What one column's calls returned in a step.
struct ColumnWork {
  IfWork load, store;
  CcWork cc;
  FuWork fu;
  MuWork mu;
};

class BoardWork {
 public:
  struct Io {
    // Column k's `n` records from its SRAM area, unpacked into `out` (resized to n).
    std::function<void(int k, size_t n, std::vector<Record>& out)> read;
    std::function<void(int k)> loaded;  // after the load put column k into the engine
    std::function<void(int k)> write;   // column k's records (engine.column(k)) into its SRAM area
    // The step boundary when this board runs it (one board); empty: the caller's (several
    // boards: the host's barrier, EngineSet::end_step, after finish()).
    std::function<void()> end_step;
  };
  // Columns [first, first + columns) of `engine`. `edge_bytes_at_store`: a replayed store of the
  // first or last column waits until its bytes are in SRAM (the exchange DMA reads them then).
  BoardWork(WorkPool& pool, ColumnEngine& engine, int first, int columns, Io io, bool edge_bytes_at_store);
  ~BoardWork();
  BoardWork(const BoardWork&) = delete;
  BoardWork& operator=(const BoardWork&) = delete;

  // --- the replaying (SystemC) side -----------------------------------------------------------
  // The step begins: the engine's populations are noted and the pool takes the step.
  void start();
  // The work of a call, once computed (waits). Rethrows what the step's work threw.
  const IfWork& load(int k);
  const CcWork& contact_check(int k);
  const FuWork& force_update(int k);
  const MuWork& movement_update(int k);
  const IfWork& store(int k);
  // The step is over: every call computed, every store's bytes in SRAM, the boundary run when
  // this board runs it. The engine is the caller's again.
  void finish();
  bool running() const { return m_running; }
  // Column k's records as the replaying units see them now (the board's column-count register):
  // the step's start count until its store has been replayed, then the stored count.
  int population(int k) const;

 private:
  friend class WorkPool;
  enum Op : uint8_t { kLoad, kCc, kFu, kMu, kStore, kOps };
  void run_chain();     // on a worker: the engine's calls of the step
  bool run_io_slice();  // on a worker: the unpacks and packs available now; true when all done
  void unpack(int i);   // local column i: SRAM -> m_buf
  void pack(int i);     // local column i: engine -> SRAM
  bool claim_pack(int i);
  // Waits until ready(): spins briefly, then sleeps until the board's threads report progress
  // (notify), so that a waiting thread leaves the cores to them.
  // io: the wait is for an unpack or a pack (notify_io), else for a call or the end (notify).
  void wait_for(const std::function<bool()>& ready, bool io = false) const;
  void notify();
  void notify_io();
  void wake();
  void task_returned();
  void wait_op(int i, Op op) const;
  void check_failed() const;
  void fail(std::exception_ptr e);
  size_t slot(int i) const { return static_cast<size_t>(i) % m_buf.size(); }

  WorkPool& m_pool;
  ColumnEngine& m_engine;
  const int m_first, m_n;
  Io m_io;
  const bool m_edge_bytes_at_store;
  std::vector<int> m_seq;  // position of (column, op) in the chain's order: i * kOps + op
  std::vector<ColumnWork> m_work;
  std::vector<int> m_pop_before, m_pop_after;
  std::vector<uint8_t> m_store_replayed;
  std::vector<std::vector<Record>> m_buf;  // unpacked columns waiting for their load (a ring)
  std::unique_ptr<std::atomic<uint8_t>[]> m_unpack_state;  // 0 todo, 1 claimed, 2 done
  std::unique_ptr<std::atomic<uint8_t>[]> m_pack_state;    // 0 not stored, 1 stored, 2 claimed, 3 packed
  std::atomic<int> m_ops_done{0};    // calls of the chain completed, in its order
  std::atomic<int> m_loads_done{0};  // loads completed (in column order)
  std::atomic<int> m_stores_done{0};
  std::atomic<int> m_packs_done{0};
  std::atomic<bool> m_chain_done{false}, m_failed{false}, m_cancel{false};
  std::atomic<int> m_active{0};  // pool tasks of this board not yet returned
  int m_next_unpack = 0, m_next_pack = 0;  // the io slices' cursors (one slice at a time)
  mutable std::mutex m_wait_lock;
  mutable std::condition_variable m_wait_cv;
  mutable std::atomic<int> m_waiting{0}, m_waiting_io{0};
  mutable std::atomic<int> m_wake_at{-1};  // a call's completion wakes the replaying side past this one
  int m_calls = 0;                         // calls in a step
  std::exception_ptr m_error;
  std::mutex m_error_lock;
  bool m_running = false;
};

// The worker threads. Engine chains go before io slices; an io slice that finds nothing to do
// goes to the back of the queue.
class WorkPool {
 public:
  explicit WorkPool(int threads);
  ~WorkPool();
  int threads() const { return static_cast<int>(m_threads.size()); }

 private:
  friend class BoardWork;
  struct Task {
    BoardWork* board;
    bool chain;
  };
  void submit(BoardWork& b);
  void worker();
  std::mutex m_lock;
  std::condition_variable m_wake;
  std::deque<Task> m_chains, m_io;
  bool m_stop = false;
  std::vector<std::thread> m_threads;
};

}  // namespace demvp::hw
