// Progress of a run on a terminal (dem_platform, when stderr is one): steps done, simulated
// time, wall time, estimated time left, at most twice a second, on one line that is cleared at
// the end.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

#include <systemc>

namespace demvp {

class Progress : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Progress);
  Progress(sc_core::sc_module_name n, const sc_core::sc_signal<int>& step, int64_t first, int64_t steps)
      : sc_core::sc_module(n), m_step(step), m_first(first), m_steps(steps),
        m_t0(std::chrono::steady_clock::now()) {
    SC_METHOD(tick);
    sensitive << m_step;
    dont_initialize();
  }
  ~Progress() override {
    if (m_printed) std::fprintf(stderr, "\r%78s\r", "");
  }

 private:
  void tick() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count();
    if (wall - m_last < 0.5) return;
    m_last = wall;
    const int64_t s = m_step.read();
    const double left = s > m_first ? wall * static_cast<double>(m_steps - s) / static_cast<double>(s - m_first) : 0;
    std::fprintf(stderr, "\rstep %lld/%lld  simulated %.4g s  wall %.1f s  left ~%.0f s   ",
                 static_cast<long long>(s), static_cast<long long>(m_steps),
                 sc_core::sc_time_stamp().to_seconds(), wall, left);
    m_printed = true;
  }
  const sc_core::sc_signal<int>& m_step;
  int64_t m_first, m_steps;  // a restarted run begins at m_first
  std::chrono::steady_clock::time_point m_t0;
  double m_last = 0;
  bool m_printed = false;
};

}  // namespace demvp
