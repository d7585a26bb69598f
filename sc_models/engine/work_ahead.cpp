#include "engine/work_ahead.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace demvp::hw {

namespace {

// A replaying side that waits for a call sleeps until this many more calls of the half it waits
// for are done (130 to 200 columns): one wake-up per batch, not per call.
constexpr int kWakeBatch = 400;
// The front half holds at most this many columns decoded (loaded, not yet stored by the back);
// a half waiting for the other sleeps until it is kHalfBatch columns further. Fewer wake-ups
// against more decoded records: of the values tried, these gave the shortest runs of the
// benchmark at 200,000 particles (docs/performance.md, "Every core").
constexpr int kLookahead = 64;
constexpr int kHalfBatch = 24;
// Checks of the other side's progress before a waiter sleeps.
constexpr int kSpins = 256;

inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// A half that stops because the other half failed (its error is the step's).
struct Stopped {};

}  // namespace

BoardWork::BoardWork(WorkPool& pool, ColumnEngine& engine, int first, int columns, Io io,
                     bool halves)
    : m_pool(pool),
      m_engine(engine),
      m_first(first),
      m_n(columns),
      m_io(std::move(io)),
      m_halves(halves),
      m_seq(static_cast<size_t>(columns) * kOps, -1),
      m_work(static_cast<size_t>(columns)),
      m_pop_before(static_cast<size_t>(columns)),
      m_pop_after(static_cast<size_t>(columns)),
      m_store_replayed(static_cast<size_t>(columns)) {
  // The order of ColumnEngine::run_columns, split: the front loads two columns ahead of its
  // contact checks (a check needs its column and the next loaded); the back updates the forces
  // of column i and then moves and stores column i - 1 (whose neighbours' forces are done).
  auto add = [&](Half h, int i, Op op) {
    m_seq[static_cast<size_t>(i) * kOps + op] = static_cast<int>(m_calls[h].size());
    m_sequential.emplace_back(h, static_cast<int>(m_calls[h].size()));
    m_calls[h].push_back({i, op});
  };
  const int n = m_n;
  for (int i = 0; i < std::min(n, 2); ++i) add(kFront, i, kLoad);
  for (int i = 0; i < n; ++i) {
    add(kFront, i, kContactCheck);
    if (i + 2 < n) add(kFront, i + 2, kLoad);
    add(kBack, i, kForceUpdate);
    if (i > 0) {
      add(kBack, i - 1, kMovementUpdate);
      add(kBack, i - 1, kStore);
    }
  }
  if (n > 0) {
    add(kBack, n - 1, kMovementUpdate);
    add(kBack, n - 1, kStore);
  }
  // The front's lookahead decodes more columns at once than the units' six block RAMs: the
  // engine's buffers, not the hardware's (the replaying control unit keeps those).
  if (m_halves && m_engine.loaded_limit() > 0)
    m_engine.set_loaded_limit(std::max(m_engine.loaded_limit(), kLookahead));
}

BoardWork::~BoardWork() {
  m_cancel = true;
  { std::lock_guard<std::mutex> g(m_lock); }
  m_cv.notify_all();
  std::unique_lock<std::mutex> lk(m_lock);
  m_cv.wait(lk, [&] { return m_active.load() == 0; });
}

void BoardWork::step_begins() {
  if (m_running) throw std::logic_error("BoardWork::start: the step is already running");
  for (int i = 0; i < m_n; ++i) {
    m_pop_before[static_cast<size_t>(i)] = m_engine.population(m_first + i);
    m_store_replayed[static_cast<size_t>(i)] = 0;
  }
  for (std::atomic<int>& d : m_done) d.store(0);
  m_finished.store(0);
  m_running = true;
  m_active.store(m_halves ? kHalves : 1);
  m_pool.submit(*this);
}

void BoardWork::check_failed() const {
  if (m_failed.load()) std::rethrow_exception(m_error);
}

void BoardWork::wait_call(Waiter who, Half h, int s, int batch) {
  for (int r = 0; r < kSpins; ++r) {
    if (m_done[h].load() > s) return;
    spin_pause();
  }
  const int last = static_cast<int>(m_calls[h].size()) - 1;
  std::unique_lock<std::mutex> lk(m_lock);
  Wait& w = m_wait[who];
  w.past.store(std::min(s + batch, last));
  w.on.store(h);
  // The timeout only bounds a lost wake-up; the other side's notify is what ends the wait.
  while (m_done[h].load() <= s && !m_failed.load() && !m_cancel.load())
    m_cv.wait_for(lk, std::chrono::milliseconds(2));
  w.on.store(-1);
  lk.unlock();
  if (who == kReplay) {
    check_failed();
  } else if (m_done[h].load() <= s) {
    throw Stopped{};
  }
}

// Each call's work is published (m_done, seq_cst) before the waiters' marks are read, and a
// waiter sets its mark before it reads the count: no lost wake-up.
void BoardWork::published(Half h, int done) {
  for (const Wait& w : m_wait)
    if (w.on.load() == h && done > w.past.load()) {
      { std::lock_guard<std::mutex> g(m_lock); }
      m_cv.notify_all();
      return;
    }
}

void BoardWork::wait_done() {
  std::unique_lock<std::mutex> lk(m_lock);
  const int tasks = m_halves ? kHalves : 1;
  while (!(m_finished.load() == tasks && m_active.load() == 0) &&
         !(m_failed.load() && m_active.load() == 0))
    m_cv.wait_for(lk, std::chrono::milliseconds(2));
}

IfWork BoardWork::load(int k) {
  wait_call(kReplay, kFront, index(k - m_first, kLoad), kWakeBatch);
  return m_work[static_cast<size_t>(k - m_first)].load;
}

CcWork BoardWork::contact_check(int k) {
  wait_call(kReplay, kFront, index(k - m_first, kContactCheck), kWakeBatch);
  return m_work[static_cast<size_t>(k - m_first)].cc;
}

FuWork BoardWork::force_update(int k) {
  wait_call(kReplay, kBack, index(k - m_first, kForceUpdate), kWakeBatch);
  return m_work[static_cast<size_t>(k - m_first)].fu;
}

MuWork BoardWork::movement_update(int k) {
  wait_call(kReplay, kBack, index(k - m_first, kMovementUpdate), kWakeBatch);
  return m_work[static_cast<size_t>(k - m_first)].mu;
}

IfWork BoardWork::store(int k) {
  const size_t i = static_cast<size_t>(k - m_first);
  wait_call(kReplay, kBack, index(k - m_first, kStore), kWakeBatch);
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

void BoardWork::call(const Call& c) {
  const int k = m_first + c.i;
  ColumnWork& w = m_work[static_cast<size_t>(c.i)];
  switch (c.op) {
    case kLoad:
      m_io.read(k);
      w.load = m_engine.load(k);
      break;
    case kContactCheck:
      w.cc = m_engine.contact_check(k);
      break;
    case kForceUpdate:
      w.fu = m_engine.force_update(k);
      break;
    case kMovementUpdate:
      w.mu = m_engine.movement_update(k);
      break;
    case kStore:
      w.store = m_engine.store(k);
      m_pop_after[static_cast<size_t>(c.i)] = m_engine.population(k);
      m_io.write(k);  // before the store is published: the exchange reads the bytes then
      break;
    default:
      break;
  }
}

void BoardWork::completed(Half h, int done) {
  m_done[h].store(done);
  published(h, done);
}

void BoardWork::failed() {
  {
    std::lock_guard<std::mutex> g(m_lock);
    if (!m_failed.load()) {
      m_error = std::current_exception();
      m_failed.store(true);
    }
  }
  m_cv.notify_all();
}

// On a worker. The front waits for the back's store of the column kLookahead before the one it
// loads; the back waits for the front's contact check of the column whose forces it updates.
void BoardWork::run(Half h) {
  try {
    const int total = static_cast<int>(m_calls[h].size());
    for (int t = 0; t < total; ++t) {
      if (m_cancel.load()) throw std::runtime_error("the step's work was cancelled");
      const Call& c = m_calls[h][static_cast<size_t>(t)];
      if (h == kFront && c.op == kLoad && c.i >= kLookahead)
        wait_call(kFrontWaits, kBack, index(c.i - kLookahead, kStore), 3 * kHalfBatch);
      else if (h == kBack && c.op == kForceUpdate)
        wait_call(kBackWaits, kFront, index(c.i, kContactCheck), 2 * kHalfBatch);
      call(c);
      completed(h, t + 1);
    }
    // The back half ends the step: the front's calls are all done before its last force update.
    if (h == kBack && m_io.end_step) m_io.end_step();
    m_finished.fetch_add(1);
  } catch (const Stopped&) {
  } catch (...) {
    failed();
  }
}

void BoardWork::run_whole() {
  try {
    for (const auto& [h, t] : m_sequential) {
      if (m_cancel.load()) throw std::runtime_error("the step's work was cancelled");
      call(m_calls[h][static_cast<size_t>(t)]);
      completed(h, t + 1);
    }
    if (m_io.end_step) m_io.end_step();
    m_finished.fetch_add(1);
  } catch (...) {
    failed();
  }
}

void BoardWork::returned() {
  std::lock_guard<std::mutex> g(m_lock);
  m_active.fetch_sub(1);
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
    if (b.m_halves) {
      m_queue.push_back({&b, BoardWork::kFront});
      m_queue.push_back({&b, BoardWork::kBack});
    } else {
      m_queue.push_back({&b, BoardWork::kWhole});
    }
  }
  m_wake.notify_all();
}

void WorkPool::worker() {
  std::unique_lock<std::mutex> lk(m_lock);
  for (;;) {
    m_wake.wait(lk, [&] { return m_stop || !m_queue.empty(); });
    if (m_queue.empty()) return;  // stopping, nothing left
    const Task t = m_queue.front();
    m_queue.pop_front();
    lk.unlock();
    if (t.half == BoardWork::kWhole)
      t.board->run_whole();
    else
      t.board->run(static_cast<BoardWork::Half>(t.half));
    t.board->returned();
    lk.lock();
  }
}

}  // namespace demvp::hw
