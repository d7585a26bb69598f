// Every board's functional engine (section 6, Figs. 11 and 12): one ColumnEngine for the whole
// assembly on one board, or one per board, each holding only its own columns. Boards share no
// engine state: a neighbour board's edge column reaches a board as the bytes its SRAM holds
// (ColumnEngine::put_halo), the particles that cross a board boundary travel as bytes through the
// destination board's SRAM (the mover path the platform sets), and the boundary between two
// boards is decided by both from the boards' column counts. The set also reads as one engine
// (EngineView) for the report and the output writers.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "engine/column_engine.hpp"

namespace demvp::hw {

// The particles as a board's memories hold them at a step boundary: every column's records as
// read from SRAM, over a view that gives the rest (boundaries, statistics, the constants).
class ColumnsView final : public EngineView {
 public:
  explicit ColumnsView(const EngineView& base) : m_base(base), m_cols(static_cast<size_t>(base.columns())) {}
  std::vector<Record>& column_buffer(int k) { return m_cols[static_cast<size_t>(k)]; }
  int columns() const override { return m_base.columns(); }
  int64_t step() const override { return m_base.step(); }
  int64_t particles() const override;
  int64_t outside_domain() const override;
  int population(int k) const override { return static_cast<int>(m_cols[static_cast<size_t>(k)].size()); }
  int board_of(int k) const override { return m_base.board_of(k); }
  int64_t boundary(int k) const override { return m_base.boundary(k); }
  const std::vector<Record>& column(int k) const override { return m_cols[static_cast<size_t>(k)]; }
  std::vector<Record> records() const override;
  Snapshot snapshot() const override;
  const EngineStats& stats() const override { return m_base.stats(); }
  const Constants& constants() const override { return m_base.constants(); }
  const Config& config() const override { return m_base.config(); }
  const Physics& physics() const override { return m_base.physics(); }

 private:
  const EngineView& m_base;
  std::vector<std::vector<Record>> m_cols;
};

class EngineSet final : public EngineView {
 public:
  // `boards` contiguous column ranges of equal particle counts (section 6.1). Throws if there
  // are more boards than columns. A board's id index (IdIndex) is a flat array while the board
  // holds at least an eighth of the ids (9 bytes an id: at most 72 bytes a particle over eight
  // boards), a table beyond; `index` can force either (the tests).
  enum class Index { automatic, flat, table };
  EngineSet(const Config& cfg, const Assembly& a, int boards, Index index = Index::automatic);

  int boards() const { return static_cast<int>(m_parts.size()); }
  // After the run's last step: every board's start positions given back (ColumnEngine).
  void release_start_positions() {
    for (auto& p : m_parts) p->release_start_positions();
  }
  ColumnEngine& part(int b) { return *m_parts[static_cast<size_t>(b)]; }
  const ColumnEngine& part(int b) const { return *m_parts[static_cast<size_t>(b)]; }
  // Board b owns the columns [first()[b], first()[b + 1]).
  const std::vector<int>& first() const { return m_first; }
  int owner(int k) const { return m_owner[static_cast<size_t>(k)]; }
  uint64_t max_id() const { return m_parts.front()->max_id(); }
  int kept(int k) const { return owned(k).kept(k); }
  void put_column(int k, std::vector<Record>& recs) { m_parts[static_cast<size_t>(owner(k))]->put_column(k, recs); }

  // The step boundary of every board (after every board's last store): on one board the
  // engine's own end_step(); on several, both halves of every part's boundary around the movers'
  // exchange, then the hook.
  void end_step();
  void set_step_end_hook(std::function<void()> f);
  // Every board's columns in the sequential schedule, then the step boundary (the functional
  // run of the set, without the platform).
  void run_step();
  // Several boards without the platform: each neighbour's edge column is handed to a board's
  // engine as the owner holds it, at construction and at every step boundary (the platform
  // delivers the bytes its SRAM holds instead, and sets this off).
  void set_copy_halos(bool on) { m_copy_halos = on; }
  // How a mover reaches another board: `recs` left a neighbour board for column `k` of board
  // `to` (side 0: from its left neighbour, 1: from its right), to be written to and read back
  // from that board's memory. Unset: handed over as they are (the functional tests).
  using MoverPath = std::function<void(int to, int k, int side, std::vector<Record>& recs)>;
  void set_mover_path(MoverPath f) { m_mover_path = std::move(f); }

  // Every part's state, then the set's own statistics (a checkpoint between steps).
  void checkpoint(Archive& ar);

  int columns() const override { return static_cast<int>(m_owner.size()); }
  int64_t step() const override { return m_parts.front()->step(); }
  int64_t particles() const override;
  int64_t outside_domain() const override;
  int population(int k) const override { return owned(k).population(k); }
  int board_of(int k) const override { return owner(k); }
  int64_t boundary(int k) const override;
  const std::vector<Record>& column(int k) const override { return owned(k).column(k); }
  std::vector<Record> records() const override;
  Snapshot snapshot() const override;
  const EngineStats& stats() const override;
  const Constants& constants() const override { return m_parts.front()->constants(); }
  const Config& config() const override { return m_parts.front()->config(); }
  const Physics& physics() const override { return m_parts.front()->physics(); }

 private:
  const ColumnEngine& owned(int k) const { return *m_parts[static_cast<size_t>(owner(k))]; }
  void move_across();
  void copy_halos();
  void share_boundaries();
  bool m_copy_halos = true;
  std::vector<Record> m_halo;
  std::vector<std::unique_ptr<ColumnEngine>> m_parts;
  std::vector<int> m_first;  // boards + 1 entries
  std::vector<int> m_owner;  // by column
  std::function<void()> m_hook;
  MoverPath m_mover_path;
  // Several boards: the cell-grid check of a step without touching contacts, over every
  // board's start positions (the parts do not run it).
  uint64_t m_missed_steps = 0;
  std::vector<MissedContactStep> m_missed;
  std::vector<Record> m_movers;
  std::vector<int> m_pops;
  mutable EngineStats m_merged;
};

}  // namespace demvp::hw
