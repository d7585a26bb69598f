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
  // Every board's engine (one per board), read as one for the report and the outputs.
  hw::EngineSet& engine() { return *m_engine; }
  sc::PciBus& bus() { return *m_bus; }
  sc::HostCpu& host() { return *m_host; }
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

  // One flipped bit of SRAM (--inject-fault): bank `bank` of board `board`, at byte `offset`,
  // bit `bit`, at the step boundary after `step` steps (docs/robustness.md).
  // With `side` >= 0 the fault is in flight instead: the edge column board `board` sends to its
  // left (side 0) or right (1) neighbour in step `step` (counted from 1) has bit `bit` of byte
  // `offset` of its records flipped on the way (it lands in the neighbour's halo area).
  // With `bram` >= 0 the fault is in a block RAM: bit `bit` of byte `offset` of block-RAM slot
  // `bram`'s contents in the paper's record layout (two 256-bit entries a particle, 16-bit words
  // in the field order of sc_models/engine/record.hpp; a third entry past six slots), flipped
  // when the interface unit has loaded a column into that slot in step `step` (counted from 1).
  struct Fault {
    int board = 0, bank = 0;
    int side = -1;
    int bram = -1;
    std::string field;  // block RAM: the field the bit lies in, and what it did
    uint64_t offset = 0;
    int bit = 0;
    int64_t step = 0;
    bool done = false;
    // Where it landed, noted when injected: the column whose area holds the byte (-1: none),
    // the record it hit (-1: the area's unused part) and that record's particle.
    int column = -1;
    int64_t record = -1;
    uint32_t id = 0;
    // The SRAM watch on the flipped byte (sc::SramBank::watch): board, bank, index (-1: none).
    int watch_board = -1, watch_bank = -1, watch = -1;
  };
  // Whether the hardware read a fault's flipped bit before it was overwritten: 1 read, 0 written
  // over first or never accessed again, -1 not watched (a block-RAM fault, one not injected).
  int fault_read(const Fault& f);
  void add_fault(const Fault& f);
  const std::vector<Fault>& faults() const { return m_faults; }
  // After the run: the records the host read back over PCI replace the engine's copy.
  void adopt_readback();
  // The particles as the platform's memories hold them at this step boundary, read by the host
  // through the PCI bus's debug path (untimed: observing does not change the run's timing): the
  // boards' SRAM, or before the download (`before_download`) the host's own buffer. What the
  // periodic outputs (--vtk-every, --png-every, --debugger) show. The identities, and the slots'
  // distance fields the SRAM record does not carry, are the engine's (docs/record-layout.md).
  const hw::EngineView& observed(bool before_download = false);
  uint64_t record_bytes() const { return m_record_bytes; }
  uint64_t column_bytes() const { return m_column_bytes; }

 private:
  Config m_cfg;
  Assembly m_assembly;  // with the software on the host model only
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
  std::vector<hw::Record> m_halo_buf;
  std::vector<Fault> m_faults;
  std::vector<std::function<void(int64_t, bool)>> m_boundary_hooks;
  // The constructor's steps, in order.
  void make_record();
  void make_host_memory();
  void make_bus();
  sc::HostCpu::Params host_params(bool software_on_host, const std::function<bool()>& stop_requested);
  void add_board(int b, sc::HostCpu::Params& hp, const std::function<bool()>& stop_requested);
  void connect_engine();
  bool exchange_via_host() const;
  uint64_t particle_bytes() const;  // the host buffer's particle part: a full column per column
  void step_boundary();
  // The neighbours' edge columns, whole, into every board's halo areas and engine: from the
  // host's buffer for the first step (the host holds every column), from the owner's SRAM on
  // a restart. Untimed.
  void deliver_halos(bool from_host);
  // A board's halo area `which` takes the arrivals of the neighbour's edge column k after the
  // kept records the exchange delivered; then the board's engine reads the column from there.
  void read_halos();
  void carry_movers(int from, int to, int k, int side, std::vector<hw::Record>& recs);
  void copy_records(sc::Board& src, int k, size_t from, size_t n, sc::Board& dst, int which);
  std::vector<uint8_t> m_bytes;
  std::vector<uint64_t> m_board_base;
  std::unique_ptr<hw::ColumnsView> m_view;
  void debug_read(uint64_t address, uint8_t* data, size_t bytes);
  static void flip_bit(sc::SramBank& bank, uint64_t offset, int bit);
  void watch_fault(Fault& f, int board, int bank, uint64_t offset);
  void note_hit(Fault& f, int column, uint64_t in_area, int records);
  void inject(Fault& f);
  void bram_loaded(int board, int column);
 public:
  // Bytes a particle takes in a block-RAM slot (the paper's layout), and a slot's bytes.
  uint64_t bram_record_bytes() const;
 private:
  void in_flight(size_t board, int which, int64_t step);
};

}  // namespace demvp
