// Each board's functional work of a step on worker threads (dem_platform --threads N, N >= 2),
// ahead of the timed units that replay it. A board's step is the same engine calls in the
// sequential order of ColumnEngine::run_columns, with the interface unit's bytes around them:
// a load unpacks the column's records from its SRAM area into the engine,
// a store packs the kept records back. The work each call returned is kept per column; the
// board's SystemC units then take those records at their simulated times instead of calling the
// engine. The engine's ordering rules (engine/column_engine.hpp) make every call's result
// independent of the order the calls come in, so physics, work and therefore every simulated
// time are those of the units calling the engine themselves (tests/cli/test_threads.sh compares
// reports for N = 1, 2, 3).
//
// One thread runs a board's step (the boards share no engine state, so the boards' steps run in
// parallel, and beside the SystemC kernel replaying them). The replaying side waits for a
// column's record when it is not ready yet. No SystemC here: the board binds its SRAM through the
// Io callbacks, which touch only that board's memories (SramBank's debug path: untimed, the
// timed units charge the time).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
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

class BoardWork final : public WorkSource {
 public:
  struct Io {
    // Column k's records from its SRAM area into the engine (ColumnEngine::load_column).
    std::function<void(int k)> read;
    std::function<void(int k)> write;   // column k's records (engine.column(k)) into its SRAM area
    // The step boundary when this board runs it (one board); empty: the caller's (several
    // boards: the host's barrier, EngineSet::end_step, after step_ends()).
    std::function<void()> end_step;
  };
  // Columns [first, first + columns) of `engine`.
  BoardWork(WorkPool& pool, ColumnEngine& engine, int first, int columns, Io io);
  ~BoardWork();
  BoardWork(const BoardWork&) = delete;
  BoardWork& operator=(const BoardWork&) = delete;

  // --- the replaying (SystemC) side, the board's work source ----------------------------------
  // The step begins: the engine's populations are noted and the pool takes the step.
  void step_begins() override;
  // The work of a call, once computed (waits); a store's bytes are in SRAM then. Rethrows what
  // the step's work threw.
  IfWork load(int k) override;
  CcWork contact_check(int k) override;
  FuWork force_update(int k) override;
  MuWork movement_update(int k) override;
  IfWork store(int k) override;
  // The step is over: every call computed, the boundary run when this board runs it (Io's
  // end_step, set when the board owns the boundary). The engine is the caller's again.
  void step_ends(bool owns_boundary) override;
  // Column k's records as the replaying units see them now (the board's column-count register):
  // the step's start count until its store has been replayed, then the stored count.
  int population(int k) const override;
  // The step's loads and stores moved the bytes (Io's read and write) on the worker.
  bool moves_bytes() const override { return true; }

 private:
  friend class WorkPool;
  enum Op : uint8_t { kLoad, kContactCheck, kForceUpdate, kMovementUpdate, kStore, kOps };
  void run();  // on a worker: the engine's calls of the step
  void wait_op(int i, Op op);
  void wait_done();
  void check_failed() const;
  void returned();  // the pool's last touch of the board for a step

  WorkPool& m_pool;
  ColumnEngine& m_engine;
  const int m_first, m_n;
  Io m_io;
  std::vector<int> m_seq;  // position of (column, op) in the step's order: i * kOps + op
  int m_calls = 0;         // calls in a step
  std::vector<ColumnWork> m_work;
  std::vector<int> m_pop_before, m_pop_after;
  std::vector<uint8_t> m_store_replayed;
  std::atomic<int> m_ops_done{0};  // calls completed, in the step's order
  std::atomic<bool> m_done{false}, m_failed{false}, m_cancel{false};
  std::atomic<int> m_active{0};    // 1 while the pool holds the step
  std::atomic<int> m_wake_at{-1};  // a call's completion wakes the replaying side past this one
  std::atomic<int> m_waiting{0};
  std::mutex m_lock;
  std::condition_variable m_cv;
  std::exception_ptr m_error;
  bool m_running = false;
};

// The worker threads: each takes the next board step that was started.
class WorkPool {
 public:
  explicit WorkPool(int threads);
  ~WorkPool();

 private:
  friend class BoardWork;
  void submit(BoardWork& b);
  void worker();
  std::mutex m_lock;
  std::condition_variable m_wake;
  std::deque<BoardWork*> m_queue;
  bool m_stop = false;
  std::vector<std::thread> m_threads;
};

}  // namespace demvp::hw
