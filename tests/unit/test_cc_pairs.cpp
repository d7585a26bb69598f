// fpga.cc_pairs (section 4.3.2, docs/hardware-rules.md): the ordered contact check (every
// particle of a column against every particle of the column, then the boundary strip with the
// next column) writes each particle's slots with the same neighbours in the same order as the
// engine's binned enumeration. Checked against a literal enumeration of the ordered pairs, step
// by step, on a dense assembly whose slots overflow; and the charged pair count is M^2 per column.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <vector>

#include "config/config.hpp"
#include "engine/column_engine.hpp"
#include "scenario/scenario.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

using Lists = std::map<uint32_t, std::vector<uint32_t>>;  // receiving id -> neighbours, in order

bool in_box(int64_t dx, int64_t dy, int64_t d) { return std::llabs(dx) < d && std::llabs(dy) < d; }

// What the ordered hardware's contact check of column k writes (the literal double loop): for
// each particle i of the column in index order, every particle j != i of the column whose
// bounding box overlaps; then for each particle of the column within 2R of its right boundary,
// every particle of column k+1 within 2R of it, written into both.
void ordered_check(const ColumnEngine& e, int k, int64_t diameter, Lists& out) {
  const std::vector<Record>& p = e.column(k);
  const int64_t base = e.boundary(k);
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < p.size(); ++j)
      if (j != i && in_box(int64_t{p[j].x} - p[i].x, int64_t{p[j].y} - p[i].y, diameter))
        out[p[i].id].push_back(p[j].id);
  if (k + 1 >= e.columns()) return;
  const std::vector<Record>& q = e.column(k + 1);
  const int64_t edge = e.boundary(k + 1);
  for (size_t i = 0; i < p.size(); ++i) {
    if (base + p[i].x < edge - diameter) continue;
    for (size_t j = 0; j < q.size(); ++j) {
      if (q[j].x >= diameter) continue;
      if (in_box(edge + q[j].x - (base + p[i].x), int64_t{q[j].y} - p[i].y, diameter)) {
        out[p[i].id].push_back(q[j].id);
        out[q[j].id].push_back(p[i].id);
      }
    }
  }
}

Lists group(const std::vector<ColumnEngine::Insert>& log) {
  Lists l;
  for (const ColumnEngine::Insert& i : log) l[i.to].push_back(i.from);
  return l;
}

// tests/configs/dense.ini with four slots per particle, so that candidates are refused.
Config dense(CcPairs pairs) {
  Config c = load_config_file(DEMVP_SOURCE_DIR "/tests/configs/dense.ini");
  c.fpga.cc_pairs = pairs;
  c.fpga.slots = 4;  // four first-free slots, with the full record: slots overflow
  c.fpga.slot_policy = SlotPolicy::first;
  c.fpga.record_layout = RecordLayout::full;
  validate(c);
  return c;
}

}  // namespace

TEST(CcPairs, EngineWritesTheOrderedEnumerationsLists) {
  const Config c = dense(CcPairs::ordered);
  const Assembly a = generate(c);
  ColumnEngine e(c, a);
  std::vector<ColumnEngine::Insert> log;
  e.set_insert_log(&log);
  const int64_t D = e.constants().diameter;
  uint64_t refused = 0, compared = 0;
  for (int s = 0; s < 25; ++s) {
    log.clear();
    Lists want;
    // run_step()'s order, with the literal enumeration taken just before each check.
    const int C = e.columns();
    e.load(0);
    if (C > 1) e.load(1);
    for (int k = 0; k < C; ++k) {
      ordered_check(e, k, D, want);
      const uint64_t M = static_cast<uint64_t>(e.population(k));
      const CcWork w = e.contact_check(k);
      ASSERT_EQ(w.pairs_within, M * M) << "column " << k;
      e.force_update(k);
      if (k >= 1) {
        e.movement_update(k - 1);
        e.store(k - 1);
      }
      if (k + 2 < C) e.load(k + 2);
    }
    e.movement_update(C - 1);
    e.store(C - 1);
    e.end_step();
    const Lists got = group(log);
    ASSERT_EQ(got.size(), want.size()) << "step " << s;
    for (const auto& [id, seq] : want) {
      auto it = got.find(id);
      ASSERT_NE(it, got.end()) << "step " << s << ": particle " << id << " received nothing";
      ASSERT_EQ(it->second, seq) << "step " << s << ": particle " << id << "'s candidate sequence";
      compared += seq.size();
    }
    for (const ColumnEngine::Insert& i : log) refused += i.outcome == ColumnEngine::kRefused;
  }
  EXPECT_GT(compared, 10000u);
  // The comparison covers candidates refused for want of a free slot.
  EXPECT_GT(refused, 0u);
  EXPECT_EQ(refused, e.stats().slot_overflows);
}

// Several boards see their neighbours' edge columns as copies; each particle still receives the
// same sequence, with the same outcomes, as on one board.
TEST(CcPairs, PartitionKeepsEachParticlesSequence) {
  const Config c = dense(CcPairs::ordered);
  const Assembly a = generate(c);
  ColumnEngine one(c, a), three(c, a);
  const int C = one.columns();
  three.set_partition({0, C / 3, 2 * C / 3});
  std::vector<ColumnEngine::Insert> l1, l3;
  one.set_insert_log(&l1);
  three.set_insert_log(&l3);
  for (int s = 0; s < 10; ++s) {
    l1.clear();
    l3.clear();
    one.run_step();
    three.run_step();
    std::map<uint32_t, std::vector<std::pair<uint32_t, int>>> g1, g3;
    for (const auto& i : l1) g1[i.to].emplace_back(i.from, i.outcome);
    for (const auto& i : l3) g3[i.to].emplace_back(i.from, i.outcome);
    ASSERT_EQ(g1, g3) << "step " << s;
  }
}

// Both settings: bit-identical state and statistics, only the pair count differs.
TEST(CcPairs, OrderedAndUnorderedDifferOnlyInPairs) {
  const Config co = dense(CcPairs::ordered), cu = dense(CcPairs::unordered);
  const Assembly a = generate(co);
  ColumnEngine o(co, a), u(cu, a);
  uint64_t po = 0, pu = 0, inserts_o = 0, inserts_u = 0;
  for (int s = 0; s < 30; ++s) {
    for (ColumnEngine* e : {&o, &u}) {
      const int C = e->columns();
      uint64_t& pairs = e == &o ? po : pu;
      uint64_t& ins = e == &o ? inserts_o : inserts_u;
      e->load(0);
      if (C > 1) e->load(1);
      for (int k = 0; k < C; ++k) {
        const uint64_t M = static_cast<uint64_t>(e->population(k));
        const CcWork w = e->contact_check(k);
        EXPECT_EQ(w.pairs_within, e == &o ? M * M : M * (M - (M > 0 ? 1 : 0)) / 2);
        pairs += w.pairs();
        ins += w.inserts;
        e->force_update(k);
        if (k >= 1) {
          e->movement_update(k - 1);
          e->store(k - 1);
        }
        if (k + 2 < C) e->load(k + 2);
      }
      e->movement_update(C - 1);
      e->store(C - 1);
      e->end_step();
    }
  }
  const Snapshot so = o.snapshot(), su = u.snapshot();
  EXPECT_EQ(so.id, su.id);
  EXPECT_EQ(so.x, su.x);
  EXPECT_EQ(so.y, su.y);
  EXPECT_EQ(so.vx, su.vx);
  EXPECT_EQ(so.vy, su.vy);
  EXPECT_EQ(so.omega, su.omega);
  EXPECT_GT(o.stats().slot_overflows, 0u);
  EXPECT_EQ(o.stats().slot_overflows, u.stats().slot_overflows);
  EXPECT_EQ(o.stats().slot_overflow_touching, u.stats().slot_overflow_touching);
  EXPECT_EQ(o.stats().candidates, u.stats().candidates);
  EXPECT_EQ(o.stats().touching, u.stats().touching);
  EXPECT_EQ(inserts_o, inserts_u);  // the write back's work is the same
  EXPECT_GT(po, pu);
  EXPECT_GT(o.stats().pair_checks, u.stats().pair_checks);
}
