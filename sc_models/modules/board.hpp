// One Celoxica RC1000-PP board (section 4.1, Fig. 1): PCI-PCI bridge, register file, DMA
// controller, four SRAM banks, and the Virtex FPGA with the DEM design of Fig. 3 (control unit, contact check units,
// force update, movement update, write back and interface units, six dual-port block RAMs).
// This module only instantiates and binds; the FPGA's units come from the unit table
// (sc_models/modules/unit_table.hpp), in its order.
#pragma once

#include <memory>
#include <vector>

#include "config/params/fpga.hpp"
#include "config/params/pci.hpp"
#include "config/params/sram.hpp"
#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"
#include "engine/work_ahead.hpp"
#include "modules/block_ram.hpp"
#include "modules/column_layout.hpp"
#include "modules/compute_units.hpp"
#include "modules/control_unit.hpp"
#include "modules/dma_engine.hpp"
#include "modules/pci_bridge.hpp"
#include "modules/register_file.hpp"
#include "modules/sram_bank.hpp"
#include "modules/unit_table.hpp"
#include "modules/write_back_unit.hpp"

namespace demvp::sc {

class Board : public sc_core::sc_module {
 public:
  // One unit of the FPGA as built from a row of the unit table (replica: its index among the
  // row's units; name: the row's name, with the index when the row has several).
  struct Unit {
    const UnitSpec* spec;
    int replica;
    std::string name;
    std::unique_ptr<FpgaUnit> unit;
  };

  static constexpr int kBramSlots = hw::kBramSlots;

  sc_core::sc_out<bool> irq_o;

  // The board holds the engine's columns [first_column, first_column + columns).
  // `record`: the SRAM record every column area holds (the platform's, which outlives the board).
  // Its FPGA, SRAM banks, bridge and DMA engine as the [fpga], [sram] and [pci] parameters say.
  Board(sc_core::sc_module_name name, const FpgaConfig& fpga, const SramConfig& sram,
        const PciConfig& pci, hw::ColumnEngine& engine, const hw::SramRecord& record,
        int first_column, int columns, bool owns_step_end);

  // Where column k lives in SRAM (Eq. 9: columns per bank = bank bytes / (capacity x record)):
  // bank and byte offset. With the paper schedule consecutive columns alternate between the two
  // banks of a pair (docs/architecture.md, "SRAM layout"); with the dataflow schedule each bank
  // holds consecutive columns.
  std::pair<int, uint64_t> column_location(int k) const { return m_layout.column(k); }
  int columns_per_bank() const { return m_layout.columns_per_bank; }
  int first_column() const { return m_first; }
  int columns() const { return m_ncols; }
  const ColumnLayout& layout() const { return m_layout; }
  // Where a neighbour's edge column lands (which: 0 left, 1 right): the first two column areas,
  // in the banks the FPGA releases once it has moved on and re-acquires first in the next step
  // (Fig. 12).
  std::pair<int, uint64_t> halo_location(int which) const { return m_layout.halo(which); }

  PciBridge& bridge() { return *m_bridge; }
  RegisterFile& registers() { return *m_regs; }
  DmaEngine& dma() { return *m_dma; }
  SramBank& bank(int i) { return *m_banks[static_cast<size_t>(i)]; }
  int banks() const { return static_cast<int>(m_banks.size()); }
  ControlUnit& control() { return *m_control; }
  // Every unit of the unit table, in its order.
  const std::vector<Unit>& units() const { return m_units; }
  ForceUpdateUnit& force_update() { return *m_fu; }
  MovementUpdateUnit& movement_update() { return *m_mu; }
  InterfaceUnit& interface_unit() { return *m_ifu; }
  WriteBackUnit& write_back() { return *m_wb; }
  ContactCheckUnit& ccu(int i) { return *m_ccus[static_cast<size_t>(i)]; }
  int ccus() const { return static_cast<int>(m_ccus.size()); }
  BlockRam& bram(int i) { return *m_brams[static_cast<size_t>(i)]; }
  hw::ColumnEngine& engine() { return m_engine; }
  // The SRAM record every column area holds (fpga.record_layout, docs/record-layout.md).
  const hw::SramRecord& record() const { return m_record; }
  uint64_t column_bytes() const { return m_column_bytes; }
  // The step boundary's records in SRAM, with no time of their own (docs/architecture.md,
  // "Where a particle's bytes are"): the arrivals each column took in are written after its
  // kept records (their words were charged in the store that handed them over), and a
  // neighbour's edge column is read from the halo area its exchange filled. All columns:
  // write_all (a restart, whose checkpoint holds the engine's state).
  void write_arrivals();
  void read_halo(int which, size_t records, std::vector<hw::Record>& out);
  void write_all();
  // The column whose area holds byte `offset` of bank `bank` (-1: none) and the byte's offset
  // in that area.
  int column_at(int bank, uint64_t offset, uint64_t& in_area) const;
  // The board's functional work on the pool's threads, ahead of its units (engine/work_ahead.hpp):
  // `end_step` is the step boundary when the board runs it (one board); `halves`: a step's work
  // runs as its two halves on two workers (BoardWork). Before the simulation starts.
  void work_ahead(hw::WorkPool& pool, std::function<void()> end_step, bool halves);
  // The engine's columns kept in their SRAM areas only (ColumnEngine::ByteStore): the store
  // writes them there, the step boundary's arrivals go there, and what reads a column between
  // steps reads the SRAM (docs/architecture.md, "Where a particle's bytes are"). false: the
  // engine keeps its own bytes (a platform whose interface unit moves no bytes). Between steps.
  void keep_columns_in_sram(bool on);
  // Drive the units' and block RAMs' busy/column/port signals (for a VCD or a monitor).
  void enable_signals();
  // Every block's statistics and state for a checkpoint, between steps.
  void checkpoint(Archive& ar);

 private:
  hw::ColumnEngine& m_engine;
  const hw::SramRecord& m_record;
  std::vector<uint8_t> m_buf;
  int m_first = 0, m_ncols = 0;
  ColumnLayout m_layout;
  uint64_t m_column_bytes = 0;
  std::vector<std::unique_ptr<SramBank>> m_banks;
  std::unique_ptr<PciBridge> m_bridge;
  std::unique_ptr<RegisterFile> m_regs;
  sc_core::sc_signal<bool> m_done_irq{"done_irq", false};  // control unit -> register file
  std::unique_ptr<DmaEngine> m_dma;
  std::vector<std::unique_ptr<BlockRam>> m_brams;
  std::vector<Unit> m_units;
  void build_units(const FpgaConfig& fpga, const std::vector<SramBank*>& banks);
  // The FSM's units among them, by role.
  std::vector<ContactCheckUnit*> m_ccus;
  WriteBackUnit* m_wb = nullptr;
  ForceUpdateUnit* m_fu = nullptr;
  MovementUpdateUnit* m_mu = nullptr;
  InterfaceUnit* m_ifu = nullptr;
  std::unique_ptr<ControlUnit> m_control;
  class SramColumns;
  struct SramColumnsDeleter {
    void operator()(SramColumns* p) const;
  };
  std::unique_ptr<SramColumns, SramColumnsDeleter> m_sram_columns;  // keep_columns_in_sram
  // Last: destroyed first, it waits for its threads, which use the banks and the engine.
  std::unique_ptr<hw::BoardWork> m_work_ahead;
  // Where the units take their work (engine/work_source.hpp): the engine, or m_work_ahead.
  hw::WorkSource* m_work = &m_engine;
};

}  // namespace demvp::sc
