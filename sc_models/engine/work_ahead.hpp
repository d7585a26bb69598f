// Each board's functional work of a step on worker threads (dem_platform --threads N, N >= 2),
// ahead of the timed units that replay it. A board's step is the same engine calls as
// ColumnEngine::run_columns, with the interface unit's bytes around them: a load unpacks the
// column's records from its SRAM area into the engine, a store packs the kept records back. The
// work each call returned is kept per column; the board's SystemC units then take those records
// at their simulated times instead of calling the engine. The engine's ordering rules
// (engine/column_engine.hpp) make every call's result independent of the order the calls come
// in, so physics, work and therefore every simulated time are those of the units calling the
// engine themselves (tests/cli/test_threads.sh compares reports for N = 1, 2, 3).
//
// With more workers than boards, a board's step runs as two halves on two workers, in the way
// the board's units work on different columns at once (section 4.3.9): the front half loads the
// columns and runs the contact checks, the one chain of the step (a column's check after the
// previous column's); the back half runs each column's force update once its check is done, and
// the movement updates and stores behind them. The front runs at most `kLookahead` columns ahead
// of the back's stores (the columns it holds decoded). The halves touch different columns and
// different fields of the engine's statistics; the engine's pool of block-RAM buffers is locked
// (ColumnEngine). Otherwise one worker runs the board's whole step in the sequential order. The
// boards share no engine state, so the boards' steps all run in parallel, and beside the SystemC
// kernel replaying them. The replaying side waits for a column's record when it is not ready
// yet. No SystemC here: the board binds its SRAM through the Io callbacks, which touch only that
// board's memories (SramBank's debug path: untimed, the timed units charge the time).
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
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
  // Columns [first, first + columns) of `engine`; `halves`: a step runs as its two halves on two
  // workers, else on one.
  BoardWork(WorkPool& pool, ColumnEngine& engine, int first, int columns, Io io, bool halves);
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
  // The front half (loads, contact checks) and the back half (force updates, movement updates,
  // stores) of a step.
  enum Half : uint8_t { kFront, kBack, kHalves };
  static constexpr int kWhole = kHalves;  // a pool task: the whole step on one worker
  static Half half_of(int op) { return op <= kContactCheck ? kFront : kBack; }
  // Who waits: the replaying side, or a half waiting for the other.
  enum Waiter : uint8_t { kReplay, kFrontWaits, kBackWaits, kWaiters };
  struct Call {
    int i;  // local column
    Op op;
  };
  void run(Half h);  // on a worker: one half's calls of the step
  void run_whole();  // on a worker: the step's calls in the sequential order
  void call(const Call& c);
  void completed(Half h, int done);  // publishes a half's progress
  void failed();                     // the current exception is the step's error
  // Until `h` has completed its call number s (its m_done > s); the waiter sleeps until `batch`
  // more are done. The replaying side rethrows what the step threw; a half whose other half
  // failed stops (Stopped).
  void wait_call(Waiter who, Half h, int s, int batch);
  void published(Half h, int done);  // after a call: wakes a waiter whose mark is passed
  int index(int i, Op op) const { return m_seq[static_cast<size_t>(i) * kOps + op]; }
  void wait_done();
  void check_failed() const;
  void returned();  // the pool's last touch of a half of the board's step

  WorkPool& m_pool;
  ColumnEngine& m_engine;
  const int m_first, m_n;
  Io m_io;
  const bool m_halves;
  std::array<std::vector<Call>, kHalves> m_calls;  // each half's calls, in its order
  // The sequential order of ColumnEngine::run_columns: (half, position in the half's order).
  std::vector<std::pair<Half, int>> m_sequential;
  std::vector<int> m_seq;  // position of (column, op) in its half's order: i * kOps + op
  std::vector<ColumnWork> m_work;
  std::vector<int> m_pop_before, m_pop_after;
  std::vector<uint8_t> m_store_replayed;
  std::array<std::atomic<int>, kHalves> m_done{};  // calls each half completed, in its order
  std::atomic<bool> m_failed{false}, m_cancel{false};
  std::atomic<int> m_active{0};    // tasks of the step the pool holds
  std::atomic<int> m_finished{0};  // tasks that completed their calls in this step
  struct Wait {
    std::atomic<int> on{-1};   // the half waited for, -1: none
    std::atomic<int> past{0};  // wake when that half's m_done exceeds this
  };
  std::array<Wait, kWaiters> m_wait;
  std::mutex m_lock;
  std::condition_variable m_cv;
  std::exception_ptr m_error;
  bool m_running = false;
};

// The worker threads: each takes the next board step (or half of one) that was started.
class WorkPool {
 public:
  explicit WorkPool(int threads);
  ~WorkPool();

 private:
  friend class BoardWork;
  struct Task {
    BoardWork* board;
    int half;  // BoardWork::kFront, kBack or kWhole
  };
  void submit(BoardWork& b);  // the step, or both halves next to each other in the queue
  void worker();
  std::mutex m_lock;
  std::condition_variable m_wake;
  std::deque<Task> m_queue;
  bool m_stop = false;
  std::vector<std::thread> m_threads;
};

}  // namespace demvp::hw
