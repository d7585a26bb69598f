// The whole platform (sections 4.1, 4.2 and 6, Figs. 1, 2 and 11): the host PC and its memory on
// one PCI bus with platform.boards RC1000 boards. Only instantiates and binds.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <systemc>

#include "config/config.hpp"
#include "engine/column_engine.hpp"
#include "modules/board.hpp"
#include "modules/host_cpu.hpp"
#include "modules/host_memory.hpp"
#include "modules/pci_bus.hpp"
#include "scenario/scenario.hpp"

namespace demvp {

class PlatformTop : public sc_core::sc_module {
 public:
  static constexpr uint64_t kBoardWindowBase = 0x1'0000'0000ull;  // boards above host memory
  static constexpr uint64_t kBoardWindowStride = 0x0100'0000ull;  // 16 MB per board, or the
                                                                  // window rounded up to 2^k

  // software_on_host: the host runs the float reference instead of the boards.
  PlatformTop(sc_core::sc_module_name name, const Config& cfg, const Assembly& assembly,
              bool per_step, bool software_on_host = false,
              std::function<bool()> stop_requested = {});

  const Config& config() const { return m_cfg; }
  hw::ColumnEngine& engine() { return *m_engine; }
  sc::PciBus& bus() { return *m_bus; }
  sc::HostCpu& host() { return *m_host; }
  sc::HostMemory& host_memory() { return *m_hostmem; }
  sc::Board& board(int i) { return *m_boards[static_cast<size_t>(i)]; }
  int boards() const { return static_cast<int>(m_boards.size()); }

  // Checkpoint and restart (platform/checkpoint.hpp). `f` is called at every
  // step boundary where the whole platform is quiescent, with the steps done and whether the
  // run stops there: inside the control unit's FSM with one board running all steps in one
  // start, else in the host's step loop.
  void set_boundary_hook(std::function<void(int64_t steps_done, bool stopping)> f);
  // The state of every module and of the engine (not the simulated time: the caller's).
  void checkpoint(Archive& ar);

 private:
  Config m_cfg;
  Assembly m_assembly;
  bool m_per_step = false;
  std::unique_ptr<hw::ColumnEngine> m_engine;
  std::unique_ptr<sc::HostMemory> m_hostmem;
  std::unique_ptr<sc::PciBus> m_bus;
  std::vector<std::unique_ptr<sc::Board>> m_boards;
  std::vector<std::unique_ptr<sc_core::sc_signal<bool>>> m_irq;
  std::unique_ptr<sc::HostCpu> m_host;
};

}  // namespace demvp
