#include "engine/work_ahead.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace demvp::hw {

namespace {

constexpr int kAhead = 64;  // columns the unpacking may run ahead of the engine's loads
// A replaying side that waits for a call sleeps until this many more calls are done (about 16
// columns): one wake-up per batch, not per call.
constexpr int kWakeBatch = 80;

// The calls of one board's step on local columns 0..n-1, in ColumnEngine::run_columns' order.
template <class F>
void for_each_call(int n, F&& f) {
  if (n <= 0) return;
  f(0, 0);
  if (n > 1) f(1, 0);
  for (int i = 0; i < n; ++i) {
    f(i, 1);
    f(i, 2);
    if (i > 0) {
      f(i - 1, 3);
      f(i - 1, 4);
    }
    if (i + 2 < n) f(i + 2, 0);
  }
  f(n - 1, 3);
  f(n - 1, 4);
}

// An idle thread: yields a few times, then sleeps (the other threads need the cores).
void backoff(int& round) {
  ++round;
  if (round < 4) std::this_thread::yield();
  else std::this_thread::sleep_for(std::chrono::microseconds(50));
}

}  // namespace

BoardWork::BoardWork(WorkPool& pool, ColumnEngine& engine, int first, int columns, Io io, bool edge_bytes_at_store)
    : m_pool(pool),
      m_engine(engine),
      m_first(first),
      m_n(columns),
      m_io(std::move(io)),
      m_edge_bytes_at_store(edge_bytes_at_store),
      m_seq(static_cast<size_t>(columns) * kOps, -1),
      m_work(static_cast<size_t>(columns)),
      m_pop_before(static_cast<size_t>(columns)),
      m_pop_after(static_cast<size_t>(columns)),
      m_store_replayed(static_cast<size_t>(columns)),
      m_buf(static_cast<size_t>(std::min(columns, kAhead) > 0 ? std::min(columns, kAhead) : 1)),
      m_unpack_state(new std::atomic<uint8_t>[static_cast<size_t>(columns)]),
      m_pack_state(new std::atomic<uint8_t>[static_cast<size_t>(columns)]) {
  int c = 0;
  for_each_call(m_n, [&](int i, int op) { m_seq[static_cast<size_t>(i) * kOps + static_cast<size_t>(op)] = c++; });
  m_calls = c;
}

BoardWork::~BoardWork() {
  m_cancel = true;
  int r = 0;
  while (m_active.load(std::memory_order_seq_cst) > 0) backoff(r);
  std::lock_guard<std::mutex> g(m_wait_lock);  // the last task_returned() has let it go
}

// The pool's last touch of the board for a task: under the lock, so that the board outlives it.
void BoardWork::task_returned() {
  std::lock_guard<std::mutex> g(m_wait_lock);
  m_active.fetch_sub(1, std::memory_order_seq_cst);
  m_wait_cv.notify_all();
}

void BoardWork::start() {
  if (m_running) throw std::logic_error("BoardWork::start: the step is already running");
  for (int i = 0; i < m_n; ++i) {
    m_pop_before[static_cast<size_t>(i)] = m_engine.population(m_first + i);
    m_store_replayed[static_cast<size_t>(i)] = 0;
    m_unpack_state[static_cast<size_t>(i)].store(0, std::memory_order_relaxed);
    m_pack_state[static_cast<size_t>(i)].store(0, std::memory_order_relaxed);
  }
  m_ops_done.store(0, std::memory_order_relaxed);
  m_loads_done.store(0, std::memory_order_relaxed);
  m_stores_done.store(0, std::memory_order_relaxed);
  m_packs_done.store(0, std::memory_order_relaxed);
  m_chain_done.store(false, std::memory_order_relaxed);
  m_next_unpack = m_next_pack = 0;
  m_running = true;
  m_active.store(2, std::memory_order_release);
  m_pool.submit(*this);
}

void BoardWork::check_failed() const {
  if (m_failed.load(std::memory_order_acquire)) std::rethrow_exception(m_error);
}

void BoardWork::fail(std::exception_ptr e) {
  {
    std::lock_guard<std::mutex> g(m_error_lock);
    if (!m_error) m_error = e;
  }
  m_failed.store(true, std::memory_order_seq_cst);
  wake();
}

void BoardWork::wait_for(const std::function<bool()>& ready, bool io) const {
  auto over = [&] { return ready() || m_failed.load(std::memory_order_seq_cst); };
  for (int i = 0; i < 256; ++i)
    if (over()) return check_failed();
  std::atomic<int>& waiting = io ? m_waiting_io : m_waiting;
  std::unique_lock<std::mutex> lk(m_wait_lock);
  waiting.fetch_add(1, std::memory_order_seq_cst);
  // The timeout only bounds a lost wake-up; notify() is what ends the wait.
  while (!over()) m_wait_cv.wait_for(lk, std::chrono::milliseconds(2));
  waiting.fetch_sub(1, std::memory_order_seq_cst);
  lk.unlock();
  check_failed();
}

// After every step of progress (a call, an unpack, a pack, the end, a failure): wakes waiters.
// The progress itself was stored with seq_cst before m_waiting is read (no lost wake-up).
void BoardWork::notify() {
  if (m_waiting.load(std::memory_order_seq_cst) == 0) return;
  wake();
}

void BoardWork::notify_io() {
  if (m_waiting_io.load(std::memory_order_seq_cst) == 0) return;
  wake();
}

void BoardWork::wake() {
  { std::lock_guard<std::mutex> g(m_wait_lock); }
  m_wait_cv.notify_all();
}

void BoardWork::wait_op(int i, Op op) const {
  const int s = m_seq[static_cast<size_t>(i) * kOps + op];
  if (m_ops_done.load(std::memory_order_acquire) > s) return;
  m_wake_at.store(std::min(s + kWakeBatch, m_calls - 1), std::memory_order_seq_cst);
  wait_for([&] { return m_ops_done.load(std::memory_order_seq_cst) > s; });
  m_wake_at.store(-1, std::memory_order_seq_cst);
}

const IfWork& BoardWork::load(int k) {
  const int i = k - m_first;
  wait_op(i, kLoad);
  return m_work[static_cast<size_t>(i)].load;
}

const CcWork& BoardWork::contact_check(int k) {
  const int i = k - m_first;
  wait_op(i, kCc);
  return m_work[static_cast<size_t>(i)].cc;
}

const FuWork& BoardWork::force_update(int k) {
  const int i = k - m_first;
  wait_op(i, kFu);
  return m_work[static_cast<size_t>(i)].fu;
}

const MuWork& BoardWork::movement_update(int k) {
  const int i = k - m_first;
  wait_op(i, kMu);
  return m_work[static_cast<size_t>(i)].mu;
}

const IfWork& BoardWork::store(int k) {
  const int i = k - m_first;
  wait_op(i, kStore);
  m_store_replayed[static_cast<size_t>(i)] = 1;
  if (m_edge_bytes_at_store && (i == 0 || i == m_n - 1)) {
    if (claim_pack(i)) pack(i);
    wait_for([&] { return m_pack_state[static_cast<size_t>(i)].load(std::memory_order_seq_cst) == 3; }, true);
  }
  return m_work[static_cast<size_t>(i)].store;
}

void BoardWork::finish() {
  wait_for([&] {
    return m_chain_done.load(std::memory_order_acquire) && m_active.load(std::memory_order_acquire) == 0;
  });
  m_running = false;
}

int BoardWork::population(int k) const {
  if (!m_running) return m_engine.population(k);
  const size_t i = static_cast<size_t>(k - m_first);
  return m_store_replayed[i] ? m_pop_after[i] : m_pop_before[i];
}

void BoardWork::unpack(int i) {
  try {
    m_io.read(m_first + i, static_cast<size_t>(m_pop_before[static_cast<size_t>(i)]), m_buf[slot(i)]);
  } catch (...) {
    fail(std::current_exception());
    throw;
  }
  m_unpack_state[static_cast<size_t>(i)].store(2, std::memory_order_seq_cst);
  notify_io();
}

bool BoardWork::claim_pack(int i) {
  uint8_t stored = 1;
  return m_pack_state[static_cast<size_t>(i)].compare_exchange_strong(stored, 2, std::memory_order_acq_rel);
}

void BoardWork::pack(int i) {
  try {
    m_io.write(m_first + i);
  } catch (...) {
    fail(std::current_exception());
    throw;
  }
  m_pack_state[static_cast<size_t>(i)].store(3, std::memory_order_seq_cst);
  m_packs_done.fetch_add(1, std::memory_order_seq_cst);
  notify_io();
}

void BoardWork::run_chain() {
  auto published = [this] {
    const int done = m_ops_done.load(std::memory_order_relaxed) + 1;
    m_ops_done.store(done, std::memory_order_seq_cst);
    if (done > m_wake_at.load(std::memory_order_seq_cst)) notify();
  };
  try {
    for_each_call(m_n, [&](int i, int op) {
      if (m_cancel.load(std::memory_order_relaxed)) throw std::runtime_error("the step's work was cancelled");
      const int k = m_first + i;
      ColumnWork& w = m_work[static_cast<size_t>(i)];
      switch (op) {
        case kLoad: {
          uint8_t todo = 0;
          if (m_unpack_state[static_cast<size_t>(i)].compare_exchange_strong(todo, 1, std::memory_order_acq_rel)) unpack(i);
          else wait_for([&] { return m_unpack_state[static_cast<size_t>(i)].load(std::memory_order_seq_cst) == 2; }, true);
          m_engine.put_column(k, m_buf[slot(i)]);
          if (m_io.loaded) m_io.loaded(k);
          w.load = m_engine.load(k);
          m_loads_done.store(i + 1, std::memory_order_release);
          break;
        }
        case kCc: w.cc = m_engine.contact_check(k); break;
        case kFu: w.fu = m_engine.force_update(k); break;
        case kMu: w.mu = m_engine.movement_update(k); break;
        case kStore:
          w.store = m_engine.store(k);
          m_pop_after[static_cast<size_t>(i)] = m_engine.population(k);
          // Packed here, while the records are in this core's cache (packing them on another
          // core costs about twice as much).
          m_pack_state[static_cast<size_t>(i)].store(1, std::memory_order_release);
          m_stores_done.store(i + 1, std::memory_order_release);
          if (claim_pack(i)) pack(i);
          break;
        default: break;
      }
      published();
    });
    for (int i = 0; i < m_n; ++i)
      if (claim_pack(i)) pack(i);
    wait_for([&] { return m_packs_done.load(std::memory_order_seq_cst) == m_n; }, true);
    if (m_io.end_step) m_io.end_step();
  } catch (...) {
    fail(std::current_exception());
  }
  m_chain_done.store(true, std::memory_order_seq_cst);
  wake();
}

// True when the board needs no more slices (every pack claimed, or the step failed).
bool BoardWork::run_io_slice() {
  if (m_failed.load(std::memory_order_acquire) || m_cancel.load(std::memory_order_relaxed)) return true;
  try {
    for (;;) {
      const int i = m_next_unpack;
      if (i >= m_n || i >= m_loads_done.load(std::memory_order_acquire) + static_cast<int>(m_buf.size())) break;
      m_next_unpack = i + 1;
      uint8_t todo = 0;
      if (m_unpack_state[static_cast<size_t>(i)].compare_exchange_strong(todo, 1, std::memory_order_acq_rel)) unpack(i);
    }
    for (;;) {
      const int i = m_next_pack;
      if (i >= m_stores_done.load(std::memory_order_acquire)) break;
      m_next_pack = i + 1;
      if (claim_pack(i)) pack(i);
    }
  } catch (...) {
    fail(std::current_exception());
    return true;
  }
  return m_next_pack >= m_n || m_chain_done.load(std::memory_order_acquire);
}

WorkPool::WorkPool(int threads) {
  if (threads < 1) throw std::invalid_argument("WorkPool: at least one thread");
  for (int t = 0; t < threads; ++t) m_threads.emplace_back([this] { worker(); });
}

WorkPool::~WorkPool() {
  {
    std::lock_guard<std::mutex> g(m_lock);
    m_stop = true;
  }
  m_wake.notify_all();
  for (std::thread& t : m_threads) t.join();
}

void WorkPool::submit(BoardWork& b) {
  {
    std::lock_guard<std::mutex> g(m_lock);
    m_chains.push_back({&b, true});
    m_io.push_back({&b, false});
  }
  m_wake.notify_all();
}

void WorkPool::worker() {
  std::unique_lock<std::mutex> lk(m_lock);
  int idle = 0;  // io slices in a row that found nothing to do
  for (;;) {
    if (m_stop) return;
    if (!m_chains.empty()) {
      BoardWork* b = m_chains.front().board;
      m_chains.pop_front();
      lk.unlock();
      b->run_chain();
      b->task_returned();
      lk.lock();
      idle = 0;
      continue;
    }
    if (!m_io.empty()) {
      BoardWork* b = m_io.front().board;
      m_io.pop_front();
      lk.unlock();
      const int packs = b->m_next_pack, unpacks = b->m_next_unpack;
      const bool finished = b->run_io_slice();
      const bool progressed = b->m_next_pack != packs || b->m_next_unpack != unpacks;
      if (finished) b->task_returned();
      lk.lock();
      if (!finished) m_io.push_back({b, false});
      idle = progressed ? 0 : idle + 1;
      if (idle > 0) {
        lk.unlock();
        backoff(idle);
        lk.lock();
      }
      continue;
    }
    idle = 0;
    m_wake.wait(lk);
  }
}

}  // namespace demvp::hw
