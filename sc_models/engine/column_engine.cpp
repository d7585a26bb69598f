#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "datapath/units.hpp"

namespace demvp::hw {

std::vector<int64_t> layout_columns(const Config& cfg, const Constants& k, const Assembly& a) {
  const double d = k.diameter_m;
  std::vector<int64_t> xs;
  xs.reserve(a.particles.size());
  for (const ParticleInit& p : a.particles)
    xs.push_back(static_cast<int64_t>(std::llround(std::ldexp(p.x / d, k.fmt.pos.f))));
  std::sort(xs.begin(), xs.end());
  const int64_t min_width =
      static_cast<int64_t>(std::ceil(std::ldexp(cfg.fpga.col_min_width, k.fmt.pos.f)));
  // Cut only between distinct x, half-way, so that no particle starts next to a boundary (a
  // lattice column split by a boundary would cross it within a few steps), and before the group
  // of equal x that would take the column past fpga.col_target.
  std::vector<int64_t> b{0};
  size_t in_col = 0;
  for (size_t i = 0; i < xs.size();) {
    size_t j = i;
    while (j < xs.size() && xs[j] == xs[i]) ++j;  // the group [i, j) shares one x
    if (in_col > 0 && in_col + (j - i) > static_cast<size_t>(cfg.fpga.col_target)) {
      const int64_t cut = (xs[i - 1] + xs[i]) / 2 + 1;
      if (cut - b.back() >= min_width && k.width - cut >= min_width) {
        b.push_back(cut);
        in_col = 0;
      }
    }
    in_col += j - i;
    i = j;
  }
  b.push_back(k.width);
  return b;
}

int initial_column(const Constants& k, const std::vector<int64_t>& bounds, double x, uint64_t& sat, int64_t& xg) {
  xg = fx::from_double(x / k.diameter_m, {62, k.fmt.pos.f}, sat);
  return static_cast<int>(std::upper_bound(bounds.begin() + 1, bounds.end() - 1, xg) - (bounds.begin() + 1));
}

ColumnEngine::ColumnEngine(const Config& cfg, const Assembly& a)
    : m_cfg(cfg),
      m_phys(resolve_physics(cfg, a.domain.width, a.domain.height)),
      m_k(make_constants(cfg, m_phys)),
      m_slots(std::min(cfg.fpga.slots, kMaxSlots)),
      m_nearest(cfg.fpga.slot_policy == SlotPolicy::nearest),
      m_sector(cfg.fpga.slot_policy == SlotPolicy::sector) {
  m_bound = layout_columns(cfg, m_k, a);
  m_hi = static_cast<int>(m_bound.size()) - 1;
  uint32_t max_id = 0;
  for (const ParticleInit& p : a.particles) max_id = std::max(max_id, p.id);
  m_where.reset(a.particles.empty() ? 0 : size_t{max_id} + 1, true, a.particles.size());
  add_particles(a);
}

ColumnEngine::ColumnEngine(const Config& cfg, const Assembly& a, const std::vector<int64_t>& bounds,
                           const std::vector<int>& first, int self, size_t ids, bool flat_index)
    : m_cfg(cfg),
      m_phys(resolve_physics(cfg, a.domain.width, a.domain.height)),
      m_k(make_constants(cfg, m_phys)),
      m_slots(std::min(cfg.fpga.slots, kMaxSlots)),
      m_nearest(cfg.fpga.slot_policy == SlotPolicy::nearest),
      m_sector(cfg.fpga.slot_policy == SlotPolicy::sector) {
  m_bound = bounds;
  if (bounds.size() < 2 || self < 0 || static_cast<size_t>(self) >= first.size())
    throw std::invalid_argument("ColumnEngine: board " + std::to_string(self) + " of a partition into " +
                                std::to_string(first.size()) + " boards");
  m_board_of.assign(bounds.size() - 1, 0);
  for (size_t b = 0; b < first.size(); ++b)
    for (size_t k = static_cast<size_t>(std::max(0, first[b])); k < m_board_of.size(); ++k)
      m_board_of[k] = static_cast<int>(b);
  m_self = self;
  m_lo = std::max(0, first[static_cast<size_t>(self)]);
  m_hi = static_cast<size_t>(self) + 1 < first.size() ? first[static_cast<size_t>(self) + 1] : static_cast<int>(m_board_of.size());
  m_where.reset(ids, flat_index, a.particles.size());
  add_particles(a);
}

// The records of the particles in this engine's columns, as the host loads them (section 4.3.8),
// and what follows from them.
void ColumnEngine::add_particles(const Assembly& a) {
  if (m_k.fmt.w > kSlotForceBits)  // config validation allows at most 24
    throw std::invalid_argument("fpga.word_bits = " + std::to_string(m_k.fmt.w) +
                                " exceeds the record's " + std::to_string(kSlotForceBits) +
                                "-bit slot force field");
  const Config& cfg = m_cfg;
  {
    const uint64_t ids = m_where.ids(), particles = static_cast<uint64_t>(std::max<int64_t>(cfg.scenario.particles, 0));
    const uint64_t max_id = std::max<uint64_t>(std::max(ids, particles), 1) - 1;
    m_codec = std::make_shared<const SramRecord>(cfg.fpga.record_layout, m_k.fmt, m_slots, max_id);
    m_rb = m_codec->bytes();
  }
  m_bound_next = m_bound;
  // A board's part stores its own columns and the neighbours' next to them (its movers wait there).
  m_c0 = is_part() ? std::max(0, m_lo - 1) : 0;
  m_c1 = is_part() ? std::min(columns(), m_hi + 1) : columns();
  m_cols.resize(static_cast<size_t>(m_c1 - m_c0));
  m_halo.assign(m_cols.size(), Halo{});
  m_min_width = static_cast<int64_t>(std::ceil(std::ldexp(cfg.fpga.col_min_width, m_k.fmt.pos.f)));
  // |dx| + |dy| < 2 x 2R = 2^(pos.f + 1): the distance field keeps its top bits.
  m_dist_shift = m_k.fmt.pos.f + 1 - slot_distance_bits(m_k.fmt.pos.f);
  const double d = m_k.diameter_m, dt = m_k.dt;
  uint64_t& sat = m_stats.saturations[Sat::host_load];
  for (const ParticleInit& p : a.particles) {
    int64_t xg = 0;
    const int k = initial_column(m_k, m_bound, p.x, sat, xg);
    if (!owns(k)) continue;
    if (p.id >= m_where.ids())
      throw std::invalid_argument("ColumnEngine: particle id " + std::to_string(p.id) + " beyond the " +
                                  std::to_string(m_where.ids()) + " ids of the assembly");
    Record r;
    r.id = p.id;
    r.type = p.fixed ? 1 : 0;
    r.x = static_cast<int32_t>(fx::saturate(xg - m_bound[static_cast<size_t>(k)], m_k.fmt.pos, sat));
    r.y = static_cast<int32_t>(fx::from_double((p.y - m_phys.height / 2) / d, m_k.fmt.pos, sat));
    r.vx = static_cast<int32_t>(fx::from_double(p.vx * dt / d, m_k.fmt.vel, sat));
    r.vy = static_cast<int32_t>(fx::from_double(p.vy * dt / d, m_k.fmt.vel, sat));
    r.w = static_cast<int32_t>(fx::from_double(p.omega * dt, m_k.fmt.vel, sat));
    append(k, r, "column overflow at load");
  }
  // Each record was encoded into its column's bytes as it joined (append): no column is decoded.
  for (Column& c : m_cols) {
    c.bytes.shrink_to_fit();
    c.ids.shrink_to_fit();
    c.dist.shrink_to_fit();
    c.touch.shrink_to_fit();
  }
  m_kept.resize(static_cast<size_t>(columns()));
  for (int k = 0; k < columns(); ++k) m_kept[static_cast<size_t>(k)] = population(k);
  save_step_start();
  if (!is_part()) decide_boundaries();  // a part decides with every board's counts (finish_boundary)
  const double bins = std::ceil(2.0 * static_cast<double>(m_k.half_height) /
                                static_cast<double>(m_k.diameter)) + 4;
  m_nbins = static_cast<size_t>(bins);
  m_k_move = m_k;
  m_k_move.lut = {};
  m_diam_shift = -1;
  for (int sh = 0; sh < 62; ++sh)
    if (m_k.diameter == int64_t{1} << sh) m_diam_shift = sh;
}

void IdIndex::reset(size_t ids, bool dense, size_t expected) {
  m_ids = ids;
  m_dense = dense;
  m_where.clear();
  m_table.clear();
  m_used = 0;
  if (dense) {
    m_where.assign(ids, Where{});
    return;
  }
  size_t n = 64;
  while (n < 2 * expected + 2) n *= 2;
  m_table.assign(n, Entry{});
}

const IdIndex::Entry* IdIndex::find(uint32_t id) const {
  const size_t mask = m_table.size() - 1;
  for (size_t h = (uint64_t{id} * 0x9E3779B97F4A7C15ull) >> 32 & mask;; h = (h + 1) & mask) {
    const Entry& e = m_table[h];
    if (e.id == id) return &e;
    if (e.id == kEmpty) return nullptr;
  }
}

IdIndex::Entry& IdIndex::slot(uint32_t id) {
  if (const Entry* e = find(id)) return const_cast<Entry&>(*e);
  if (2 * (m_used + 1) > m_table.size()) {  // grow: the table stays at most half full
    std::vector<Entry> old;
    old.swap(m_table);
    m_table.assign(2 * old.size(), Entry{});
    m_used = 0;
    for (const Entry& e : old)
      if (e.id != kEmpty) slot(e.id) = e;
  }
  const size_t mask = m_table.size() - 1;
  size_t h = (uint64_t{id} * 0x9E3779B97F4A7C15ull) >> 32 & mask;
  while (m_table[h].id != kEmpty) h = (h + 1) & mask;
  ++m_used;
  m_table[h].id = id;
  return m_table[h];
}

IdIndex::Where IdIndex::get(uint32_t id) const {
  if (m_dense) return m_where[id];
  const Entry* e = find(id);
  return e ? e->w : Where{};
}

void IdIndex::clear_where() {
  if (m_dense) std::fill(m_where.begin(), m_where.end(), Where{});
  for (Entry& e : m_table) e.w = Where{};
}


int64_t ColumnEngine::particles() const {
  int64_t n = 0;
  for (const Column& c : m_cols)
    n += static_cast<int64_t>(static_cast<size_t>(c.n) + c.from_left.size() + c.from_right.size());
  return n;
}

namespace {
bool in_domain(const Constants& k, int64_t xg, int64_t y) {
  return xg >= 0 && xg <= k.width && y >= -k.half_height && y <= k.half_height;
}
}  // namespace

int64_t ColumnEngine::outside_domain() const {
  int64_t n = 0;
  for (int kk = m_c0; kk < m_c1; ++kk) {
    const size_t k = static_cast<size_t>(kk);
    const Column& c = col(kk);
    for (const Record& r : column(kk)) n += !in_domain(m_k, m_bound[k] + r.x, r.y);
    // Waiting movers are already re-based to their new column's next boundary.
    for (const std::vector<Record>* v : {&c.from_left, &c.from_right})
      for (const Record& r : *v) n += !in_domain(m_k, m_bound_next[k] + r.x, r.y);
  }
  return n;
}

bool ColumnEngine::append(int k, const Record& r, const char* why) {
  Column& c = col(k);
  if (c.n >= m_cfg.fpga.bram_capacity) {
    if (m_cfg.fpga.overflow == OverflowPolicy::abort)
      throw std::runtime_error("column " + std::to_string(k) + " overflow: particle " +
                               std::to_string(r.id) + " at step " + std::to_string(m_step) +
                               " would exceed fpga.bram_capacity = " +
                               std::to_string(m_cfg.fpga.bram_capacity) +
                               " (fpga.overflow = abort)");
    m_stats.lost.push_back({r.id, m_step, k, why});
    m_where.at(r.id) = Where{};
    return false;
  }
  if (c.resident) {
    c.p.push_back(r);
  } else {  // a record joining a column between steps: encoded after the column's bytes
    pack_into(k, static_cast<size_t>(c.n), &r, 1, false);
    keep_side(c, &r, 1);
  }
  m_where.at(r.id) = Where{k, static_cast<int32_t>(c.n)};
  ++c.n;
  m_stats.max_column_population = std::max<uint64_t>(m_stats.max_column_population, static_cast<uint64_t>(c.n));
  return true;
}

void ColumnEngine::take_buffer(Column& c) {
  int resident = 0;
  {
    std::lock_guard<std::mutex> g(m_pool_lock.m);
    if (!m_pool.empty()) {
      c.p.swap(m_pool.back());
      m_pool.pop_back();
    }
    resident = ++m_resident;
    m_peak_resident = std::max(m_peak_resident, resident);
  }
  if (c.p.capacity() < static_cast<size_t>(m_cfg.fpga.bram_capacity)) c.p.reserve(static_cast<size_t>(m_cfg.fpga.bram_capacity));
  c.resident = true;
  if (m_loaded_limit > 0 && resident > m_loaded_limit)
    throw std::logic_error("ColumnEngine: " + std::to_string(resident) +
                           " columns loaded at once, more than the " +
                           std::to_string(m_loaded_limit) + " block RAMs hold");
}

void ColumnEngine::keep_side(Column& c, const Record* r, size_t n) {
  for (size_t i = 0; i < n; ++i) c.ids.push_back(r[i].id);
  if (!m_nearest) return;
  for (size_t i = 0; i < n; ++i) {
    c.dist.push_back(r[i].dist);
    c.touch.push_back(r[i].touch);
  }
}

// The column's records from its bytes into a block-RAM buffer: what the SRAM record carries,
// with the identities and distance fields the engine keeps beside the bytes.
void ColumnEngine::acquire(int k) {
  Column& c = col(k);
  if (c.resident) return;
  take_buffer(c);
  unpack_bytes(k, c.p);
}

void ColumnEngine::decode(int k, std::vector<Record>& out) const {
  const Column& c = col(k);
  if (c.resident) out = c.p;
  else
    unpack_bytes(k, out);
}

void ColumnEngine::unpack_bytes(int k, std::vector<Record>& out) const {
  const Column& c = col(k);
  const size_t n = static_cast<size_t>(c.n);
  thread_local std::vector<uint8_t> scratch;
  const uint8_t* src = c.bytes.data();
  if (m_store && n > 0) src = m_store->read(k, n * m_rb, scratch);
  m_codec->unpack_column(src, n, out);
  for (size_t i = 0; i < n; ++i) out[i].id = c.ids[i];
  if (m_nearest)
    for (size_t i = 0; i < n; ++i) {
      out[i].dist = c.dist[i];
      out[i].touch = c.touch[i];
    }
}

void ColumnEngine::pack_into(int k, size_t first, const Record* r, size_t n, bool hardware) {
  if (n == 0) return;
  if (m_store) {
    m_store->write(k, first * m_rb, n * m_rb, hardware,
                   [&](uint8_t* dst) { m_codec->pack_column(r, n, dst); });
    return;
  }
  std::vector<uint8_t>& b = col(k).bytes;
  b.resize((first + n) * m_rb);
  m_codec->pack_column(r, n, b.data() + first * m_rb);
}

void ColumnEngine::set_byte_store(ByteStore* store) {
  if (m_resident != 0)
    throw std::logic_error("ColumnEngine::set_byte_store: a column is loaded (not between steps)");
  std::vector<Record> recs;
  for (int k = m_c0; k < m_c1; ++k) {
    decode(k, recs);
    Column& c = col(k);
    std::vector<uint8_t>().swap(c.bytes);
    ByteStore* const was = m_store;
    m_store = store;
    pack_into(k, 0, recs.data(), recs.size(), false);
    m_store = was;
  }
  m_store = store;
}

// The column's records into its bytes; its buffer is free again. `hardware`: the interface
// unit's store (ByteStore::write).
void ColumnEngine::retire(int k, bool hardware) {
  Column& c = col(k);
  if (!c.resident) return;
  const size_t n = c.p.size();
  c.n = static_cast<int>(n);
  pack_into(k, 0, c.p.data(), n, hardware);
  c.ids.clear();
  c.dist.clear();
  c.touch.clear();
  keep_side(c, c.p.data(), n);
  // The buffer keeps its records: the next column decoded into it overwrites them (no
  // construction of fresh records). More free buffers than may be loaded are given back.
  c.resident = false;
  std::vector<Record> spare;
  {
    std::lock_guard<std::mutex> g(m_pool_lock.m);
    if (m_pool.size() < static_cast<size_t>(std::max(kBramSlots, m_loaded_limit))) {
      m_pool.emplace_back();
      m_pool.back().swap(c.p);
    } else {
      spare.swap(c.p);
    }
    --m_resident;
  }
}

const std::vector<Record>& ColumnEngine::column(int k) const {
  if (!stored(k)) {
    m_view.clear();  // another board's column
    return m_view;
  }
  const Column& c = col(k);
  if (c.resident) return c.p;
  decode(k, m_view);
  return m_view;
}

size_t ColumnEngine::column_byte_count() const {
  size_t b = 0;
  for (const Column& c : m_cols) b += c.bytes.capacity();
  return b;
}

size_t ColumnEngine::held_bytes() const {
  size_t b = m_where.held_bytes();
  for (const Column& c : m_cols)
    b += c.bytes.capacity() + c.ids.capacity() * sizeof(uint32_t) + c.dist.capacity() * sizeof(c.dist[0]) +
         c.touch.capacity() * sizeof(uint16_t) + (c.p.capacity() + c.from_left.capacity() + c.from_right.capacity()) * sizeof(Record);
  for (const std::vector<Record>& v : m_pool) b += v.capacity() * sizeof(Record);
  return b;
}

void ColumnEngine::reindex(int k) {
  const std::vector<Record>& p = column(k);
  for (size_t i = 0; i < p.size(); ++i) m_where.at(p[i].id) = Where{k, static_cast<int32_t>(i)};
}

// The contact check unit writes neighbour b into a's slots (section 4.3.2: "the addresses of the
// two particles are added to each others' adjacency list"). A slot whose 16-bit reference
// matches is confirmed (keeping its shear history); otherwise the first empty slot is taken;
// with none free the candidate is refused and counted (the paper is silent: docs/hardware-rules.md).
// Under fpga.slot_policy = nearest every write also sets the slot's distance field, and a candidate
// that finds every slot in use takes the slot with the largest distance (the lowest such index) if
// its own distance is smaller: that contact's history is lost (counted), and only a's record
// changes: the displaced neighbour still holds its slot for a (docs/hardware-rules.md).
void ColumnEngine::insert_contact(Record& a, uint32_t b_id, bool touching, uint16_t dist) {
  const uint16_t tag = static_cast<uint16_t>(b_id & 0xffffu);
  const bool nearest = m_nearest;
  int empty = -1;
  for (int s = 0; s < m_slots; ++s) {
    Slot& sl = a.slots[static_cast<size_t>(s)];
    if (sl.state == SlotState::empty) {
      if (empty < 0) empty = s;
      continue;
    }
    if (sl.tag() != tag) continue;
    if (sl.id != b_id) {
      ++m_stats.ref_aliases;
      if (sl.state == SlotState::current) {  // the hardware sees a duplicate
        if (m_insert_log) m_insert_log->push_back({a.id, b_id, kDuplicate});
        return;
      }
      sl.id = b_id;  // and inherits the other's history
    }
    sl.state = SlotState::current;
    if (nearest) set_distance(a, s, touching, dist);
    if (m_insert_log) m_insert_log->push_back({a.id, b_id, s});
    return;
  }
  if (empty >= 0) {
    a.slots[static_cast<size_t>(empty)] = Slot{b_id, SlotState::current, 0, 0};
    if (nearest) set_distance(a, empty, touching, dist);
    if (m_insert_log) m_insert_log->push_back({a.id, b_id, empty});
    a.live = static_cast<uint16_t>(a.live | 1u << empty);
    return;
  }
  if (nearest) {
    int far = 0;
    for (int s = 1; s < m_slots; ++s)
      if (a.dist[static_cast<size_t>(s)] > a.dist[static_cast<size_t>(far)]) far = s;
    if (dist < a.dist[static_cast<size_t>(far)]) {
      ++m_stats.slot_replacements;
      if (a.touch >> far & 1u) ++m_stats.slot_replaced_touching;
      a.slots[static_cast<size_t>(far)] = Slot{b_id, SlotState::current, 0, 0};
      set_distance(a, far, touching, dist);
      if (m_insert_log) m_insert_log->push_back({a.id, b_id, far});
      return;
    }
  }
  if (m_insert_log) m_insert_log->push_back({a.id, b_id, kRefused});
  ++m_stats.slot_overflows;
  if (touching) ++m_stats.slot_overflow_touching;
}

void ColumnEngine::set_distance(Record& a, int s, bool touching, uint16_t dist) {
  a.dist[static_cast<size_t>(s)] = dist;
  a.touch = static_cast<uint16_t>((a.touch & ~(1u << s)) | (touching ? 1u << s : 0u));
}

// fpga.slot_policy = sector: neighbour b takes a's slot s, the direction sector of the pair
// (contact_sector). The shear history the slot brought from the previous step stays with the
// sector: from here to the force update the slot's fn holds kSectorHistory and the tag of the
// neighbour that history belongs to (0: the sector had none), and the force update gives it to
// the occupant only when the tags agree. Of two candidates in one sector the nearer (the
// contact check's |dx| + |dy|; equal: the lower id) keeps it and the other is refused, counted
// as a slot overflow (docs/hardware-rules.md).
void ColumnEngine::insert_sector(Record& a, uint32_t b_id, int s, bool touching, uint16_t dist) {
  Slot& sl = a.slots[static_cast<size_t>(s)];
  if (sl.state != SlotState::current) {
    const bool old = sl.state == SlotState::old;
    const int32_t held = old ? static_cast<int32_t>(kSectorHistory | (sl.id & kTagMask)) : 0;
    sl = Slot{b_id, SlotState::current, held, old ? sl.fs : 0};
    set_distance(a, s, touching, dist);
    a.live = static_cast<uint16_t>(a.live | 1u << s);
    if (m_insert_log) m_insert_log->push_back({a.id, b_id, s});
    return;
  }
  const uint16_t d0 = a.dist[static_cast<size_t>(s)];
  const bool nearer = dist < d0 || (dist == d0 && b_id < sl.id);
  ++m_stats.slot_overflows;
  if (nearer ? (a.touch >> s & 1u) != 0 : touching) ++m_stats.slot_overflow_touching;
  if (!nearer) {
    if (m_insert_log) m_insert_log->push_back({a.id, b_id, kRefused});
    return;
  }
  sl.id = b_id;  // the history and its tag stay with the sector
  set_distance(a, s, touching, dist);
  if (m_insert_log) m_insert_log->push_back({a.id, b_id, s});
}

// A pair that passed the filter goes into both records' slots, or into the one this board owns
// when the other record is a neighbour board's edge copy (null). The distance the nearest and
// sector policies compare is |dx| + |dy| (pos raw, < 2 x 2R), which the contact check unit's
// subtractors give with one adder more; the squared distance of Eq. (1) would need the
// multipliers section 4.3.2 keeps out of the unit (docs/hardware-rules.md). It is the same for
// both records of the pair, and their sectors are opposite (contact_sector of b - a and a - b).
void ColumnEngine::check_pair(Record* a, Record* b, uint32_t a_id, uint32_t b_id, int64_t dx,
                              int64_t dy, CcWork& w) {
  const bool touching = dx * dx + dy * dy < m_k.d2_contact;
  const uint16_t dist = m_nearest || m_sector
                            ? static_cast<uint16_t>((std::abs(dx) + std::abs(dy)) >> m_dist_shift)
                            : uint16_t{0};
  if (m_sector) {
    if (a) { insert_sector(*a, b_id, contact_sector(dx, dy), touching, dist); ++w.inserts; }
    if (b) { insert_sector(*b, a_id, contact_sector(-dx, -dy), touching, dist); ++w.inserts; }
  } else {
    if (a) { insert_contact(*a, b_id, touching, dist); ++w.inserts; }
    if (b) { insert_contact(*b, a_id, touching, dist); ++w.inserts; }
  }
  if (a) ++w.candidates;  // counted once, by the board that owns the left record
}

namespace {
// Scratch buffers only grow (no zero-filling of re-grown tails on every call).
template <class T>
T* grow(std::vector<T>& v, size_t n) {
  if (v.size() < n) v.resize(n);
  return v.data();
}
// The same, at least doubling, for a buffer that is filled in several rounds (the contents
// are kept).
template <class T>
T* grow_keep(std::vector<T>& v, size_t n) {
  if (v.size() < n) v.resize(std::max(n, 2 * v.size()));
  return v.data();
}
// Calls hit(v), in ascending v, for each v in [v0, v1) that passes the bounding-box filter
// (bbox_candidate) against (xu, yu): |x[v] - xu| < D and |y[v] - yu| < D. x and y must be
// readable up to v1 + 7 (the binned arrays are padded). Eight members at a time with SSE2 where
// available (speed only: the same pairs, and no branch on each pair's outcome; the usual range
// of at most eight members takes no loop at all).
// In 32 bits with SSE2: valid when x, y, xu and yu lie in [-2^29, 2^29) and 0 < D < 2^30 (the
// caller's test), so that no difference overflows and the comparisons are those of
// bbox_candidate. Positions stay within the datapath word (<= 24 bits), and D = 2^pos.f is
// below 2^30 (make_constants), so the test holds but for a corrupted state.
constexpr int64_t kSseLimit = int64_t{1} << 29;
inline bool fits_sse(int64_t v) { return v >= -kSseLimit && v < kSseLimit; }
#ifdef __SSE2__
// -D < d < D as one comparison: d + D - 1, as an unsigned 32-bit value, is at most 2D - 2 (d + D - 1
// does not overflow for |d| < 2^30); an unsigned comparison is a signed one of both sides plus
// 2^31. So each member's x + cx (cx = D - 1 + 2^31 - xu, modulo 2^32) is compared with 2D - 1 - 2^31,
// and the same for y.
template <class Hit>
inline void scan_bbox_sse(const int32_t* x, const int32_t* y, uint32_t v0, uint32_t v1,
                          int32_t xu, int32_t yu, int32_t D, Hit&& hit) {
  const uint32_t bias = static_cast<uint32_t>(D) - 1u + 0x80000000u;
  const __m128i cx4 = _mm_set1_epi32(static_cast<int32_t>(bias - static_cast<uint32_t>(xu)));
  const __m128i cy4 = _mm_set1_epi32(static_cast<int32_t>(bias - static_cast<uint32_t>(yu)));
  const __m128i lim4 = _mm_set1_epi32(static_cast<int32_t>(2 * static_cast<uint32_t>(D) - 1u + 0x80000000u));
  auto four = [&](uint32_t v) {  // bit t: member v + t passes
    const __m128i tx = _mm_add_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(x + v)), cx4);
    const __m128i ty = _mm_add_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(y + v)), cy4);
    const __m128i in = _mm_and_si128(_mm_cmpgt_epi32(lim4, tx), _mm_cmpgt_epi32(lim4, ty));
    return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(in)));
  };
  uint32_t v = v0;
  for (; v + 8 < v1; v += 4)
    for (unsigned mask = four(v); mask; mask &= mask - 1)
      hit(v + static_cast<uint32_t>(__builtin_ctz(mask)));
  // The last at most eight members (v1 - v of them), without a branch on their number.
  unsigned mask = (four(v) | four(v + 4) << 4) & ((1u << (v1 > v ? v1 - v : 0)) - 1);
  for (; mask; mask &= mask - 1) hit(v + static_cast<uint32_t>(__builtin_ctz(mask)));
}
#endif
// sse: x, y, xu, yu and D fit the 32-bit filter (Binned::fits for x and y, fits_sse for xu, yu).
template <class Hit>
inline void scan_bbox(const int32_t* x, const int32_t* y, uint32_t v0, uint32_t v1, int64_t xu,
                      int64_t yu, int64_t D, bool sse, Hit&& hit) {
#ifdef __SSE2__
  if (sse)
    return scan_bbox_sse(x, y, v0, v1, static_cast<int32_t>(xu), static_cast<int32_t>(yu),
                         static_cast<int32_t>(D), hit);
#else
  (void)sse;
#endif
  for (uint32_t v = v0; v < v1; ++v)
    if (bbox_candidate(x[v] - xu, y[v] - yu, D)) hit(v);
}

// The first n entries of a buffer, for a range-for.
struct Span {
  const uint64_t* p;
  size_t n;
  const uint64_t* begin() const { return p; }
  const uint64_t* end() const { return p + n; }
};
}  // namespace

size_t ColumnEngine::bin_of(int64_t y) const {
  // (y + H) / 2R, truncating; a shift when 2R is a power of two and y + H >= 0 (the same value).
  const int64_t v = y + m_k.half_height;
  const int64_t b = (v >= 0 && m_diam_shift >= 0 ? v >> m_diam_shift : v / m_k.diameter) + 2;
  return static_cast<size_t>(std::clamp<int64_t>(b, 1, static_cast<int64_t>(m_nbins) - 2));
}

namespace {
// bin_members' loops, with `members` null (kAll: every record of q) or not as a compile-time
// constant (speed only).
// With kAll, also the records whose x >= strip_x into strip, their number into n_strip.
template <bool kAll>
bool bin_into(const Record* rec, const uint32_t* members, size_t n, size_t nb, int64_t hh,
              int64_t D, int sh, uint32_t* start, uint32_t* bin, uint32_t* idx, int32_t* xs,
              int32_t* ys, int64_t strip_x, uint32_t* strip, size_t& n_strip) {
  const int64_t top = static_cast<int64_t>(nb) - 2;
  std::fill(start, start + nb + 1, 0u);
  size_t ns = 0;
  for (size_t t = 0; t < n; ++t) {
    const Record& r = rec[kAll ? t : members[t]];
    const int64_t v = r.y + hh;  // bin_of(), inlined
    const int64_t b = std::clamp<int64_t>((v >= 0 && sh >= 0 ? v >> sh : v / D) + 2, 1, top);
    bin[t] = static_cast<uint32_t>(b);
    ++start[b];
    if (kAll) {
      strip[ns] = static_cast<uint32_t>(t);
      ns += r.x >= strip_x;
    }
  }
  n_strip = ns;
  uint32_t acc = 0;
  for (size_t b = 0; b <= nb; ++b) {
    acc += start[b];
    start[b] = acc;  // for now: the end of bin b
  }
  // Every x and y in [-2^29, 2^29) iff each plus 2^29 (mod 2^32) is below 2^30.
  uint32_t span = 0;
  for (size_t t = n; t-- > 0;) {  // backwards from each bin's end: leaves start[b] at its start
    const uint32_t slot = --start[bin[t]];
    const uint32_t i = kAll ? static_cast<uint32_t>(t) : members[t];
    const Record& r = rec[i];
    idx[slot] = i;
    xs[slot] = r.x;
    ys[slot] = r.y;
    span |= (static_cast<uint32_t>(r.x) + (1u << 29)) | (static_cast<uint32_t>(r.y) + (1u << 29));
  }
  return span < (1u << 30);
}
}  // namespace

// Counting sort of the members (ascending record indices; null: all of q) into y-bins, stable,
// so that each bin lists its members in ascending index order. Bins 0 and nb-1 stay empty.
size_t ColumnEngine::bin_members(const std::vector<Record>& q, const uint32_t* members, size_t n,
                                 Binned& out, int64_t strip_x) {
  const size_t nb = m_nbins;
  // Locals (not members) in the loops: the counter stores could otherwise alias them.
  const int64_t hh = m_k.half_height, D = m_k.diameter;
  uint32_t* const start = grow(out.start, nb + 1);
  uint32_t* const bin = grow(out.bin, n);
  uint32_t* const idx = grow(out.idx, n);
  int32_t* const xs = grow(out.x, n + 8);  // padded for scan_bbox
  int32_t* const ys = grow(out.y, n + 8);
  size_t n_strip = 0;
  const bool coords_fit =
      members ? bin_into<false>(q.data(), members, n, nb, hh, D, m_diam_shift, start, bin, idx,
                                xs, ys, strip_x, nullptr, n_strip)
              : bin_into<true>(q.data(), nullptr, n, nb, hh, D, m_diam_shift, start, bin, idx,
                               xs, ys, strip_x, grow(m_left, n), n_strip);
  out.fits = coords_fit && D > 0 && D < (int64_t{1} << 30);
  return n_strip;
}

// The pairs within column k, checked in the hardware's order. Bins of height 2R by y: a
// functional shortcut that finds exactly the pairs the hardware's all-pairs scan finds (|dy| < 2R
// needs the same or an adjacent bin), then visits them in the hardware's order (i ascending,
// then j ascending) by sorting the candidate pairs. Returns the size of the column's right
// strip (base + x >= the next boundary - 2R), listed in m_left on the way.
[[gnu::always_inline]] inline size_t ColumnEngine::within_pairs(int k, CcWork& w) {
  std::vector<Record>& p = col(k).p;
  const int64_t D = m_k.diameter;
  const size_t M = p.size();
  const size_t nb = m_nbins;
  Binned& B = m_within;
  const size_t right_strip =
      bin_members(p, nullptr, M, B, m_bound[static_cast<size_t>(k) + 1] - D - m_bound[static_cast<size_t>(k)]);
  // Every scanned pair is written to the next free entry, which only counts when the pair
  // passes the filter (no branch on the filter's outcome).
  size_t nc = 0;
  const uint32_t* const bidx = B.idx.data();
  const int32_t* const bx = B.x.data();
  const int32_t* const by = B.y.data();
  const uint32_t* const bstart = B.start.data();
  const bool sse = B.fits;  // the members' x, y (so every xu, yu too) fit the 32-bit filter
  for (size_t b = 1; b + 1 < nb; ++b) {
    const uint32_t s0 = bstart[b], s1 = bstart[b + 1], s2 = bstart[b + 2];
    if (s1 == s0) continue;
    uint64_t* const cand = grow_keep(m_cand, nc + size_t{s1 - s0} * (s2 - s0));
    uint64_t* out = cand + nc;  // a local pointer: its stores cannot alias the loop's state
    for (uint32_t u = s0; u < s1; ++u) {
      const uint64_t iu = bidx[u];
      // The rest of bin b, then bin b+1.
      scan_bbox(bx, by, u + 1, s2, bx[u], by[u], D, sse, [&](uint32_t v) {
        const uint64_t iv = bidx[v];
        *out++ = iu < iv ? (iu << 32) | iv : (iv << 32) | iu;
      });
    }
    nc = static_cast<size_t>(out - cand);
  }
  std::sort(m_cand.begin(), m_cand.begin() + static_cast<std::ptrdiff_t>(nc));
  for (const uint64_t c : Span{m_cand.data(), nc}) {
    Record& a = p[c >> 32];
    Record& b = p[c & 0xffffffffu];
    check_pair(&a, &b, a.id, b.id, b.x - a.x, b.y - a.y, w);
  }
  return right_strip;
}

// Boundary strips with the next column: particles within 2R of the shared boundary. When the
// next column belongs to another board, it is that board's edge copy, and only this board's
// records are written (the other board checks the same pairs for its own).
[[gnu::always_inline]] inline void ColumnEngine::next_column_pairs(int k, CcWork& w, size_t right_strip) {
  if (k + 1 >= columns()) return;
  const bool foreign = board_of(k + 1) != board_of(k);
  std::vector<Record>& q = foreign ? halo(k + 1).rec : col(k + 1).p;
  cross_check(col(k).p, m_bound[static_cast<size_t>(k)], q,
              m_bound[static_cast<size_t>(k + 1)], true, !foreign, w, w.pairs_cross, right_strip);
}

void ColumnEngine::need_loaded(int k, const char* unit) const {
  if (!col(k).resident)
    throw std::logic_error(std::string("ColumnEngine::") + unit + ": column " + std::to_string(k) +
                           " is not loaded (load it first: the engine's order, engine/column_engine.hpp)");
}

CcWork ColumnEngine::contact_check(int k) {
  CcWork w;
  need_loaded(k, "contact_check");
  if (k + 1 < columns() && board_of(k + 1) == board_of(k)) need_loaded(k + 1, "contact_check");
  std::vector<Record>& p = col(k).p;
  const size_t M = p.size();
  w.particles = M;
  // The pairs the unit steps through (section 4.3.2: "N^2" checks; docs/hardware-rules.md).
  // Either way each particle's slots receive the same neighbours in the same order (ascending
  // index), so only the time differs: the enumeration below is the unordered one.
  w.pairs_within = m_cfg.fpga.cc_pairs == CcPairs::ordered ? M * M : M * (M - (M > 0 ? 1 : 0)) / 2;
  // The first column of a board checks the pairs with the left neighbour board's edge copy
  // first: on one board those pairs are written by the previous column's check, before this one.
  if (k > 0 && board_of(k - 1) != board_of(k))
    cross_check(halo(k - 1).rec, m_bound[static_cast<size_t>(k - 1)], p,
                m_bound[static_cast<size_t>(k)], false, true, w, w.pairs_halo);
  const size_t right_strip = within_pairs(k, w);
  next_column_pairs(k, w, right_strip);
  m_stats.pair_checks += w.pairs_within + w.pairs_cross;
  m_stats.halo_pair_checks += w.pairs_halo;
  m_stats.candidates += w.candidates;
  return w;
}

// The pairs between the right strip of `left` (a column whose left boundary is base_l) and the
// left strip of `right` (whose left boundary is `edge`), visited in the hardware's order (left
// index, then right index), written into the records asked for.
void ColumnEngine::cross_check(std::vector<Record>& left, int64_t base_l, std::vector<Record>& right,
                               int64_t edge, bool into_left, bool into_right, CcWork& w,
                               uint64_t& pairs, size_t left_n) {
  const int64_t D = m_k.diameter;
  const size_t M = left.size();
  uint32_t* const l = grow(m_left, M);
  const size_t MR = right.size();
  uint32_t* const r = grow(m_right, MR);
  size_t nl = left_n, nr = 0;
  if (left_n == kStripUnknown) {
    nl = 0;
    for (size_t i = 0; i < M; ++i) {
      l[nl] = static_cast<uint32_t>(i);
      nl += base_l + left[i].x >= edge - D;
    }
  }
  const Record* const rr = right.data();
  for (size_t j = 0; j < MR; ++j) {
    r[nr] = static_cast<uint32_t>(j);
    nr += rr[j].x < D;
  }
  pairs += nl * nr;
  if (nl == 0 || nr == 0) return;
  Binned& R = m_strip;
  bin_members(right, r, nr, R);
  size_t nc = 0;
  const uint32_t* const ridx = R.idx.data();
  const int32_t* const rx = R.x.data();
  const int32_t* const ry = R.y.data();
  for (size_t t = 0; t < nl; ++t) {
    const uint32_t i = l[t];
    const size_t b = bin_of(left[i].y);
    const int64_t xi = base_l + left[i].x - edge, yi = left[i].y;
    const uint32_t v0 = R.start[b - 1], v1 = R.start[b + 2];  // bins b-1, b, b+1
    uint64_t* const cand = grow_keep(m_cand, nc + (v1 - v0));
    uint64_t* out = cand + nc;
    scan_bbox(rx, ry, v0, v1, xi, yi, D, R.fits && fits_sse(xi) && fits_sse(yi),
              [&](uint32_t v) { *out++ = (uint64_t{i} << 32) | ridx[v]; });
    nc = static_cast<size_t>(out - cand);
  }
  std::sort(m_cand.begin(), m_cand.begin() + static_cast<std::ptrdiff_t>(nc));
  for (const uint64_t c : Span{m_cand.data(), nc}) {
    Record& a = left[c >> 32];
    Record& b = right[c & 0xffffffffu];
    check_pair(into_left ? &a : nullptr, into_right ? &b : nullptr, a.id, b.id,
               edge + b.x - (base_l + a.x), b.y - a.y, w);
  }
}

// Adaptive cell boundaries (section 4.3.9): at each step boundary, the boundary between columns
// k and k+1 moves by R away from a column above fpga.col_high, or towards one below
// fpga.col_low, effective at the next step boundary. A move is refused (and counted) when the
// column it shrinks would be narrower than fpga.col_min_width even if its other boundary moved
// inwards too. Decided from the step's starting populations and widths only, so that every
// board decides a shared boundary alike.
void ColumnEngine::decide_boundaries(const std::vector<int>* populations) {
  // A part decides the boundaries of its own columns (the first and last shared with its
  // neighbours, who decide them alike); the two beyond (its neighbours' edge columns' outer
  // boundaries) it is given (set_next_boundary).
  const int b0 = std::max(1, m_lo), b1 = std::min(columns() - 1, m_hi);
  for (int b = std::max(0, m_lo - 1); b <= std::min(columns(), m_hi + 1); ++b)
    m_bound_next[static_cast<size_t>(b)] = m_bound[static_cast<size_t>(b)];
  const int hi = m_cfg.fpga.col_high, lo = m_cfg.fpga.col_low;
  auto pop = [&](int k) { return populations ? (*populations)[static_cast<size_t>(k)] : population(k); };
  for (int k = b0 - 1; k < b1; ++k) {
    const int mk = pop(k), mn = pop(k + 1);
    int dir = 0;  // -1: boundary moves left (k shrinks), +1: right (k+1 shrinks)
    if (mk > hi && mn <= hi) dir = -1;
    else if (mn > hi && mk <= hi) dir = +1;
    else if (mk < lo && mn >= lo) dir = +1;
    else if (mn < lo && mk >= lo) dir = -1;
    if (dir == 0) continue;
    // A part counts the boundaries whose left column it owns (each is decided by every part).
    const bool counts = owns(k);
    const size_t b = static_cast<size_t>(k + 1);
    const int64_t shrinking = dir < 0 ? m_bound[b] - m_bound[b - 1] : m_bound[b + 1] - m_bound[b];
    if (shrinking - 2 * m_k.radius < m_min_width) {
      m_stats.boundary_clamps += counts;
      continue;
    }
    m_bound_next[b] += dir * m_k.radius;
    m_stats.boundary_moves += counts;
  }
}

// Records that crossed into a column at the step boundary join it, from the left neighbour
// first. A column already at fpga.bram_capacity loses the excess, as the hardware would
// (section 4.3.9); each loss is recorded by id.
void ColumnEngine::merge_arrivals() {
  // A part's movers arrive only in its own columns (those for a neighbour board's left with
  // take_movers).
  m_arrived.resize(static_cast<size_t>(columns()));
  for (size_t k = static_cast<size_t>(m_lo); k < static_cast<size_t>(m_hi); ++k) {
    m_arrived[k] = 0;
    Column& c = col(static_cast<int>(k));
    for (std::vector<Record>* in : {&c.from_left, &c.from_right}) {
      for (const Record& r : *in) {
        ++m_arrived[k];
        append(static_cast<int>(k), r, "column overflow");
      }
      in->clear();
    }
  }
}

void ColumnEngine::set_partition(const std::vector<int>& first) {
  if (is_part()) throw std::logic_error("ColumnEngine::set_partition on one board's part");
  m_board_of.assign(static_cast<size_t>(columns()), 0);
  for (size_t b = 0; b < first.size(); ++b)
    for (int k = std::max(0, first[b]); k < columns(); ++k) m_board_of[static_cast<size_t>(k)] = static_cast<int>(b);
  take_halos();
}

void ColumnEngine::take_halos() {
  m_halo.assign(m_cols.size(), Halo{});
  if (m_board_of.empty()) return;  // (the whole engine stores every column)
  for (int k = 0; k < columns(); ++k) {
    const bool edge = (k > 0 && board_of(k - 1) != board_of(k)) ||
                      (k + 1 < columns() && board_of(k + 1) != board_of(k));
    if (!edge) continue;
    Halo& h = halo(k);
    decode(k, h.rec);
    index_halo(h);
  }
}

void ColumnEngine::index_halo(Halo& h) {
  h.by_id.clear();
  for (size_t i = 0; i < h.rec.size(); ++i) h.by_id.emplace_back(h.rec[i].id, static_cast<uint32_t>(i));
  std::sort(h.by_id.begin(), h.by_id.end());
}

// The slots of a record read from SRAM: a reference outside the particle ids, or a state the
// layout does not define, empties the slot (counted).
namespace {
// r.live names the slots that are not empty (as unpack derives it).
void check_slots(Record& r, size_t ids, uint64_t& bad) {
  for (unsigned m = r.live; m != 0; m &= m - 1) {
    const unsigned s = static_cast<unsigned>(__builtin_ctz(m));
    Slot& sl = r.slots[s];
    if (sl.id < ids && static_cast<uint8_t>(sl.state) <= static_cast<uint8_t>(SlotState::current)) continue;
    ++bad;
    sl = Slot{};
    r.live = static_cast<uint16_t>(r.live & ~(1u << s));
  }
}
}  // namespace

void ColumnEngine::put_column(int k, std::vector<Record>& recs) {
  Column& c = col(k);
  if (recs.size() != static_cast<size_t>(c.n))
    throw std::logic_error("ColumnEngine::put_column: column " + std::to_string(k) + " read with " +
                           std::to_string(recs.size()) + " records, holds " + std::to_string(c.n));
  read_back(c, recs.data());
  if (c.resident) {
    c.p.swap(recs);
    return;
  }
  // Between steps: the records become the column's bytes.
  pack_into(k, 0, recs.data(), recs.size(), false);
}

void ColumnEngine::load_column(int k, const uint8_t* src, const SramRecord& layout) {
  Column& c = col(k);
  if (c.resident) throw std::logic_error("ColumnEngine::load_column: column " + std::to_string(k) + " is already loaded");
  take_buffer(c);
  layout.unpack_column(src, static_cast<size_t>(c.n), c.p);
  read_back(c, c.p.data());
}

// Column c's n records as read from SRAM: each gets the identity of its place back (counted
// when its bytes named another), a slot naming no particle is emptied (counted), and under
// fpga.slot_policy = nearest the distance fields and touch bits, which the SRAM record does not
// carry, are the engine's.
void ColumnEngine::read_back(const Column& c, Record* recs) {
  for (size_t i = 0; i < static_cast<size_t>(c.n); ++i) {
    Record& r = recs[i];
    if (r.id != c.ids[i]) {  // the identity is the simulator's: kept by the count and order
      ++m_stats.sram_bad_ids;
      r.id = c.ids[i];
    }
    if (r.live != 0) check_slots(r, m_where.ids(), m_stats.sram_bad_refs);
    if (m_nearest) {
      r.dist = c.dist[i];
      r.touch = c.touch[i];
    }
  }
}

void ColumnEngine::put_halo(int k, std::vector<Record>& recs) {
  Halo& h = halo(k);
  h.rec.swap(recs);
  size_t keep = 0;
  for (size_t i = 0; i < h.rec.size(); ++i) {
    Record& r = h.rec[i];
    if (r.id >= m_where.ids()) {
      ++m_stats.sram_bad_ids;
      continue;
    }
    if (r.live != 0) check_slots(r, m_where.ids(), m_stats.sram_bad_refs);
    if (keep != i) h.rec[keep] = r;
    ++keep;
  }
  h.rec.resize(keep);
  index_halo(h);
}

const Record* ColumnEngine::halo_find(int col, uint32_t id) const {
  if (!stored(col)) return nullptr;
  const Halo& h = halo(col);
  auto it = std::lower_bound(h.by_id.begin(), h.by_id.end(), std::make_pair(id, 0u));
  return it != h.by_id.end() && it->first == id ? &h.rec[it->second] : nullptr;
}

// Interface unit, reading column k into block RAM (its arrivals joined it at the step boundary).
IfWork ColumnEngine::load(int k) {
  IfWork w;
  acquire(k);
  w.records = col(k).p.size();
  w.arrived = m_arrived.empty() ? 0 : m_arrived[static_cast<size_t>(k)];
  return w;
}

namespace {
// A record's domain flags at global x xg (column-relative x, and y): bit 0 its centre outside the
// domain, bit 1 x or y at the position word's edge, where the movement unit clamps (the range
// tests as unsigned comparisons: v < lo or v > hi iff v - lo > hi - lo; x, y are int32, so x * x
// is exact).
inline uint8_t domain_flags(int64_t xg, int64_t x, int64_t y, uint64_t uwidth, int64_t half_height,
                            uint64_t uheight, int64_t edge2) {
  return static_cast<uint8_t>(
      static_cast<unsigned>((static_cast<uint64_t>(xg) > uwidth) | (static_cast<uint64_t>(y + half_height) > uheight)) |
      static_cast<unsigned>((x * x == edge2) | (y * y == edge2)) << 1);
}
}  // namespace

// Interface unit, writing column k back: each record is re-based to the next step's boundaries;
// one that now lies in a neighbour column is handed to it (reboxing, section 4.3.8).
IfWork ColumnEngine::store(int k) {
  IfWork w;
  Column& here = col(k);
  if (!here.resident) throw std::logic_error("ColumnEngine::store: column " + std::to_string(k) + " was not loaded");
  std::vector<Record>& p = here.p;
  w.records = p.size();
  const int64_t base = m_bound[static_cast<size_t>(k)];
  const int64_t lo = m_bound_next[static_cast<size_t>(k)];
  const int64_t hi = m_bound_next[static_cast<size_t>(k + 1)];
  const int64_t lo_k = k > 0 ? lo : INT64_MIN;                     // leaves to the left
  const int64_t hi_k = k + 1 < columns() ? hi : INT64_MAX;         // leaves to the right
  const size_t n = p.size();
  const int64_t width = m_k.width, half_height = m_k.half_height, edge = m_k.fmt.pos.max_raw();
  if (m_next_pos.size() < m_next_n + n) {
    // A step stores the records it started with: room for them at once (no doubling growth),
    // a sixteenth more when movers brought more.
    const size_t need = std::max(m_next_n + n, m_start_pos.size());
    if (m_next_pos.capacity() < need)
      m_next_pos.reserve(std::max(need, m_next_pos.capacity() + m_next_pos.capacity() / 16));
    m_next_pos.resize(m_next_n + n);
  }
  // Locals in the loop (speed only): the record stores cannot alias them.
  StartPos* const next = m_next_pos.data() + m_next_n;
  m_next_n += n;
  Record* const rec = p.data();
  const uint64_t uwidth = static_cast<uint64_t>(width), uheight = static_cast<uint64_t>(2 * half_height);
  const int64_t edge2 = edge * edge;  // x, y are int32: x * x is exact
  size_t keep = 0;
  for (size_t i = 0; i < n; ++i) {
    Record& r = rec[i];
    const int64_t x = r.x, y = r.y;
    const int64_t xg = base + x;
    next[i] = {xg, r.y, r.id};
    // Outside the domain, or at the word's edge (where the movement unit clamps): noted when
    // the movement update took the record there from a position that was not (Record::was).
    const unsigned where = domain_flags(xg, x, y, uwidth, half_height, uheight, edge2);
    if (where & ~unsigned{r.was}) note_domain_event(r, k, where & ~unsigned{r.was});
    if (xg >= lo_k && xg < hi_k) {  // stays: re-based in place, compacted over any movers
      r.x = static_cast<int32_t>(xg - lo);
      if (keep != i) rec[keep] = r;
      ++keep;
      continue;
    }
    // A mover (the right neighbour wins if both tests held, as before: lo <= hi always).
    const int dest = xg >= hi_k ? k + 1 : k - 1;
    ++w.moved;
    ++m_stats.reboxed;
    m_where.at(r.id) = Where{};
    Column& d = col(dest);
    std::vector<Record>& to = dest < k ? d.from_right : d.from_left;
    to.push_back(r);
    to.back().x = static_cast<int32_t>(xg - m_bound_next[static_cast<size_t>(dest)]);
  }
  p.resize(keep);
  m_kept[static_cast<size_t>(k)] = static_cast<int>(keep);
  if (w.moved) reindex(k);
  retire(k);
  return w;
}

namespace {
// The default datapath (16-bit words, 10 and 18 fraction bits, symmetric rounding of products)
// with its formats as compile-time constants; the movement rounding is the one named.
template <fx::Round Move>
using DefaultFormats = detail::FixedFormats<Move, fx::Round::rnd_inf, 16, 10, 18>;
}  // namespace

FuWork ColumnEngine::force_update(int k) {
  using fx::Round;
  need_loaded(k, "force_update");
  // The force unit does not use the movement rounding: any Move names the same formats.
  if (m_fixed_formats && DefaultFormats<Round::trn_zero>::matches_formats(m_k))
    return force_column(k, DefaultFormats<Round::trn_zero>{});
  if (m_fixed_formats && m_k.fmt.prod == Round::rnd_inf)
    return force_column(k, detail::FixedModes<Round::trn_zero, Round::rnd_inf>{});
  return force_column(k, detail::modes_of(m_k));
}

// What force_column holds for one column: its left boundary, the boards' edge copies next to
// it, the walls and the slots in use.
struct ColumnEngine::ForceColumn {
  int64_t base = 0;
  int halo_l = -1, halo_r = -1;  // neighbours in another board's columns: that board's edge copy
  int64_t radius = 0, width = 0, half_height = 0;
  bool spring_walls = false, left_wall = false, right_wall = false;
  int slots = 0;
  unsigned slot_bits = 0;  // the live bits of the slots in use
  bool sector = false;     // fpga.slot_policy = sector
};

// One particle's sums before saturation and what it evaluated (contacts and wall contacts).
struct ColumnEngine::ForceSums {
  int64_t sx = 0, sy = 0, sm = 0;
  uint64_t contacts = 0, touching = 0, walls = 0;
};

// The neighbour a slot names: in a board's edge copy next to the column, else where m_where
// has it (its column in jcol); null when an overflow dropped it.
[[gnu::always_inline]] inline const Record* ColumnEngine::slot_neighbour(const ForceColumn& c, uint32_t id,
                                                                          int& jcol) const {
  const Record* jp = nullptr;
  if (c.halo_l >= 0 && (jp = halo_find(c.halo_l, id))) jcol = c.halo_l;
  else if (c.halo_r >= 0 && (jp = halo_find(c.halo_r, id))) jcol = c.halo_r;
  if (jp) return jp;
  const Where wj = m_where.get(id);
  if (wj.col < 0) return nullptr;
  jcol = wj.col;
  const std::vector<Record>& q = col(wj.col).p;
  if (__builtin_expect(static_cast<size_t>(wj.idx) >= q.size(), 0))
    throw std::logic_error("ColumnEngine: particle " + std::to_string(id) + "'s column " + std::to_string(wj.col) +
                           " is not in a block-RAM buffer when a neighbour's force update reads it");
  return &q[static_cast<size_t>(wj.idx)];
}

// The force update of record r's current slots (section 4.3.3): each contact evaluated, a slot
// whose pair no longer touches (or whose neighbour is gone) emptied, a touching one kept as old
// with its forces, and the forces and moment summed into f.
template <class Modes>
[[gnu::always_inline]] inline void ColumnEngine::contact_forces(const ForceColumn& c, const Modes& md, Record& r,
                                                                int64_t xi, ForceSums& f, SatCounts& sat) {
  unsigned live = r.live & ~c.slot_bits;  // the slots past `slots` (never filled) as they are
  for (int s = 0; s < c.slots; ++s) {
    Slot& sl = r.slots[static_cast<size_t>(s)];
    if (sl.state == SlotState::old) {
      if (c.sector && sl.fs != 0) ++m_stats.sector_history_orphaned;
      sl = Slot{};
    }
    if (sl.state != SlotState::current) continue;
    int jcol = -1;
    const Record* const jp = slot_neighbour(c, sl.id, jcol);
    if (!jp) {  // the neighbour was dropped by an overflow
      sl = Slot{};
      continue;
    }
    const Record& j = *jp;
    ContactIn in;
    in.dx = m_bound[static_cast<size_t>(jcol)] + j.x - xi;
    in.dy = j.y - r.y;
    in.dvx = j.vx - r.vx;
    in.dvy = j.vy - r.vy;
    in.wi = r.w;
    in.wj = j.w;
    in.fs_old = sl.fs;
    if (c.sector && ((sl.fn & kSectorHistory) == 0 || ((static_cast<uint32_t>(sl.fn) ^ sl.id) & kTagMask) != 0)) {
      if (sl.fs != 0) ++m_stats.sector_history_dropped;  // another neighbour's history
      in.fs_old = 0;
    }
    ++f.contacts;
    const ContactOut out = force_contact(m_k, md, in, sat);
    if (!out.touching) {
      sl = Slot{};
      continue;
    }
    ++f.touching;
    sl.fn = static_cast<int32_t>(out.fn);
    sl.fs = static_cast<int32_t>(out.fs);
    sl.state = SlotState::old;
    live |= 1u << s;
    f.sx += out.fx;
    f.sy += out.fy;
    f.sm += out.m;
  }
  r.live = static_cast<uint16_t>(live);
}

// The spring walls' forces on record r (at global x xi), added to f.
template <class Modes>
[[gnu::always_inline]] inline void ColumnEngine::wall_forces(const ForceColumn& c, const Modes& md, const Record& r,
                                                             int64_t xi, ForceSums& f, SatCounts& sat) const {
  // wall_force is 0 at h >= R; the test here only saves the call.
  auto wall = [&](int64_t h, int64_t v_in) -> int64_t {
    if (h >= c.radius) return 0;
    const int64_t fw = wall_force(m_k, md, h, v_in, sat);
    if (fw != 0) ++f.walls;
    return fw;
  };
  if (c.left_wall) f.sx += wall(xi, -r.vx);
  if (c.right_wall) f.sx -= wall(c.width - xi, r.vx);
  f.sy += wall(r.y + c.half_height, -r.vy);
  f.sy -= wall(c.half_height - r.y, r.vy);
}

template <class Modes>
FuWork ColumnEngine::force_column(int k, const Modes& md) {
  FuWork w;
  std::vector<Record>& p = col(k).p;
  w.particles = p.size();
  ForceColumn c;
  c.base = m_bound[static_cast<size_t>(k)];
  c.spring_walls = m_k.walls == WallKind::spring;
  c.left_wall = k == 0;
  c.right_wall = k + 1 == columns();
  c.halo_l = k > 0 && board_of(k - 1) != board_of(k) ? k - 1 : -1;
  c.halo_r = k + 1 < columns() && board_of(k + 1) != board_of(k) ? k + 1 : -1;
  c.radius = md.radius(m_k);
  c.width = m_k.width;
  c.half_height = m_k.half_height;
  c.slots = m_slots;
  c.slot_bits = (1u << c.slots) - 1;
  c.sector = m_sector;
  const fx::Format V = md.vel(m_k);
  SatCounts sat;  // this column's saturations, added to the totals at the end
  uint64_t contacts = 0, touching = 0, wall_contacts = 0, cycles = 0;
  // A record without contacts (no bit in `live`) and at least R from every spring wall (the
  // centre in [x_lo, x_hi] x [y_lo, y_hi]: wall_force is 0 at h >= R) has nothing to evaluate:
  // zero sums (no saturation), one cycle (speed only: what the general path below gives).
  const int64_t x_lo = c.spring_walls && c.left_wall ? c.radius : INT64_MIN;
  const int64_t x_hi = c.spring_walls && c.right_wall ? c.width - c.radius : INT64_MAX;
  const int64_t y_lo = c.spring_walls ? c.radius - c.half_height : INT64_MIN;
  const int64_t y_hi = c.spring_walls ? c.half_height - c.radius : INT64_MAX;
  for (Record& r : p) {
    const int64_t xi = c.base + r.x;
    if (r.live == 0 && xi >= x_lo && xi <= x_hi && r.y >= y_lo && r.y <= y_hi) {
      r.fx = r.fy = r.m = 0;
      ++cycles;
      continue;
    }
    ForceSums f;
    if (r.live != 0) contact_forces(c, md, r, xi, f, sat);  // an all-empty record has nothing to do
    if (c.spring_walls) wall_forces(c, md, r, xi, f, sat);
    contacts += f.contacts;
    touching += f.touching;
    wall_contacts += f.walls;
    cycles += std::max<uint64_t>(1, f.contacts + f.walls);
    r.fx = static_cast<int32_t>(fx::saturate(f.sx, V, sat[Sat::fu_fsum]));
    r.fy = static_cast<int32_t>(fx::saturate(f.sy, V, sat[Sat::fu_fsum]));
    r.m = static_cast<int32_t>(fx::saturate(f.sm, V, sat[Sat::fu_msum]));
  }
  w.contacts = contacts;
  w.touching = touching;
  w.wall_contacts = wall_contacts;
  w.cycles = cycles;
  m_stats.saturations += sat;
  m_stats.contacts_evaluated += w.contacts;
  m_stats.touching += w.touching;
  m_stats.wall_contacts += w.wall_contacts;
  return w;
}

namespace {
// The movement unit over one column, with the rounding modes as `Modes` (compile-time constants
// for the common configurations) and the saturation counts gathered locally.

template <class Modes>
void move_column(const Constants& k, const Modes& md, std::vector<Record>& p, int64_t base,
                 SatCounts& sat) {
  const uint64_t uwidth = static_cast<uint64_t>(k.width), uheight = static_cast<uint64_t>(2 * k.half_height);
  const int64_t edge = k.fmt.pos.max_raw(), edge2 = edge * edge;
  for (Record& r : p) {
    r.was = domain_flags(base + r.x, r.x, r.y, uwidth, k.half_height, uheight, edge2);
    if (r.fixed()) {
      r.vx = r.vy = r.w = 0;
      continue;
    }
    MoveState s{r.x, r.y, r.theta, r.vx, r.vy, r.w};
    move_particle(k, md, s, r.fx, r.fy, r.m, base, sat);
    r.x = static_cast<int32_t>(s.x);
    r.y = static_cast<int32_t>(s.y);
    r.theta = static_cast<int32_t>(s.theta);
    r.vx = static_cast<int32_t>(s.vx);
    r.vy = static_cast<int32_t>(s.vy);
    r.w = static_cast<int32_t>(s.w);
  }
}
}  // namespace

MuWork ColumnEngine::movement_update(int k) {
  MuWork w;
  need_loaded(k, "movement_update");
  std::vector<Record>& p = col(k).p;
  w.particles = p.size();
  const int64_t base = m_bound[static_cast<size_t>(k)];
  SatCounts sat;
  // A local copy of the constants (without the force unit's LUT, so no allocation): the
  // record stores in the loop cannot alias it, so its fields stay in registers.
  const Constants kl = m_k_move;
  using fx::Round;
  using detail::FixedModes;
  const bool fixed = m_fixed_formats, rnd_inf = m_k.fmt.prod == Round::rnd_inf;
  const Round mv = m_k.fmt.move;
  if (fixed && DefaultFormats<Round::trn_zero>::matches(m_k))
    move_column(kl, DefaultFormats<Round::trn_zero>{}, p, base, sat);
  else if (fixed && DefaultFormats<Round::rnd_inf>::matches(m_k))
    move_column(kl, DefaultFormats<Round::rnd_inf>{}, p, base, sat);
  else if (fixed && DefaultFormats<Round::trn>::matches(m_k))
    move_column(kl, DefaultFormats<Round::trn>{}, p, base, sat);
  else if (fixed && rnd_inf && mv == Round::trn_zero)
    move_column(kl, FixedModes<Round::trn_zero, Round::rnd_inf>{}, p, base, sat);
  else if (fixed && rnd_inf && mv == Round::rnd_inf)
    move_column(kl, FixedModes<Round::rnd_inf, Round::rnd_inf>{}, p, base, sat);
  else if (fixed && rnd_inf && mv == Round::trn)
    move_column(kl, FixedModes<Round::trn, Round::rnd_inf>{}, p, base, sat);
  else
    move_column(kl, detail::modes_of(m_k), p, base, sat);
  m_stats.saturations += sat;
  return w;
}

// A record whose centre has just left the domain (kind bit 0) or whose x or y has just been
// clamped at the position word's edge (bit 1): counted, and listed up to kMaxListed.
void ColumnEngine::note_domain_event(const Record& r, int k, unsigned kind) {
  static const char* const kWhy[] = {"", "left the domain", "position clamped at the word edge",
                                     "left the domain, position clamped at the word edge"};
  m_stats.domain_exits += kind & 1u;
  m_stats.position_clamps += (kind >> 1) & 1u;
  if (m_stats.left_domain.size() < EngineStats::kMaxListed)
    m_stats.left_domain.push_back({r.id, m_step + 1, k, kWhy[kind & 3u]});
}

// The positions of every particle at the start of a step, so that a step whose contact check
// finds no touching contact can be checked against them afterwards. store() collects the next
// step's as it writes the records back; this is the same from the state (construction).
void ColumnEngine::save_step_start() {
  size_t n = 0;
  for (int kk = m_c0; kk < m_c1; ++kk) n += static_cast<size_t>(population(kk));
  m_start_pos.clear();
  m_start_pos.reserve(n);
  for (int kk = m_c0; kk < m_c1; ++kk)
    for (const Record& r : column(kk)) m_start_pos.push_back({m_bound[static_cast<size_t>(kk)] + r.x, r.y, r.id});
  m_next_n = 0;
  m_touching_at_start = m_stats.touching;
}

// An independent check of the contact check unit: a uniform cell grid
// over the step's starting positions, every pair of neighbouring cells, the force unit's own
// touching test (d^2 < (2R)^2 in pos raw). Run only after a step without touching contacts, so
// it costs nothing in a packed assembly; a sparse one pays one O(N) pass per contact-free step.
void ColumnEngine::check_missed_contacts() {
  std::pair<uint32_t, uint32_t> first;
  const uint64_t pairs = overlapping_pairs(m_k, {&m_start_pos}, first);
  if (pairs == 0) return;
  ++m_stats.missed_contact_steps;
  if (m_stats.missed_contacts.size() < EngineStats::kMaxMissedListed)
    m_stats.missed_contacts.push_back({m_step + 1, pairs, first.first, first.second});
}

uint64_t ColumnEngine::overlapping_pairs(const Constants& k,
                                         const std::vector<const std::vector<StartPos>*>& q,
                                         std::pair<uint32_t, uint32_t>& first) {
  size_t n = 0;
  for (const std::vector<StartPos>* v : q) n += v->size();
  first = {UINT32_MAX, UINT32_MAX};
  if (n < 2) return 0;
  // Cells of at least 2R, doubled while the grid would have more cells than particles.
  int64_t cell = k.diameter;
  int64_t nx = 0, ny = 0;
  for (;;) {
    nx = k.width / cell + 1;
    ny = 2 * k.half_height / cell + 1;
    if (nx * ny <= static_cast<int64_t>(n) + 1024) break;
    cell *= 2;
  }
  auto cell_of = [&](const StartPos& p) {
    const int64_t cx = std::clamp<int64_t>(p.x / cell, 0, nx - 1);
    const int64_t cy = std::clamp<int64_t>((p.y + k.half_height) / cell, 0, ny - 1);
    return static_cast<size_t>(cx * ny + cy);
  };
  // A counting sort: grid_start[c] first holds the end of cell c, and the placement (in
  // descending order, so that each cell lists its members in ascending order) moves it to the
  // cell's start. Members are (list << 32) | index.
  const size_t cells = static_cast<size_t>(nx * ny);
  std::vector<uint32_t> grid_start(cells + 1, 0);
  for (const std::vector<StartPos>* v : q)
    for (const StartPos& p : *v) ++grid_start[cell_of(p)];
  for (size_t c = 1; c <= cells; ++c) grid_start[c] += grid_start[c - 1];
  std::vector<uint64_t> grid_idx(n);
  for (size_t l = q.size(); l-- > 0;)
    for (size_t i = q[l]->size(); i-- > 0;)
      grid_idx[--grid_start[cell_of((*q[l])[i])]] = uint64_t{l} << 32 | i;
  auto at = [&](uint64_t m) -> const StartPos& { return (*q[m >> 32])[m & 0xffffffffu]; };
  uint64_t pairs = 0;
  auto test = [&](const StartPos& a, const StartPos& b) {
    const int64_t dx = b.x - a.x, dy = int64_t{b.y} - a.y;
    if (dx * dx + dy * dy >= k.d2_contact) return;
    ++pairs;
    const std::pair<uint32_t, uint32_t> ab = a.id < b.id ? std::pair(a.id, b.id) : std::pair(b.id, a.id);
    first = std::min(first, ab);
  };
  for (int64_t cx = 0; cx < nx; ++cx)
    for (int64_t cy = 0; cy < ny; ++cy) {
      const size_t c = static_cast<size_t>(cx * ny + cy);
      for (uint32_t u = grid_start[c]; u < grid_start[c + 1]; ++u) {
        const StartPos& a = at(grid_idx[u]);
        for (uint32_t v = u + 1; v < grid_start[c + 1]; ++v) test(a, at(grid_idx[v]));
        // Half of the eight neighbours: (cx, cy + 1) and (cx + 1, cy - 1 .. cy + 1).
        const int64_t nb[4][2] = {{cx, cy + 1}, {cx + 1, cy - 1}, {cx + 1, cy}, {cx + 1, cy + 1}};
        for (const auto& [bx, by] : nb) {
          if (bx >= nx || by < 0 || by >= ny) continue;
          const size_t d = static_cast<size_t>(bx * ny + by);
          for (uint32_t v = grid_start[d]; v < grid_start[d + 1]; ++v) test(a, at(grid_idx[v]));
        }
      }
    }
  return pairs;
}

void ColumnEngine::end_step() {
  if (is_part())
    throw std::logic_error("ColumnEngine::end_step on one board's part: the step boundary is the engine set's");
  if (m_stats.touching == m_touching_at_start) check_missed_contacts();
  begin_boundary();
  merge_arrivals();
  decide_boundaries();
  take_halos();
  start_next_step();
  if (m_step_end_hook) m_step_end_hook();
}

void ColumnEngine::begin_boundary() {
  // A part keeps the boundaries of its columns and of its neighbours' edge columns.
  const size_t b0 = static_cast<size_t>(std::max(0, m_lo - 1)), b1 = std::min(m_bound.size(), static_cast<size_t>(m_hi) + 2);
  std::copy(m_bound_next.begin() + static_cast<std::ptrdiff_t>(b0), m_bound_next.begin() + static_cast<std::ptrdiff_t>(b1),
            m_bound.begin() + static_cast<std::ptrdiff_t>(b0));
  ++m_step;
  m_lost_before = m_stats.lost.size();
}

void ColumnEngine::take_movers(int k, int side, std::vector<Record>& out) {
  std::vector<Record>& in = side == 0 ? col(k).from_left : col(k).from_right;
  out.swap(in);
  in.clear();
}

void ColumnEngine::give_movers(int k, int side, const std::vector<Record>& in) {
  std::vector<Record>& to = side == 0 ? col(k).from_left : col(k).from_right;
  for (const Record& r : in) {
    if (r.id >= m_where.ids()) throw std::logic_error("ColumnEngine::give_movers: particle id beyond the assembly's");
    to.push_back(r);
  }
}

void ColumnEngine::merge_boundary() {
  if (!is_part()) throw std::logic_error("ColumnEngine::merge_boundary on the whole assembly: end_step() does it");
  merge_arrivals();
}

void ColumnEngine::finish_boundary(const std::vector<int>& populations) {
  if (populations.size() != static_cast<size_t>(columns()))
    throw std::logic_error("ColumnEngine::finish_boundary: " + std::to_string(populations.size()) +
                           " column counts for " + std::to_string(columns()) + " columns");
  decide_boundaries(&populations);
  start_next_step();
}

// The next step starts with the positions store() collected, less any mover just dropped.
void ColumnEngine::start_next_step() {
  m_next_pos.resize(m_next_n);
  m_start_pos.swap(m_next_pos);
  m_next_n = 0;
  if (m_stats.lost.size() != m_lost_before)
    m_start_pos.erase(std::remove_if(m_start_pos.begin(), m_start_pos.end(),
                                     [&](const StartPos& p) { return m_where.get(p.id).col < 0; }),
                      m_start_pos.end());
  m_touching_at_start = m_stats.touching;
}

void ColumnEngine::run_columns(int first, int last) {
  if (last <= first) return;
  load(first);
  if (first + 1 < last) load(first + 1);
  for (int k = first; k < last; ++k) {
    contact_check(k);
    force_update(k);
    if (k > first) {
      movement_update(k - 1);
      store(k - 1);
    }
    if (k + 2 < last) load(k + 2);
  }
  movement_update(last - 1);
  store(last - 1);
}

void ColumnEngine::run_step() {
  run_columns(0, columns());
  end_step();
}

namespace {

void io(Archive& ar, Record& r) {
  ar & r.id & r.type & r.x & r.y & r.theta & r.vx & r.vy & r.w & r.fx & r.fy & r.m;
  if (ar.is_loading()) r.live = 0;  // derived from the slots as they are read
  for (Slot& s : r.slots) {
    int32_t fn = s.fn;
    uint8_t st = static_cast<uint8_t>(s.state);
    ar & s.id & fn & st & s.fs;
    if (ar.is_loading()) {
      if (st > static_cast<uint8_t>(SlotState::current))
        throw ArchiveError("the checkpoint is corrupted (a contact slot state of " + std::to_string(st) + ")");
      s.fn = fn;
      s.state = static_cast<SlotState>(st);
      if (s.state != SlotState::empty) r.live = static_cast<uint16_t>(r.live | 1u << (&s - r.slots.data()));
    }
  }
  for (uint16_t& d : r.dist) ar & d;
  ar & r.touch;
}

void io(Archive& ar, LostParticle& l) { ar & l.id & l.step & l.column & l.reason; }

void io(Archive& ar, EngineStats& s) {
  ar & s.pair_checks & s.candidates & s.contacts_evaluated & s.touching & s.halo_pair_checks &
      s.wall_contacts & s.reboxed & s.boundary_moves & s.boundary_clamps & s.slot_overflows &
      s.slot_overflow_touching & s.ref_aliases & s.max_column_population & s.saturations.n &
      s.sram_bad_ids & s.sram_bad_refs;
  ar.sequence(s.lost, [](Archive& a, LostParticle& l) { io(a, l); });
  ar & s.domain_exits & s.position_clamps & s.missed_contact_steps;
  ar.sequence(s.left_domain, [](Archive& a, LostParticle& l) { io(a, l); });
  ar.sequence(s.missed_contacts,
              [](Archive& a, MissedContactStep& m) { a & m.step & m.pairs & m.id_a & m.id_b; });
  ar & s.slot_replacements & s.slot_replaced_touching;
  ar & s.sector_history_dropped & s.sector_history_orphaned;
}

}  // namespace

void ColumnEngine::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(columns()), "columns");
  ar.expect(static_cast<int64_t>(m_where.ids()), "particle ids");
  ar.expect(static_cast<int64_t>(m_self), "board of the engine (-1: the whole assembly)");
  ar.expect(static_cast<int64_t>(kMaxSlots), "contact slots per record");
  ar & m_step & m_bound & m_bound_next & m_arrived;
  if (m_resident != 0) throw std::logic_error("ColumnEngine::checkpoint: a column is loaded (not at a step boundary)");
  // Every column of the assembly, a column another board stores as an empty one.
  std::vector<std::vector<Record>> recs(static_cast<size_t>(columns()));
  for (int k = 0; k < columns(); ++k) {
    std::vector<Record>& v = recs[static_cast<size_t>(k)];
    if (!ar.is_loading() && stored(k)) {
      const Column& c = col(k);
      if (!c.from_left.empty() || !c.from_right.empty())
        throw std::logic_error("ColumnEngine::checkpoint: movers are waiting (not at a step boundary)");
      decode(k, v);
    }
    ar.sequence(v, [](Archive& a, Record& r) { io(a, r); });
    if (ar.is_loading() && !stored(k) && !v.empty())
      throw ArchiveError("the checkpoint is corrupted (records in column " + std::to_string(k) +
                         ", which this board does not hold)");
  }
  io(ar, m_stats);
  if (!ar.is_loading()) return;
  if (m_bound.size() != static_cast<size_t>(columns()) + 1 || m_bound_next.size() != m_bound.size() ||
      (!m_arrived.empty() && m_arrived.size() != static_cast<size_t>(columns())))
    throw ArchiveError("the checkpoint is corrupted (boundary or arrival lists of the wrong length)");
  m_where.clear_where();
  for (int k = 0; k < columns(); ++k) {
    for (const Record& r : recs[static_cast<size_t>(k)]) {
      if (r.id >= m_where.ids())
        throw ArchiveError("the checkpoint is corrupted (particle id " + std::to_string(r.id) + " out of range)");
      // What the engine never writes: a slot past fpga.slots, and the distance fields or touch
      // bits under fpga.slot_policy = first (the nearest and sector policies write them).
      for (int s = m_slots; s < kMaxSlots; ++s)
        if (!r.slots[static_cast<size_t>(s)].zero())
          throw ArchiveError("the checkpoint is corrupted (particle " + std::to_string(r.id) + ": contact slot " +
                             std::to_string(s) + " is past fpga.slots = " + std::to_string(m_slots) + ")");
      if (m_cfg.fpga.slot_policy == SlotPolicy::first && !r.no_distances())
        throw ArchiveError("the checkpoint is corrupted (particle " + std::to_string(r.id) +
                           ": slot distances under fpga.slot_policy = first)");
    }
    if (!stored(k)) continue;
    Column& c = col(k);
    c.p.swap(recs[static_cast<size_t>(k)]);
    c.resident = true;
    ++m_resident;
    c.n = static_cast<int>(c.p.size());
    reindex(k);
    m_kept[static_cast<size_t>(k)] = population(k);
    retire(k, false);
  }
  if (!is_part()) take_halos();  // a part's edge copies are delivered again (put_halo)
  save_step_start();  // the positions the next contact check starts from
}

void ColumnEngine::run(int64_t steps) {
  for (int64_t s = 0; s < steps; ++s) run_step();
}

std::vector<Record> ColumnEngine::records() const {
  // Sorted through pointers: a Record (64-byte aligned) is not passed by value.
  std::vector<std::vector<Record>> cols(m_cols.size());
  std::vector<const Record*> by_id;
  for (size_t k = 0; k < m_cols.size(); ++k) {
    const Column& c = m_cols[k];
    decode(m_c0 + static_cast<int>(k), cols[k]);
    for (const std::vector<Record>* v : {static_cast<const std::vector<Record>*>(&cols[k]), &c.from_left, &c.from_right})
      for (const Record& r : *v) by_id.push_back(&r);
  }
  std::sort(by_id.begin(), by_id.end(), [](const Record* a, const Record* b) { return a->id < b->id; });
  std::vector<Record> all;
  all.reserve(by_id.size());
  for (const Record* r : by_id) all.push_back(*r);
  return all;
}

Snapshot ColumnEngine::snapshot() const {
  std::vector<RecordGroup> groups;
  std::vector<std::vector<Record>> cols(m_cols.size());
  for (size_t k = 0; k < m_cols.size(); ++k) {
    decode(m_c0 + static_cast<int>(k), cols[k]);
    for (const std::vector<Record>* v : {static_cast<const std::vector<Record>*>(&cols[k]), &m_cols[k].from_left, &m_cols[k].from_right})
      groups.push_back({v, m_bound[static_cast<size_t>(m_c0) + k]});
  }
  return snapshot_of(m_k, m_phys, groups);
}

Snapshot snapshot_of(const Constants& k, const Physics& phys, const std::vector<RecordGroup>& groups) {
  struct Row { uint32_t id; double x, y, vx, vy, w; };
  std::vector<Row> rows;
  const double d = k.diameter_m, dt = k.dt;
  const double lp = k.fmt.pos.lsb(), lv = k.fmt.vel.lsb();
  for (const RecordGroup& g : groups)
    for (const Record& r : *g.records)
      rows.push_back({r.id, static_cast<double>(g.base + r.x) * lp * d,
                      static_cast<double>(r.y) * lp * d + phys.height / 2,
                      r.vx * lv * d / dt, r.vy * lv * d / dt, r.w * lv / dt});
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  Snapshot s;
  for (const Row& r : rows) {
    s.id.push_back(r.id);
    s.x.push_back(r.x);
    s.y.push_back(r.y);
    s.vx.push_back(r.vx);
    s.vy.push_back(r.vy);
    s.omega.push_back(r.w);
  }
  return s;
}

}  // namespace demvp::hw
