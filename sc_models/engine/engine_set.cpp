#include "engine/engine_set.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace demvp::hw {

namespace {

// Contiguous column ranges of equal particle counts, one per board (section 6.1).
std::vector<int> partition(const std::vector<int>& pops, int B) {
  const int C = static_cast<int>(pops.size());
  std::vector<int> first{0};
  int64_t total = 0, acc = 0;
  for (int k = 0; k < C; ++k) total += pops[static_cast<size_t>(k)];
  for (int k = 0; k < C && static_cast<int>(first.size()) < B; ++k) {
    acc += pops[static_cast<size_t>(k)];
    const int left = C - (k + 1), boards_left = B - static_cast<int>(first.size());
    if (acc * B >= total * static_cast<int64_t>(first.size()) || left == boards_left) first.push_back(k + 1);
  }
  return first;
}

// An input error (exit 2 before the run): the configuration asks for more boards than columns.
void too_many_boards(int B, int C) {
  if (B > C)
    throw ConfigError("platform.boards = " + std::to_string(B) + " but the assembly has only " +
                             std::to_string(C) + " columns; allowed: at most one board per column");
}

}  // namespace

EngineSet::EngineSet(const Config& cfg, const Assembly& a, int B, Index index) {
  if (B <= 1) {
    m_parts.push_back(std::make_unique<ColumnEngine>(cfg, a));
    const int C = m_parts.front()->columns();
    too_many_boards(B, C);
    m_first = {0, C};
    m_owner.assign(static_cast<size_t>(C), 0);
    return;
  }
  // The host's column layout and the column each particle starts in, as ColumnEngine computes
  // them; the counts as the columns take them (at most fpga.bram_capacity each).
  const Physics phys = resolve_physics(cfg, a.domain.width, a.domain.height);
  const Constants k = make_constants(cfg, phys);
  const std::vector<int64_t> bounds = layout_columns(cfg, k, a);
  const int C = static_cast<int>(bounds.size()) - 1;
  too_many_boards(B, C);
  std::vector<int> col(a.particles.size()), pops(static_cast<size_t>(C), 0);
  uint64_t sat = 0;
  uint32_t max_id = 0;
  for (size_t i = 0; i < a.particles.size(); ++i) {
    const ParticleInit& p = a.particles[i];
    max_id = std::max(max_id, p.id);
    int64_t xg = 0;
    col[i] = initial_column(k, bounds, p.x, sat, xg);
    int& n = pops[static_cast<size_t>(col[i])];
    n = std::min(n + 1, cfg.fpga.bram_capacity);
  }
  m_first = partition(pops, B);
  m_first.push_back(C);
  m_owner.assign(static_cast<size_t>(C), 0);
  for (int b = 0; b < B; ++b)
    for (int c = m_first[static_cast<size_t>(b)]; c < m_first[static_cast<size_t>(b) + 1]; ++c)
      m_owner[static_cast<size_t>(c)] = b;
  const std::vector<int> firsts(m_first.begin(), m_first.end() - 1);
  const size_t ids = a.particles.empty() ? 0 : size_t{max_id} + 1;
  for (int b = 0; b < B; ++b) {
    Assembly mine;
    mine.domain = a.domain;
    for (size_t i = 0; i < a.particles.size(); ++i)
      if (m_owner[static_cast<size_t>(col[i])] == b) mine.particles.push_back(a.particles[i]);
    const bool flat = index == Index::flat || (index == Index::automatic && ids <= 8 * mine.particles.size() + 4096);
    m_parts.push_back(std::make_unique<ColumnEngine>(cfg, mine, bounds, firsts, b, ids, flat));
  }
  // Every board decides its first boundaries from every board's counts.
  m_pops.assign(static_cast<size_t>(C), 0);
  for (int c = 0; c < C; ++c) m_pops[static_cast<size_t>(c)] = population(c);
  for (auto& p : m_parts) p->decide_first_boundaries(m_pops);
  share_boundaries();
  copy_halos();
}

// Each board's next boundaries beyond its neighbours' edge columns, from those neighbours.
void EngineSet::share_boundaries() {
  const int B = boards();
  for (int b = 0; b < B; ++b) {
    const int f = m_first[static_cast<size_t>(b)], l = m_first[static_cast<size_t>(b) + 1];
    if (b > 0 && f - 1 >= 0) m_parts[static_cast<size_t>(b)]->set_next_boundary(f - 1, part(b - 1).next_boundary(f - 1));
    if (b + 1 < B) m_parts[static_cast<size_t>(b)]->set_next_boundary(l + 1, part(b + 1).next_boundary(l + 1));
  }
}

void EngineSet::copy_halos() {
  if (!m_copy_halos || m_parts.size() == 1) return;
  for (int b = 0; b < boards(); ++b)
    for (const int k : {m_first[static_cast<size_t>(b)] - 1, m_first[static_cast<size_t>(b) + 1]}) {
      if (k < 0 || k >= columns()) continue;
      m_halo = column(k);
      m_parts[static_cast<size_t>(b)]->put_halo(k, m_halo);
    }
}

void EngineSet::run_step() {
  for (int b = 0; b < boards(); ++b)
    m_parts[static_cast<size_t>(b)]->run_columns(m_first[static_cast<size_t>(b)], m_first[static_cast<size_t>(b) + 1]);
  end_step();
}

void EngineSet::set_step_end_hook(std::function<void()> f) {
  if (m_parts.size() == 1) m_parts.front()->set_step_end_hook(std::move(f));
  else m_hook = std::move(f);
}

void EngineSet::end_step() {
  if (m_parts.size() == 1) return m_parts.front()->end_step();
  uint64_t touching = 0;
  for (auto& p : m_parts) touching += p->touching_this_step();
  if (touching == 0) {
    std::vector<const std::vector<ColumnEngine::StartPos>*> pos;
    for (auto& p : m_parts) pos.push_back(&p->start_positions());
    std::pair<uint32_t, uint32_t> first;
    const uint64_t pairs = ColumnEngine::overlapping_pairs(constants(), pos, first);
    if (pairs > 0) {
      ++m_missed_steps;
      if (m_missed.size() < EngineStats::kMaxMissedListed)
        m_missed.push_back({step() + 1, pairs, first.first, first.second});
    }
  }
  for (auto& p : m_parts) p->begin_boundary();
  move_across();
  for (auto& p : m_parts) p->merge_boundary();
  for (int c = 0; c < columns(); ++c) m_pops[static_cast<size_t>(c)] = population(c);
  for (auto& p : m_parts) p->finish_boundary(m_pops);
  share_boundaries();
  copy_halos();
  if (m_hook) m_hook();
}

// The movers each board's edge columns handed to a neighbour board's column.
void EngineSet::move_across() {
  const int B = boards();
  for (int b = 0; b < B; ++b)
    for (int side = 0; side < 2; ++side) {
      // From board b's first column into the left neighbour's last (it arrives from the right,
      // side 1), or from its last column into the right neighbour's first (side 0).
      const int k = side == 0 ? m_first[static_cast<size_t>(b) + 1] : m_first[static_cast<size_t>(b)] - 1;
      const int to = side == 0 ? b + 1 : b - 1;
      if (to < 0 || to >= B) continue;
      m_parts[static_cast<size_t>(b)]->take_movers(k, side, m_movers);
      if (m_movers.empty()) continue;
      if (m_mover_path) m_mover_path(to, k, side, m_movers);
      m_parts[static_cast<size_t>(to)]->give_movers(k, side, m_movers);
    }
}

int64_t EngineSet::particles() const {
  int64_t n = 0;
  for (const auto& p : m_parts) n += p->particles();
  return n;
}

int64_t EngineSet::outside_domain() const {
  int64_t n = 0;
  for (const auto& p : m_parts) n += p->outside_domain();
  return n;
}

int64_t EngineSet::boundary(int k) const {
  // Boundary k is column k's left one (k = columns(): the last column's right one).
  return owned(std::min(k, columns() - 1)).boundary(k);
}

namespace {
// Sorted through pointers: a Record (64-byte aligned) is not passed by value.
std::vector<Record> by_id(const std::vector<const std::vector<Record>*>& groups) {
  std::vector<const Record*> p;
  for (const std::vector<Record>* g : groups)
    for (const Record& r : *g) p.push_back(&r);
  std::sort(p.begin(), p.end(), [](const Record* a, const Record* b) { return a->id < b->id; });
  std::vector<Record> all;
  all.reserve(p.size());
  for (const Record* r : p) all.push_back(*r);
  return all;
}
}  // namespace

std::vector<Record> EngineSet::records() const {
  if (m_parts.size() == 1) return m_parts.front()->records();
  std::vector<std::vector<Record>> parts;
  for (const auto& p : m_parts) parts.push_back(p->records());
  std::vector<const std::vector<Record>*> groups;
  for (const auto& r : parts) groups.push_back(&r);
  return by_id(groups);
}

Snapshot EngineSet::snapshot() const {
  if (m_parts.size() == 1) return m_parts.front()->snapshot();
  std::vector<Snapshot> s;
  size_t n = 0;
  for (const auto& p : m_parts) {
    s.push_back(p->snapshot());
    n += s.back().id.size();
  }
  // Each part's snapshot is ordered by id; merged into one by id.
  std::vector<std::pair<uint32_t, std::pair<size_t, size_t>>> order;
  order.reserve(n);
  for (size_t b = 0; b < s.size(); ++b)
    for (size_t i = 0; i < s[b].id.size(); ++i) order.push_back({s[b].id[i], {b, i}});
  std::sort(order.begin(), order.end());
  Snapshot out;
  for (const auto& [id, bi] : order) {
    const Snapshot& q = s[bi.first];
    const size_t i = bi.second;
    out.id.push_back(id);
    out.x.push_back(q.x[i]);
    out.y.push_back(q.y[i]);
    out.vx.push_back(q.vx[i]);
    out.vy.push_back(q.vy[i]);
    out.omega.push_back(q.omega[i]);
  }
  return out;
}

namespace {
// Events of several parts in one list: by step, then column (the order one engine notes them
// in within a step), at most `cap`.
void merge_events(std::vector<LostParticle>& into, const std::vector<LostParticle>& from) {
  into.insert(into.end(), from.begin(), from.end());
}
void order_events(std::vector<LostParticle>& v, size_t cap) {
  std::stable_sort(v.begin(), v.end(), [](const LostParticle& a, const LostParticle& b) {
    return a.step != b.step ? a.step < b.step : a.column < b.column;
  });
  if (v.size() > cap) v.resize(cap);
}
}  // namespace

const EngineStats& EngineSet::stats() const {
  if (m_parts.size() == 1) return m_parts.front()->stats();
  EngineStats m;
  for (const auto& p : m_parts) {
    const EngineStats& s = p->stats();
    m.pair_checks += s.pair_checks;
    m.candidates += s.candidates;
    m.contacts_evaluated += s.contacts_evaluated;
    m.touching += s.touching;
    m.halo_pair_checks += s.halo_pair_checks;
    m.wall_contacts += s.wall_contacts;
    m.reboxed += s.reboxed;
    m.boundary_moves += s.boundary_moves;
    m.boundary_clamps += s.boundary_clamps;
    m.slot_overflows += s.slot_overflows;
    m.slot_overflow_touching += s.slot_overflow_touching;
    m.slot_replacements += s.slot_replacements;
    m.slot_replaced_touching += s.slot_replaced_touching;
    m.sector_history_dropped += s.sector_history_dropped;
    m.sector_history_orphaned += s.sector_history_orphaned;
    m.ref_aliases += s.ref_aliases;
    m.max_column_population = std::max(m.max_column_population, s.max_column_population);
    m.saturations += s.saturations;
    merge_events(m.lost, s.lost);
    m.domain_exits += s.domain_exits;
    m.position_clamps += s.position_clamps;
    merge_events(m.left_domain, s.left_domain);
    m.sram_bad_ids += s.sram_bad_ids;
    m.sram_bad_refs += s.sram_bad_refs;
  }
  order_events(m.lost, m.lost.size());
  order_events(m.left_domain, EngineStats::kMaxListed);
  m.missed_contact_steps = m_missed_steps;
  m.missed_contacts = m_missed;
  m_merged = std::move(m);
  return m_merged;
}

void EngineSet::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(m_parts.size()), "engines");
  for (auto& p : m_parts) p->checkpoint(ar);
  ar & m_missed_steps;
  ar.sequence(m_missed, [](Archive& a, MissedContactStep& m) { a & m.step & m.pairs & m.id_a & m.id_b; });
}

int64_t ColumnsView::particles() const {
  int64_t n = 0;
  for (const auto& c : m_cols) n += static_cast<int64_t>(c.size());
  return n;
}

int64_t ColumnsView::outside_domain() const {
  const Constants& k = constants();
  int64_t n = 0;
  for (int c = 0; c < columns(); ++c)
    for (const Record& r : column(c)) {
      const int64_t xg = boundary(c) + r.x;
      n += !(xg >= 0 && xg <= k.width && r.y >= -k.half_height && r.y <= k.half_height);
    }
  return n;
}

std::vector<Record> ColumnsView::records() const {
  std::vector<const std::vector<Record>*> groups;
  for (const auto& c : m_cols) groups.push_back(&c);
  return by_id(groups);
}

Snapshot ColumnsView::snapshot() const {
  std::vector<RecordGroup> groups;
  for (int c = 0; c < columns(); ++c) groups.push_back({&m_cols[static_cast<size_t>(c)], boundary(c)});
  return snapshot_of(constants(), physics(), groups);
}

}  // namespace demvp::hw
