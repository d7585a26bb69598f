// The untimed functional engine: the 16-bit datapath run over the whole assembly with the
// hardware's structure (paper sections 4.3.8-4.3.9): columnar sub-domains holding at most
// fpga.bram_capacity particles, adaptive boundaries moved by R, `fpga.slots` neighbour slots,
// reboxing at the step boundary, and the overflow rule. No SystemC time.
//
// Each unit's work on one column is a method here. The SystemC units call the same methods; the
// functional result does not depend on how they interleave as long as these orders hold within
// a step (the control unit's schedule, docs/architecture.md):
//   load(k)             before contact_check(k-1)
//   contact_check(k)    after contact_check(k-1) and load(k), load(k+1)
//   force_update(k)     after contact_check(k)
//   movement_update(k)  after force_update(k) and force_update(k+1)
//   store(k)            after movement_update(k) and load(k+1)
// and a step's loads start after the previous step's stores. Particles that crossed a column
// boundary, and boundary moves decided by the adaptive logic, take effect at the step boundary:
// store(k) hands movers to the neighbour column, which takes them in at end_step(). That keeps
// the physics independent of how columns are split between boards (docs/hardware-rules.md).
// run_step() is one sequential order that satisfies all of this.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/physics.hpp"
#include "datapath/formats.hpp"
#include "engine/archive.hpp"
#include "engine/record.hpp"
#include "engine/sram_record.hpp"
#include "engine/work_source.hpp"
#include "scenario/scenario.hpp"

namespace demvp::hw {

struct LostParticle {
  uint32_t id;
  int64_t step;
  int column;
  std::string reason;  // "column overflow", "left the domain", "position clamped ..."
};

// A step whose contact check found no touching contact although two discs overlapped at the
// step's start (an independent cell-grid check, run only for such steps; docs/robustness.md).
struct MissedContactStep {
  int64_t step;         // counted from 1, as LostParticle::step
  uint64_t pairs;       // overlapping pairs the grid found
  uint32_t id_a, id_b;  // the first of them (smallest ids)
};

struct EngineStats {
  uint64_t pair_checks = 0, candidates = 0, contacts_evaluated = 0, touching = 0;
  uint64_t halo_pair_checks = 0;  // pairs checked again by the board on the other side
  uint64_t wall_contacts = 0, reboxed = 0, boundary_moves = 0, boundary_clamps = 0;
  uint64_t slot_overflows = 0;        // candidates refused because all slots were in use
  uint64_t slot_overflow_touching = 0;  // of those, true contacts (force lost)
  // fpga.slot_policy = nearest: contacts displaced from a full record by a nearer candidate (their
  // history lost), and of those the ones that were true contacts when last written (zero under
  // the `first` policy).
  uint64_t slot_replacements = 0;
  uint64_t slot_replaced_touching = 0;
  uint64_t ref_aliases = 0;           // a slot's 16-bit reference matched another particle
  // fpga.slot_policy = sector: shear histories (non-zero) that a sector held from the previous
  // step but gave to a neighbour with another tag (dropped: the contact starts without
  // history), and ones whose sector no candidate took this step (orphaned: the contact ended,
  // or its neighbour crossed into another sector, where it starts without history).
  uint64_t sector_history_dropped = 0, sector_history_orphaned = 0;
  uint64_t max_column_population = 0;
  SatCounts saturations;
  std::vector<LostParticle> lost;
  // Particles the hardware keeps but misplaces (it loses none this way: the edge columns hold
  // whatever lies beyond the walls). A movement update that takes a centre from inside the
  // domain to outside it counts a domain exit; one that clamps x or y at the position word's
  // edge (not already there) counts a position clamp. Both are listed in `left_domain` (the
  // first kMaxListed events; the counts go on).
  uint64_t domain_exits = 0;
  uint64_t position_clamps = 0;
  std::vector<LostParticle> left_domain;
  // Steps with no touching contact although discs overlapped (the first kMaxMissedListed).
  uint64_t missed_contact_steps = 0;
  std::vector<MissedContactStep> missed_contacts;
  // Records read from SRAM (or a neighbour board's edge column delivered there) whose bytes
  // no longer name a particle the engine can follow: a changed identity (restored from the
  // count and order the control unit keeps, docs/record-layout.md), a neighbour reference
  // outside the particle ids or a slot state the layout does not define (the slot is emptied),
  // an edge-column record with an impossible identity (dropped). Zero unless bits were flipped.
  uint64_t sram_bad_ids = 0, sram_bad_refs = 0;
  static constexpr size_t kMaxListed = 1000, kMaxMissedListed = 16;
};

// What the report and the output writers read of the particles' state at a step boundary: one
// engine (ColumnEngine), or every board's engine together (engine/engine_set.hpp).
class EngineView {
 public:
  virtual ~EngineView() = default;
  virtual int columns() const = 0;
  virtual int64_t step() const = 0;
  virtual int64_t particles() const = 0;       // still in the system
  virtual int64_t outside_domain() const = 0;  // centres outside the domain now
  virtual int population(int k) const = 0;
  virtual int board_of(int k) const = 0;       // the board that computes column k
  virtual int64_t boundary(int k) const = 0;   // k = 0..columns()
  virtual const std::vector<Record>& column(int k) const = 0;
  virtual std::vector<Record> records() const = 0;  // every record, by id
  virtual Snapshot snapshot() const = 0;            // SI, by id, lost particles omitted
  virtual const EngineStats& stats() const = 0;
  virtual const Constants& constants() const = 0;
  virtual const Config& config() const = 0;
  virtual const Physics& physics() const = 0;
};

// Where each particle's record is, by particle id: a flat array over every id when the engine
// holds the whole assembly or a large part of it, an open-addressing table of the ids it has
// held when it is a small board's part (so that a hundred boards do not each keep an entry for
// every particle). Rebuilt from the columns' records (ColumnEngine::reindex): an index of what
// the records hold, not a copy of any particle state.
class IdIndex {
 public:
  struct Where {
    int32_t col = -1, idx = -1;
  };
  void reset(size_t ids, bool dense, size_t expected);
  size_t ids() const { return m_ids; }  // particle ids are 0 .. ids() - 1
  Where& at(uint32_t id) { return m_dense ? m_where[id] : slot(id).w; }
  Where get(uint32_t id) const;
  void clear_where();  // every particle nowhere
  size_t held_bytes() const { return m_where.capacity() * sizeof(Where) + m_table.capacity() * sizeof(Entry); }

 private:
  struct Entry {
    uint32_t id = kEmpty;
    Where w;
  };
  static constexpr uint32_t kEmpty = 0xffffffffu;
  Entry& slot(uint32_t id);
  const Entry* find(uint32_t id) const;
  size_t m_ids = 0;
  bool m_dense = true;
  std::vector<Where> m_where;
  std::vector<Entry> m_table;  // size a power of two, at most half full
  size_t m_used = 0;
};

class ColumnEngine final : public EngineView, public WorkSource {
 public:
  ColumnEngine(const Config& cfg, const Assembly& assembly);
  // One board's part of the assembly (section 6): the column boundaries `bounds` of the whole
  // assembly (layout_columns), board `self` of the partition `first` (board b owns the columns
  // [first[b], first[b+1])), `a` holding at least this board's particles (the others are not
  // taken), `ids` the particle ids of the whole assembly. It computes only on its own columns; a
  // neighbour board's edge column is what put_halo delivers, the particles that cross to
  // another board leave by take_movers and arrive by give_movers, and the step boundary runs in
  // two halves (begin_boundary, finish_boundary) around that (engine/engine_set.hpp).
  // `flat_index`: the id index as a flat array over every id rather than a table (IdIndex).
  ColumnEngine(const Config& cfg, const Assembly& a, const std::vector<int64_t>& bounds,
               const std::vector<int>& first, int self, size_t ids, bool flat_index);

  int columns() const override { return static_cast<int>(m_bound.size()) - 1; }
  int64_t step() const override { return m_step; }
  int64_t particles() const override;  // still in the system
  uint64_t max_id() const { return m_where.ids() == 0 ? 0 : m_where.ids() - 1; }  // largest particle id
  int64_t outside_domain() const override;  // particles whose centre lies outside the domain now
  // One board's part: its index in the partition, and whether it owns column k.
  bool is_part() const { return m_self >= 0; }
  bool owns(int k) const { return m_self < 0 || board_of(k) == m_self; }

  // Unit operations on column k (see the ordering above). Each returns the work done.
  IfWork load(int k) override;
  CcWork contact_check(int k) override;
  FuWork force_update(int k) override;
  MuWork movement_update(int k) override;
  IfWork store(int k) override;
  // As a board's work source (engine/work_source.hpp): the units' calls compute the work here,
  // the step's end runs the boundary when the board owns it, the interface unit moves the bytes.
  void step_begins() override {}
  void step_ends(bool owns_boundary) override {
    if (owns_boundary) end_step();
  }
  bool moves_bytes() const override { return false; }
  // After the last store of a step (of every board): boundaries take their new values, movers
  // join their new columns, the adaptive logic decides the next boundaries, and the edge
  // columns every board will see of its neighbours are taken.
  void end_step();

  // Several boards (section 6): board b owns the columns [first[b], first[b+1]). A board sees a
  // neighbour board's edge column as it was at the start of the step (the copy exchanged over
  // PCI), checks the pairs across the shared boundary itself, and writes only its own records.
  // The result is the same for every partition (tests/cli/test_multiboard_*).
  void set_partition(const std::vector<int>& first);
  int board_of(int k) const override { return m_board_of.empty() ? 0 : m_board_of[static_cast<size_t>(k)]; }

  // A test hook, off by default: every neighbour-slot write the contact check makes is
  // appended, in order, as (receiving id, neighbour id, outcome): the slot index taken or
  // confirmed (or, under fpga.slot_policy = nearest, the slot a nearer candidate took from the
  // farthest pair), kRefused when all slots were in use, kDuplicate when an alias was already
  // current.
  struct Insert {
    uint32_t to, from;
    int outcome;
  };
  static constexpr int kRefused = -1, kDuplicate = -2;
  void set_insert_log(std::vector<Insert>* log) { m_insert_log = log; }
  // The unit loops run with the datapath's formats and rounding modes as compile-time constants
  // when the configuration has the default ones (datapath/units.hpp, detail::FixedFormats), and
  // read them from the constants otherwise. Both give the same results, bit for bit; false makes
  // every loop take the run-time path (for the tests that compare the two).
  void set_fixed_formats(bool on) { m_fixed_formats = on; }

  // The data path through SRAM (docs/architecture.md, "Where a particle's bytes are"):
  // put_column(k, recs): column k's records as read from SRAM, in the order they were stored
  // (the kept records, then the arrivals of the step boundary), each keeping the identity and
  // distance fields the engine holds for its place. A loaded column's buffer is swapped with
  // `recs`; between steps the records become the column's bytes. The count must be population(k).
  void put_column(int k, std::vector<Record>& recs);
  // The interface unit's load: column k's population(k) records back to back in `layout`'s bytes,
  // decoded into a block-RAM buffer with put_column's checks (the column must not be loaded).
  void load_column(int k, const uint8_t* src, const SramRecord& layout);
  // Records of column k its last store kept in place; the arrivals of the step boundary
  // follow them in the column (and in its SRAM area).
  int kept(int k) const { return m_kept[static_cast<size_t>(k)]; }
  // A neighbour board's edge column k as delivered in SRAM, replacing the copy the engine took
  // at the step boundary (several boards; only columns next to a board boundary).
  void put_halo(int k, std::vector<Record>& recs);
  // Called at the end of every end_step(), when the step boundary's records have joined their
  // columns: the platform writes them to SRAM there.
  void set_step_end_hook(std::function<void()> f) { m_step_end_hook = std::move(f); }

  // The step boundary of one board's part, in two halves around the exchange of movers:
  // begin_boundary (the boundaries take their new values), then take_movers / give_movers,
  // merge_boundary, then finish_boundary with every column's population (the boards' column
  // counts), which decides the next boundaries exactly as end_step() does on the whole
  // assembly. A boundary between two boards is decided by both alike and counted by the
  // board on its left.
  void begin_boundary();
  // The movers waiting in column k (another board's) for the step boundary, from its left
  // neighbour (side 0) or its right (side 1); the lists are emptied.
  void take_movers(int k, int side, std::vector<Record>& out);
  // Movers arriving in own column k from another board, as take_movers gave them.
  void give_movers(int k, int side, const std::vector<Record>& in);
  void merge_boundary();  // the arrivals join their columns (after give_movers)
  // With every column's population after every board's merge_boundary (the boards' column
  // counts): the next boundaries and the next step's start.
  void finish_boundary(const std::vector<int>& populations);
  // The next step's boundary b as this part decided it, and one its neighbour decided (the
  // outer boundary of that neighbour's edge column, which this part sees as a halo).
  int64_t next_boundary(int b) const { return m_bound_next[static_cast<size_t>(b)]; }
  void set_next_boundary(int b, int64_t v) { m_bound_next[static_cast<size_t>(b)] = v; }
  // After construction of a part: the first step's boundaries, from every board's counts.
  void decide_first_boundaries(const std::vector<int>& populations) { decide_boundaries(&populations); }
  // Movers waiting in column k for the step boundary from its left (side 0) or right (1).
  size_t waiting(int k, int side) const {
    if (!stored(k)) return 0;
    const Column& c = col(k);
    return side == 0 ? c.from_left.size() : c.from_right.size();
  }
  // The positions the step started from (global x, y, id), for the cell-grid check of a step
  // without touching contacts; run over every board's positions by engine/engine_set.hpp.
  struct StartPos { int64_t x; int32_t y; uint32_t id; };
  const std::vector<StartPos>& start_positions() const { return m_start_pos; }
  // After the run's last step (no check follows): the start positions' memory is given back.
  void release_start_positions() {
    std::vector<StartPos>().swap(m_start_pos);
    std::vector<StartPos>().swap(m_next_pos);
    m_next_n = 0;
  }
  uint64_t touching_this_step() const { return m_stats.touching - m_touching_at_start; }
  // The overlapping pairs among the positions of every list in `q` (each board's, without
  // copying them into one) by the force unit's touching test (0: none), and the first of them
  // (smallest ids). The grid takes about 12 bytes a position while the check runs.
  static uint64_t overlapping_pairs(const Constants& k,
                                    const std::vector<const std::vector<StartPos>*>& q,
                                    std::pair<uint32_t, uint32_t>& first);

  void run_step();  // the sequential schedule
  // The step's unit operations on columns [first, last) in the sequential schedule (a board's
  // columns: no step boundary).
  void run_columns(int first, int last);
  void run(int64_t steps);

  int population(int k) const override { return stored(k) ? col(k).n : 0; }
  int64_t boundary(int k) const override { return m_bound[static_cast<size_t>(k)]; }  // k = 0..columns()
  std::vector<Record> records() const override;  // every record, waiting movers included, by id
  // Column k's records: while it is in a block-RAM buffer (from its load to its store) that
  // buffer; otherwise its bytes decoded into a scratch buffer that the next call of column()
  // on this engine reuses.
  const std::vector<Record>& column(int k) const override;

  // Where a particle is between steps (docs/architecture.md, "Where a particle's bytes are"):
  // only as its SRAM record's bytes (the configured fpga.record_layout, codec()), n records of
  // a column back to back. A column is decoded into one of the block-RAM buffers at its load and
  // encoded back at its store; the buffers are reused, so the engine holds decoded records for
  // the few columns between their load and their store (resident_columns()) and bytes for the
  // rest. Beside the bytes it keeps each column's identities in order (the count and order the
  // control unit keeps: a record read back from SRAM whose id bits changed gets its identity
  // back), and under fpga.slot_policy = nearest each record's distance fields and touch bits,
  // which the SRAM record does not carry.
  const SramRecord& codec() const { return *m_codec; }
  // Where the columns' bytes are between steps: in the engine (the default), or in a board's
  // SRAM column areas (the platform, sc_models/modules/board.cpp), which are then their only copy.
  class ByteStore {
   public:
    virtual ~ByteStore() = default;
    // Column k's first `bytes` bytes (bytes > 0), read without the hardware reading them: a view,
    // or a copy in `scratch`.
    virtual const uint8_t* read(int k, size_t bytes, std::vector<uint8_t>& scratch) const = 0;
    // Writes `bytes` bytes at byte `at` of column k's area (bytes > 0): fill(dst) writes them.
    // `hardware`: the interface unit's store of the column; otherwise the step boundary's
    // arrivals, a restart or the host's read-back (docs/architecture.md, "Where a particle's
    // bytes are").
    virtual void write(int k, size_t at, size_t bytes, bool hardware,
                       const std::function<void(uint8_t*)>& fill) = 0;
  };
  // The bytes the engine holds go to `store`, which keeps every column's bytes from then on
  // (its own columns; null: back to the engine's own). Between steps only.
  void set_byte_store(ByteStore* store);
  bool keeps_bytes() const { return m_store == nullptr; }
  // Columns this engine holds (its own; a board's part also its neighbours', empty); only while
  // it keeps the bytes itself (keeps_bytes()).
  const uint8_t* column_bytes(int k) const { return col(k).bytes.data(); }
  const std::vector<uint32_t>& column_ids(int k) const { return col(k).ids; }
  int resident_columns() const { return m_resident; }
  // More columns loaded at once than this is refused (std::logic_error); 0: any number (the
  // tests of orders the ordering rules allow but six block RAMs do not hold). The work computed
  // ahead of the units (engine/work_ahead.hpp) runs such an order: its own, larger limit.
  void set_loaded_limit(int n) { m_loaded_limit = n; }
  int loaded_limit() const { return m_loaded_limit; }
  int peak_resident_columns() const { return m_peak_resident; }
  // Bytes the engine holds for its particles: the columns' bytes, identities and side fields,
  // the block-RAM buffers, the movers waiting and the id index (peak memory figures).
  size_t held_bytes() const;
  // Of those, the columns' bytes (zero while a byte store keeps them).
  size_t column_byte_count() const;
  const EngineStats& stats() const override { return m_stats; }
  const Constants& constants() const override { return m_k; }
  const Config& config() const override { return m_cfg; }
  const Physics& physics() const override { return m_phys; }
  Snapshot snapshot() const override;  // SI, ordered by id, lost particles omitted

  // The engine's state at a step boundary (records with their contact history, boundaries,
  // the next step's boundaries, arrivals, statistics), written to or read from a checkpoint
  // (docs/robustness.md). Loading needs an engine built from the same configuration; the
  // partition (set_partition) must already be set. Only valid between steps.
  void checkpoint(Archive& ar);

 private:
  struct Column {
    std::vector<Record> p;        // decoded: from the column's load to its store, else empty
    std::vector<uint8_t> bytes;   // the n records in codec()'s bytes while not resident (no store)
    std::vector<uint32_t> ids;    // the n records' identities, in order
    std::vector<std::array<uint16_t, kMaxSlots>> dist;  // fpga.slot_policy = nearest: Record::dist
    std::vector<uint16_t> touch;                         // and Record::touch, by record
    std::vector<Record> from_left, from_right;  // movers waiting for end_step()
    int n = 0;                    // records in the column
    bool resident = false;        // p holds them (a block-RAM buffer)
  };
  // Column k into a block-RAM buffer from its bytes (no-op when resident), and back.
  void acquire(int k);
  void need_loaded(int k, const char* unit) const;  // throws std::logic_error unless resident
  void retire(int k, bool hardware = true);
  void take_buffer(Column& c);
  void keep_side(Column& c, const Record* r, size_t n);  // ids (and distances) of r into c
  void decode(int k, std::vector<Record>& out) const;    // column k's records, resident or not
  void unpack_bytes(int k, std::vector<Record>& out) const;  // column k's bytes decoded
  // Column k's records r[0..n) into its bytes from record `first` on (the store's or the engine's).
  void pack_into(int k, size_t first, const Record* r, size_t n, bool hardware);
  void read_back(const Column& c, Record* recs);  // put_column's and load_column's checks
  using Where = IdIndex::Where;
  void add_particles(const Assembly& a);

  template <class Modes>
  FuWork force_column(int k, const Modes& md);
  // force_column's pieces (sc_models/engine/column_engine.cpp), inlined into it.
  struct ForceColumn;
  struct ForceSums;
  const Record* slot_neighbour(const ForceColumn& c, uint32_t id, int& jcol) const;
  template <class Modes>
  void contact_forces(const ForceColumn& c, const Modes& md, Record& r, int64_t xi, ForceSums& f,
                      SatCounts& sat);
  template <class Modes>
  void wall_forces(const ForceColumn& c, const Modes& md, const Record& r, int64_t xi, ForceSums& f,
                   SatCounts& sat) const;
  // contact_check's pieces, inlined into it.
  size_t within_pairs(int k, CcWork& w);
  void next_column_pairs(int k, CcWork& w, size_t right_strip);
  void insert_contact(Record& a, uint32_t b_id, bool touching, uint16_t dist);
  void insert_sector(Record& a, uint32_t b_id, int s, bool touching, uint16_t dist);
  static void set_distance(Record& a, int s, bool touching, uint16_t dist);
  void check_pair(Record* a, Record* b, uint32_t a_id, uint32_t b_id, int64_t dx, int64_t dy,
                  CcWork& w);
  void decide_boundaries(const std::vector<int>* populations = nullptr);
  void start_next_step();
  void merge_arrivals();
  void take_halos();
  // left_n: the right strip of `left` is already in m_left (bin_members), left_n members.
  static constexpr size_t kStripUnknown = SIZE_MAX;
  void cross_check(std::vector<Record>& left, int64_t base_l, std::vector<Record>& right,
                   int64_t edge, bool into_left, bool into_right, CcWork& w, uint64_t& pairs,
                   size_t left_n = kStripUnknown);
  const Record* halo_find(int col, uint32_t id) const;
  void reindex(int k);
  bool append(int k, const Record& r, const char* why);
  void save_step_start();    // the positions the next contact check will see
  void check_missed_contacts();  // after a step without touching contacts
  void note_domain_event(const Record& r, int k, unsigned kind);

  Config m_cfg;
  Physics m_phys;
  std::shared_ptr<const SramRecord> m_codec;  // immutable: copies of the engine share it
  ByteStore* m_store = nullptr;               // set_byte_store; null: Column::bytes
  size_t m_rb = 0;                          // codec's bytes per record
  std::vector<std::vector<Record>> m_pool;  // free block-RAM buffers (at most the loaded limit)
  // Guards m_pool and the resident count: a load and a store may run on different threads
  // (engine/work_ahead.hpp). A copy of the engine gets a mutex of its own.
  struct PoolLock {
    std::mutex m;
    PoolLock() = default;
    PoolLock(const PoolLock&) {}
    PoolLock& operator=(const PoolLock&) { return *this; }
  };
  PoolLock m_pool_lock;
  mutable std::vector<Record> m_view;       // column()'s scratch
  int m_resident = 0, m_peak_resident = 0;
  int m_loaded_limit = kBramSlots;
  Constants m_k;
  Constants m_k_move;            // m_k without the LUT: copied per column by the movement loop
  std::vector<Column> m_cols;    // columns [m_c0, m_c1): every column, or a part's and its neighbours'
  int m_c0 = 0, m_c1 = 0;
  bool stored(int k) const { return k >= m_c0 && k < m_c1; }
  Column& col(int k) { return m_cols[static_cast<size_t>(k - m_c0)]; }
  const Column& col(int k) const { return m_cols[static_cast<size_t>(k - m_c0)]; }
  std::vector<int64_t> m_bound;  // column k spans [m_bound[k], m_bound[k+1]), pos raw
  std::vector<int64_t> m_bound_next;  // the boundaries of the next step
  std::vector<int> m_board_of;        // by column; empty: one board
  struct Halo {
    std::vector<Record> rec;                          // the column at the start of the step
    std::vector<std::pair<uint32_t, uint32_t>> by_id;  // (id, index), sorted
  };
  void index_halo(Halo& h);
  std::vector<Halo> m_halo;           // columns [m_c0, m_c1): filled for columns next to a board boundary
  Halo& halo(int k) { return m_halo[static_cast<size_t>(k - m_c0)]; }
  const Halo& halo(int k) const { return m_halo[static_cast<size_t>(k - m_c0)]; }
  std::vector<uint32_t> m_arrived;    // by column: movers taken in at the last step boundary
  std::vector<int> m_kept;            // by column: records the last store kept in place
  std::function<void()> m_step_end_hook;
  IdIndex m_where;               // by id
  int m_self = -1;               // one board's part: its index in the partition; -1: whole
  int m_lo = 0, m_hi = 0;        // the columns it computes: [m_lo, m_hi)
  size_t m_lost_before = 0;      // m_stats.lost.size() when the step boundary began
  int64_t m_step = 0;
  int64_t m_min_width = 0;       // pos raw
  int m_slots = 6;
  bool m_nearest = false;  // fpga.slot_policy = nearest
  bool m_sector = false;   // fpga.slot_policy = sector
  int m_dist_shift = 0;    // |dx| + |dy| >> m_dist_shift: the slots' distance field
  bool m_fixed_formats = true;
  EngineStats m_stats;
  std::vector<Insert>* m_insert_log = nullptr;
  // Scratch for the contact check (kept across calls: no allocation in the step loop). The
  // members of one column (or boundary strip) counting-sorted into y-bins of height 2R.
  struct Binned {
    std::vector<uint32_t> start;  // bins + 1 entries: members of bin b at [start[b], start[b+1])
    std::vector<uint32_t> idx;    // record index, ascending within each bin
    std::vector<int32_t> x, y;    // that record's x (column-relative) and y
    std::vector<uint32_t> bin;    // bin of the t-th member (input order)
    bool fits = false;            // every x and y in [-2^29, 2^29), 0 < 2R < 2^30 (SSE2 filter)
  };
  // With members null (all of q) also lists in m_left the records whose x >= strip_x (in index
  // order; returns their number): the right boundary strip of cross_check.
  size_t bin_members(const std::vector<Record>& q, const uint32_t* members, size_t n, Binned& out,
                     int64_t strip_x = INT64_MAX);
  size_t bin_of(int64_t y) const;
  size_t m_nbins = 0;              // y-bins, the two always-empty guard bins included
  int m_diam_shift = -1;           // 2R = 2^m_diam_shift pos raw (-1: not a power of two)
  Binned m_within, m_strip;
  std::vector<uint32_t> m_left, m_right;
  std::vector<uint64_t> m_cand;  // candidate pairs, (i << 32) | j, sorted into the visit order
  // The positions (global x, y, id) at the start of this step and of the next one (written by
  // store(), where the records pass anyway), for check_missed_contacts. Both are derived from
  // the state at a step boundary: a restored engine rebuilds them with save_step_start().
  std::vector<StartPos> m_start_pos, m_next_pos;
  size_t m_next_n = 0;  // entries of m_next_pos written this step
  uint64_t m_touching_at_start = 0;  // m_stats.touching when the step began
  // By id, in m_where: bit 0 the record was outside the domain, bit 1 at the position word's
  // edge, when it was last stored (so that each exit and clamp is noted once).
};

// SI values of records whose x is relative to `base`, ordered by id.
struct RecordGroup {
  const std::vector<Record>* records;
  int64_t base;
};
Snapshot snapshot_of(const Constants& k, const Physics& phys, const std::vector<RecordGroup>& groups);

// The host's initial column layout (section 4.3.8, Fig. 7): particles sorted by x, a boundary
// every fpga.col_target particles, no column narrower than fpga.col_min_width. Boundaries in
// pos raw, first 0 and last the domain width.
std::vector<int64_t> layout_columns(const Config& cfg, const Constants& k, const Assembly& a);
// The column a particle at x (m) starts in, of the boundaries `bounds` (pos raw), and its x in pos
// raw (`xg`); a saturation of the conversion is counted in `sat`. One rule for the engine and the
// engine set's partition.
int initial_column(const Constants& k, const std::vector<int64_t>& bounds, double x, uint64_t& sat, int64_t& xg);

}  // namespace demvp::hw
