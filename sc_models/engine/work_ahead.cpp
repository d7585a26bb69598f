#include "engine/work_ahead.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace demvp::hw {

namespace {

// A replaying side that waits for a call sleeps until this many more calls are done (about 16
// columns): one wake-up per batch, not per call.
constexpr int kWakeBatch = 80;

// The calls of one board's step on local columns 0..n-1, in ColumnEngine::run_columns' order
// (op: 0 load, 1 contact check, 2 force update, 3 movement update, 4 store).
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

}  // namespace

BoardWork::BoardWork(WorkPool& pool, ColumnEngine& engine, int first, int columns, Io io)
    : m_pool(pool),
      m_engine(engine),
      m_first(first),
      m_n(columns),
      m_io(std::move(io)),
      m_seq(static_cast<size_t>(columns) * kOps, -1),
      m_work(static_cast<size_t>(columns)),
      m_pop_before(static_cast<size_t>(columns)),
      m_pop_after(static_cast<size_t>(columns)),
      m_store_replayed(static_cast<size_t>(columns)) {
  for_each_call(m_n, [&](int i, int op) { m_seq[static_cast<size_t>(i) * kOps + static_cast<size_t>(op)] = m_calls++; });
}

BoardWork::~BoardWork() {
  m_cancel = true;
  std::unique_lock<std::mutex> lk(m_lock);
  m_cv.wait(lk, [&] { return m_active.load() == 0; });
}

void BoardWork::step_begins() {
  if (m_running) throw std::logic_error("BoardWork::start: the step is already running");
  for (int i = 0; i < m_n; ++i) {
    m_pop_before[static_cast<size_t>(i)] = m_engine.population(m_first + i);
    m_store_replayed[static_cast<size_t>(i)] = 0;
  }
  m_ops_done.store(0);
  m_done.store(false);
  m_running = true;
  m_active.store(1);
  m_pool.submit(*this);
}

void BoardWork::check_failed() const {
  if (m_failed.load()) std::rethrow_exception(m_error);
}

void BoardWork::wait_op(int i, Op op) {
  const int s = m_seq[static_cast<size_t>(i) * kOps + op];
  for (int r = 0; r < 256; ++r)
    if (m_ops_done.load() > s) return;
  std::unique_lock<std::mutex> lk(m_lock);
  m_wake_at.store(std::min(s + kWakeBatch, m_calls - 1));
  m_waiting.store(1);
  // The timeout only bounds a lost wake-up; the worker's notify is what ends the wait.
  while (m_ops_done.load() <= s && !m_failed.load()) m_cv.wait_for(lk, std::chrono::milliseconds(2));
  m_waiting.store(0);
  m_wake_at.store(-1);
  lk.unlock();
  check_failed();
}

void BoardWork::wait_done() {
  std::unique_lock<std::mutex> lk(m_lock);
  m_waiting.store(1);
  while (!(m_done.load() && m_active.load() == 0)) m_cv.wait_for(lk, std::chrono::milliseconds(2));
  m_waiting.store(0);
}

IfWork BoardWork::load(int k) {
  wait_op(k - m_first, kLoad);
  return m_work[static_cast<size_t>(k - m_first)].load;
}

CcWork BoardWork::contact_check(int k) {
  wait_op(k - m_first, kContactCheck);
  return m_work[static_cast<size_t>(k - m_first)].cc;
}

FuWork BoardWork::force_update(int k) {
  wait_op(k - m_first, kForceUpdate);
  return m_work[static_cast<size_t>(k - m_first)].fu;
}

MuWork BoardWork::movement_update(int k) {
  wait_op(k - m_first, kMovementUpdate);
  return m_work[static_cast<size_t>(k - m_first)].mu;
}

IfWork BoardWork::store(int k) {
  const size_t i = static_cast<size_t>(k - m_first);
  wait_op(k - m_first, kStore);
  m_store_replayed[i] = 1;
  return m_work[i].store;
}

void BoardWork::step_ends(bool) {
  wait_done();
  m_running = false;
  check_failed();
}

int BoardWork::population(int k) const {
  if (!m_running) return m_engine.population(k);
  const size_t i = static_cast<size_t>(k - m_first);
  return m_store_replayed[i] ? m_pop_after[i] : m_pop_before[i];
}

// On a worker. Each call's work is published (m_ops_done, seq_cst) before the waiting flag is
// read, and the waiting side sets the flag before it reads the count: no lost wake-up.
void BoardWork::run() {
  try {
    for_each_call(m_n, [&](int i, int op) {
      if (m_cancel.load()) throw std::runtime_error("the step's work was cancelled");
      const int k = m_first + i;
      ColumnWork& w = m_work[static_cast<size_t>(i)];
      switch (op) {
        case kLoad:
          m_io.read(k);
          w.load = m_engine.load(k);
          break;
        case kContactCheck: w.cc = m_engine.contact_check(k); break;
        case kForceUpdate: w.fu = m_engine.force_update(k); break;
        case kMovementUpdate: w.mu = m_engine.movement_update(k); break;
        case kStore:
          w.store = m_engine.store(k);
          m_pop_after[static_cast<size_t>(i)] = m_engine.population(k);
          m_io.write(k);  // before the store is published: the exchange reads the bytes then
          break;
        default: break;
      }
      const int done = m_ops_done.load(std::memory_order_relaxed) + 1;
      m_ops_done.store(done);
      if (m_waiting.load() && done > m_wake_at.load()) {
        { std::lock_guard<std::mutex> g(m_lock); }
        m_cv.notify_all();
      }
    });
    if (m_io.end_step) m_io.end_step();
  } catch (...) {
    m_error = std::current_exception();
    m_failed.store(true);
  }
  m_done.store(true);
}

void BoardWork::returned() {
  std::lock_guard<std::mutex> g(m_lock);
  m_active.store(0);
  m_cv.notify_all();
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
    m_queue.push_back(&b);
  }
  m_wake.notify_one();
}

void WorkPool::worker() {
  std::unique_lock<std::mutex> lk(m_lock);
  for (;;) {
    m_wake.wait(lk, [&] { return m_stop || !m_queue.empty(); });
    if (m_queue.empty()) return;  // stopping, nothing left
    BoardWork* b = m_queue.front();
    m_queue.pop_front();
    lk.unlock();
    b->run();
    b->returned();
    lk.lock();
  }
}

}  // namespace demvp::hw
