// Where a board's timed units take the work of their calls (the records each call moved, the
// pairs it checked, the contacts it evaluated): the engine itself, computing it when the unit
// asks (ColumnEngine), or the board's step computed ahead on a worker thread (BoardWork,
// engine/work_ahead.hpp), which the units replay at their simulated times. Either gives the
// same work for the same call (engine/column_engine.hpp, "ordering"), so the simulated times do
// not depend on which one a board uses.
#pragma once

#include <cstdint>

namespace demvp::hw {

// Work of one unit on one column: what its cycle model charges time for.
struct CcWork {
  uint64_t particles = 0;       // in the column when the check starts
  uint64_t pairs_within = 0;    // fpga.cc_pairs = ordered: M^2 (every particle against every
                                // particle of the column, itself included: a cycle that writes
                                // nothing); unordered: M (M - 1) / 2 (docs/hardware-rules.md)
  uint64_t pairs_cross = 0;     // boundary-strip pairs with the next column
  uint64_t candidates = 0;      // distinct pairs that passed the bounding-box filter (either order)
  uint64_t pairs_halo = 0;      // pairs with a neighbour board's edge column (several boards)
  uint64_t inserts = 0;         // neighbour-slot writes (two per candidate, one for halo pairs)
  uint64_t pairs() const { return pairs_within + pairs_cross + pairs_halo; }
};
struct FuWork {
  uint64_t particles = 0;
  uint64_t contacts = 0;        // current slots evaluated (each contact from both sides)
  uint64_t touching = 0;        // of those, true overlaps
  uint64_t wall_contacts = 0;
  uint64_t cycles = 0;          // one per contact, at least one per particle (pipelined)
};
struct MuWork {
  uint64_t particles = 0;       // records passed through (fixed particles included)
};
struct IfWork {
  uint64_t records = 0;         // particle records moved between SRAM and block RAM
  uint64_t moved = 0;           // store: records handed to a neighbour column (rebox)
  uint64_t arrived = 0;         // load: records taken in from neighbour columns
};

class WorkSource {
 public:
  virtual ~WorkSource() = default;
  // The interface, contact check, force update and movement update units' calls on column k.
  virtual IfWork load(int k) = 0;
  virtual CcWork contact_check(int k) = 0;
  virtual FuWork force_update(int k) = 0;
  virtual MuWork movement_update(int k) = 0;
  virtual IfWork store(int k) = 0;
  // Column k's records as the board's column-count register shows them now.
  virtual int population(int k) const = 0;
  // The control unit begins a step, and ends it; `owns_boundary`: the step boundary is this
  // board's to run (one board), else the host's (EngineSet::end_step, several boards).
  virtual void step_begins() = 0;
  virtual void step_ends(bool owns_boundary) = 0;
  // Whether the source moves a column's bytes between its SRAM area and the engine itself (the
  // interface unit then charges the time of the bytes and moves none).
  virtual bool moves_bytes() const = 0;
};

}  // namespace demvp::hw
