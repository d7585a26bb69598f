// The whole platform (sections 4.1, 4.2 and 6, Figs. 1, 2 and 11): the host PC and its memory on
// one PCI bus with platform.boards RC1000 boards. Only instantiates and binds.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "config/config.hpp"
#include "engine/column_engine.hpp"
#include "engine/engine_set.hpp"
#include "engine/sram_record.hpp"
#include "engine/work_ahead.hpp"
#include "modules/board.hpp"
#include "modules/host_cpu.hpp"
#include "modules/host_memory.hpp"
#include "modules/pci_bus.hpp"
#include "scenario/scenario.hpp"
#include "top/edge_exchange.hpp"
#include "top/fault_injector.hpp"
#include "top/host_software.hpp"
#include "top/readout.hpp"

namespace demvp {

class PlatformTop : public sc_core::sc_module {
 public:
  static constexpr uint64_t kBoardWindowBase = 0x1'0000'0000ull;  // boards above host memory
  static constexpr uint64_t kBoardWindowStride = 0x0100'0000ull;  // 16 MB per board, or the
                                                                  // window rounded up to 2^k

  // software_on_host: the host runs the float reference instead of the boards. `engines_built`
  // (if set) is called once the boards' engines hold the particles, before the host's buffer is
  // filled: the top does not read `assembly` after it, so the caller may give it back there.
  PlatformTop(sc_core::sc_module_name name, const Config& cfg, const Assembly& assembly,
              bool per_step, bool software_on_host = false,
              std::function<bool()> stop_requested = {},
              const std::function<void()>& engines_built = {});

  const Config& config() const { return m_cfg; }
  // Every board's engine (one per board), read as one for the report and the outputs.
  hw::EngineSet& engine() { return *m_engine; }
  sc::PciBus& bus() { return *m_bus; }
  sc::HostCpu& host() { return *m_host; }
  // The software the host runs instead of the boards (null: the boards run).
  const ReferenceOnHost* software() const { return m_software.get(); }
  sc::HostMemory& host_memory() { return *m_hostmem; }
  sc::Board& board(int i) { return *m_boards[static_cast<size_t>(i)]; }
  int boards() const { return static_cast<int>(m_boards.size()); }

  // Checkpoint and restart (platform/top/checkpoint.hpp). `f` is called at every
  // step boundary where the whole platform is quiescent, with the steps done and whether the
  // run stops there: inside the control unit's FSM with one board running all steps in one
  // start, else in the host's step loop.
  // Several hooks are called in the order they were added.
  void set_boundary_hook(std::function<void(int64_t steps_done, bool stopping)> f);

  // Each board's functional work on `threads` worker threads, ahead of its timed units
  // (engine/work_ahead.hpp); the simulated times, the physics and every count stay those of
  // one thread. Fewer than 2: none (the units call the engine). A run with a block-RAM fault
  // stays on one thread: the fault's slot is the FSM's choice at its simulated time. After the
  // faults are added, before the simulation starts.
  void use_threads(int threads);
  // The state of every module and of the engine (not the simulated time: the caller's).
  void checkpoint(Archive& ar);

  // The modules beside the boards: the faults injected into the memories (--inject-fault), the
  // untimed part of the exchange between boards, and what the memories hold read by the host.
  FaultInjector& fault_injector() { return *m_faults; }
  EdgeExchange& exchange() { return *m_exchange; }
  MemoryReadout& readout() { return *m_readout; }
  uint64_t record_bytes() const { return m_record_bytes; }
  uint64_t column_bytes() const { return m_column_bytes; }

 private:
  Config m_cfg;
  std::unique_ptr<ReferenceOnHost> m_software;  // with the software on the host model only
  bool m_per_step = false;
  std::unique_ptr<hw::EngineSet> m_engine;
  std::unique_ptr<hw::SramRecord> m_record;  // before the boards, which refer to it
  std::unique_ptr<sc::HostMemory> m_hostmem;
  std::unique_ptr<sc::PciBus> m_bus;
  std::unique_ptr<hw::WorkPool> m_pool;  // before the boards: destroyed after their work
  std::vector<std::unique_ptr<sc::Board>> m_boards;
  std::vector<std::unique_ptr<sc_core::sc_signal<bool>>> m_irq;
  std::unique_ptr<sc::HostCpu> m_host;
  uint64_t m_record_bytes = 0, m_column_bytes = 0;
  std::unique_ptr<FaultInjector> m_faults;
  std::unique_ptr<EdgeExchange> m_exchange;
  std::unique_ptr<MemoryReadout> m_readout;
  std::vector<uint64_t> m_board_base;
  std::vector<std::function<void(int64_t, bool)>> m_boundary_hooks;
  // The constructor's steps, in order.
  void make_record();
  void make_host_memory();
  void make_bus();
  sc::HostCpu::Params host_params(const std::function<bool()>& stop_requested);
  void add_board(int b, sc::HostCpu::Params& hp, const std::function<bool()>& stop_requested);
  void make_beside_boards();
  void connect_engine();
  bool exchange_via_host() const;
  uint64_t particle_bytes() const;  // the host buffer's particle part: a full column per column
};

}  // namespace demvp
