// Write back unit (section 4.3.5): merges the results of the computational units into block
// RAM, one 256-bit entry per fast-clock cycle. A shared resource: jobs from the contact check,
// force update and movement update units queue in arrival order; a unit's column is complete
// when its write-back job is. Units post their job when they start, so results stream into the
// write-back unit while they are produced.
#pragma once

#include <deque>
#include <memory>

#include "modules/fpga_unit.hpp"

namespace demvp::sc {

class WriteBackUnit : public FpgaUnit {
 public:
  struct Job {
    uint64_t entries = 0;
    int column = -1;
    bool done = false;
    sc_core::sc_event finished;
  };

  SC_HAS_PROCESS(WriteBackUnit);
  WriteBackUnit(sc_core::sc_module_name name, double clock_hz) : FpgaUnit(name, clock_hz) {
    SC_THREAD(serve);
  }

  std::shared_ptr<Job> post(uint64_t entries, int column) {
    auto j = std::make_shared<Job>();
    j->entries = entries;
    j->column = column;
    m_queue.push_back(j);
    m_arrival.notify(sc_core::SC_ZERO_TIME);
    return j;
  }

 private:
  void serve() {
    for (;;) {
      while (m_queue.empty()) sc_core::wait(m_arrival);
      std::shared_ptr<Job> j = m_queue.front();
      m_queue.pop_front();
      work(j->column, cycles(static_cast<double>(j->entries)));
      j->done = true;
      j->finished.notify(sc_core::SC_ZERO_TIME);
    }
  }
  std::deque<std::shared_ptr<Job>> m_queue;
  sc_core::sc_event m_arrival;
};

}  // namespace demvp::sc
