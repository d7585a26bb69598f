// Faults injected into the platform's memories (--inject-fault; docs/robustness.md, "Faults in
// the data path"): one flipped bit each, in a board's SRAM at a step boundary, in an edge column
// on its way to the neighbour board, or in a block RAM's contents when a column has been loaded
// into it. The module flips the bit through the memories' debug paths (untimed: the fault is
// not an access), notes where it landed (column, record, particle, field) and watches the
// flipped byte of SRAM, so that the report can say whether the hardware read it before it was
// written over. What the flipped bit does is the hardware's: the records are read as they are.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "config/config.hpp"
#include "engine/engine_set.hpp"
#include "modules/board.hpp"

namespace demvp {

class FaultInjector : public sc_core::sc_module {
 public:
  // One flipped bit: bank `bank` of board `board`, at byte `offset`, bit `bit`, at the step
  // boundary after `step` steps.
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

  FaultInjector(sc_core::sc_module_name name, const Config& cfg, hw::EngineSet& engine,
                std::vector<sc::Board*> boards, uint64_t record_bytes, uint64_t column_bytes);

  // Checks a fault against the platform (a neighbour on its side, its offset within the block
  // RAM or the edge column) and keeps it; throws ConfigError naming the allowed range.
  void add(const Fault& f);
  const std::vector<Fault>& faults() const { return m_faults; }
  bool has_bram_fault() const;
  // No block-RAM fault may be added from now on (the board's work runs ahead on worker threads,
  // where the fault's slot, the FSM's choice at its simulated time, is not known).
  void close_bram() { m_bram_closed = true; }
  // Whether the hardware read a fault's flipped bit before it was overwritten: 1 read, 0 written
  // over first or never accessed again, -1 not watched (a block-RAM fault, one not injected).
  int read(const Fault& f) const;
  // Bytes a particle takes in a block-RAM slot (the paper's layout).
  uint64_t bram_record_bytes() const;

  // Where the platform calls the module: at the step boundary after `steps` steps (the SRAM
  // faults due there), when an edge column has landed in board `board`'s halo area `which` in
  // step `step` (counted from 0), and when board `board` has loaded column k into a block RAM.
  void at_boundary(int64_t steps);
  void in_flight(size_t board, int which, int64_t step);
  void bram_loaded(int board, int k);

 private:
  static void flip_bit(sc::SramBank& bank, uint64_t offset, int bit);
  void watch_fault(Fault& f, int board, int bank, uint64_t offset);
  void note_hit(Fault& f, int column, uint64_t in_area, int records);
  void inject(Fault& f);

  const Config& m_cfg;
  hw::EngineSet& m_engine;
  std::vector<sc::Board*> m_boards;
  const uint64_t m_record_bytes, m_column_bytes;
  std::vector<Fault> m_faults;
  bool m_bram_closed = false;
};

}  // namespace demvp
