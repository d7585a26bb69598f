// fpga.slot_policy (section 4.3.2's six slots, docs/hardware-rules.md "Contact slots"): with
// every slot in use, `first` refuses a candidate; `nearest` lets it displace the pair with the
// largest bounding-box distance |dx| + |dy| if it is nearer. Without overflows both are the same.
#include <gtest/gtest.h>

#include "engine/column_engine.hpp"
#include "engine_test_config.hpp"
#include "resources/resources.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

// Disc 0 at the centre of a 20 m box and three discs at the given offsets (in diameters), ids 1..3
// in this order: a single column, so the contact check visits disc 0's candidates 1, 2, 3.
Assembly around(const double (&off)[3][2]) {
  const double d = 2 * Config{}.physics.radius;
  Assembly a;
  a.domain = {20, 20};
  a.particles.push_back({0, 10, 10, 0, 0, 0, false});
  for (uint32_t i = 0; i < 3; ++i)
    a.particles.push_back({i + 1, 10 + off[i][0] * d, 10 + off[i][1] * d, 0, 0, 0, false});
  return a;
}

Config two_slots(SlotPolicy p) {
  Config c = test::engine_config();
  c.fpga.slots = 2;
  c.fpga.slot_policy = p;
  return c;
}

struct Checked {
  std::vector<ColumnEngine::Insert> log;
  std::vector<Record> recs;  // after the contact check, before the force update
  EngineStats stats;
};

Checked contact_check_only(const Config& c, const Assembly& a) {
  ColumnEngine e(c, a);
  EXPECT_EQ(e.columns(), 1);
  Checked out;
  e.set_insert_log(&out.log);
  e.load(0);
  e.contact_check(0);
  out.recs = e.column(0);
  out.stats = e.stats();
  return out;
}

int outcome(const Checked& c, uint32_t to, uint32_t from) {
  for (const ColumnEngine::Insert& i : c.log)
    if (i.to == to && i.from == from) return i.outcome;
  ADD_FAILURE() << "no insert " << from << " -> " << to;
  return -100;
}

const Record& rec(const Checked& c, uint32_t id) {
  for (const Record& r : c.recs)
    if (r.id == id) return r;
  throw std::logic_error("no record");
}

}  // namespace

// Disc 0's candidates: 1 at the corner of its bounding box (|dx| + |dy| = 1.9 d, not touching),
// 2 touching at 0.9 d, then 3 touching at 0.5 d with both slots in use. No other disc overflows.
TEST(SlotPolicy, NearerCandidateDisplacesTheFarthest) {
  const double off[3][2] = {{0.95, 0.95}, {0.9, 0}, {-0.5, 0}};
  const Assembly a = around(off);
  const Checked f = contact_check_only(two_slots(SlotPolicy::first), a);
  EXPECT_EQ(outcome(f, 0, 1), 0);
  EXPECT_EQ(outcome(f, 0, 2), 1);
  EXPECT_EQ(outcome(f, 0, 3), ColumnEngine::kRefused);
  EXPECT_EQ(f.stats.slot_overflows, 1u);
  EXPECT_EQ(f.stats.slot_overflow_touching, 1u);
  EXPECT_EQ(f.stats.slot_replacements, 0u);
  EXPECT_EQ(rec(f, 0).slots[0].id, 1u);
  EXPECT_EQ(rec(f, 0).dist[0], 0u);  // `first` keeps no distances

  const Checked n = contact_check_only(two_slots(SlotPolicy::nearest), a);
  EXPECT_EQ(outcome(n, 0, 1), 0);
  EXPECT_EQ(outcome(n, 0, 2), 1);
  EXPECT_EQ(outcome(n, 0, 3), 0);  // took the slot of disc 1, the farthest
  EXPECT_EQ(n.stats.slot_overflows, 0u);
  EXPECT_EQ(n.stats.slot_replacements, 1u);
  EXPECT_EQ(n.stats.slot_replaced_touching, 0u);  // disc 1 was a false candidate
  const Record& r0 = rec(n, 0);
  EXPECT_EQ(r0.slots[0].id, 3u);
  EXPECT_EQ(r0.slots[0].state, SlotState::current);
  EXPECT_EQ(r0.slots[1].id, 2u);
  // Distance fields: |dx| + |dy| in pos raw (2R = 1024 at Q5.10): 0.5 d and 0.9 d.
  EXPECT_NEAR(r0.dist[0], 512, 2);
  EXPECT_NEAR(r0.dist[1], 922, 2);
  EXPECT_EQ(r0.touch, 3u);
  // Only disc 0's record changes: disc 1 still holds its slot for disc 0 (one side of the pair).
  EXPECT_EQ(rec(n, 1).slots[0].id, 0u);
  EXPECT_EQ(rec(n, 1).slots[0].state, SlotState::current);
}

// A candidate farther than every held pair is refused under `nearest` too.
TEST(SlotPolicy, FartherCandidateIsRefused) {
  const double off[3][2] = {{-0.5, 0}, {0.9, 0}, {-0.95, 0.95}};
  const Checked n = contact_check_only(two_slots(SlotPolicy::nearest), around(off));
  EXPECT_EQ(outcome(n, 0, 3), ColumnEngine::kRefused);
  EXPECT_EQ(n.stats.slot_overflows, 1u);
  EXPECT_EQ(n.stats.slot_overflow_touching, 0u);
  EXPECT_EQ(n.stats.slot_replacements, 0u);
  EXPECT_EQ(rec(n, 0).slots[0].id, 1u);
  EXPECT_EQ(rec(n, 0).slots[1].id, 2u);
}

// A displaced true contact is counted as such (the force update then evaluates it from the other
// disc only).
TEST(SlotPolicy, DisplacedTrueContactCounted) {
  const double off[3][2] = {{0.9, 0.3}, {-0.9, 0}, {0, 0.5}};  // 1: L1 1.2 d, touching at 0.95 d
  const Checked n = contact_check_only(two_slots(SlotPolicy::nearest), around(off));
  EXPECT_EQ(outcome(n, 0, 3), 0);
  EXPECT_EQ(n.stats.slot_replacements, 1u);
  EXPECT_EQ(n.stats.slot_replaced_touching, 1u);
}

// Without an overflow the policy changes nothing: the same records, contacts and statistics,
// step by step (ten slots, a jittered lattice of 64 discs: at most eight candidates each).
TEST(SlotPolicy, NearestWithoutOverflowIsFirst) {
  Assembly a;
  a.domain = {20, 20};
  uint32_t id = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const double jit = 0.02 * ((i * 7 + j * 3) % 5);
      a.particles.push_back({id++, 5.6 + 1.1 * i + jit, 5.6 + 1.1 * j - jit, (i % 3 - 1) * 0.7, (j % 3 - 1) * 0.7,
                             0, false});
    }
  Config cf = test::engine_config();
  cf.fpga.slots = 10;
  cf.fpga.slot_policy = SlotPolicy::first;
  Config cn = cf;
  cn.fpga.slot_policy = SlotPolicy::nearest;
  ColumnEngine f(cf, a), n(cn, a);
  for (int s = 0; s < 200; ++s) {
    f.run_step();
    n.run_step();
    const std::vector<Record> rf = f.records(), rn = n.records();
    ASSERT_EQ(rf.size(), rn.size());
    for (size_t i = 0; i < rf.size(); ++i) {
      const Record &p = rf[i], &q = rn[i];
      ASSERT_TRUE(p.id == q.id && p.x == q.x && p.y == q.y && p.theta == q.theta && p.vx == q.vx &&
                  p.vy == q.vy && p.w == q.w && p.fx == q.fx && p.fy == q.fy && p.m == q.m && p.live == q.live)
          << "step " << s << ", particle " << p.id;
      for (size_t k = 0; k < p.slots.size(); ++k)
        ASSERT_TRUE(p.slots[k].id == q.slots[k].id && p.slots[k].state == q.slots[k].state &&
                    p.slots[k].fn == q.slots[k].fn && p.slots[k].fs == q.slots[k].fs)
            << "step " << s << ", particle " << p.id << ", slot " << k;
    }
  }
  EXPECT_GT(f.stats().touching, 1000u);
  EXPECT_EQ(f.stats().slot_overflows, 0u);
  EXPECT_EQ(n.stats().slot_overflows, 0u);
  EXPECT_EQ(n.stats().slot_replacements, 0u);
  EXPECT_EQ(f.stats().candidates, n.stats().candidates);
  EXPECT_EQ(f.stats().contacts_evaluated, n.stats().contacts_evaluated);
}

// The resource model: seven or more slots take a third block-RAM entry per particle, and so do
// six slots with the nearest policy's 11-bit distance fields; the policy costs each contact check
// unit its comparators and multiplexers.
TEST(SlotPolicy, ResourceModelChargesSlotsAndPolicy) {
  namespace r = demvp::resources;
  r::Design d;
  EXPECT_EQ(r::entries_per_particle(d), 2);
  const r::Estimate e6 = r::estimate(d);
  EXPECT_EQ(e6.brams_columns, 96);
  for (int n = 7; n <= 10; ++n) {
    d.fpga.slots = n;
    EXPECT_EQ(r::entries_per_particle(d), 3) << n;
    EXPECT_EQ(r::estimate(d).brams_columns, 144) << n;  // 6 column slots x 24 block RAMs
    EXPECT_EQ(r::estimate(d).slices, e6.slices) << n;   // `first`: no logic per slot
  }
  d.fpga.slots = 6;
  d.fpga.slot_policy = SlotPolicy::nearest;
  EXPECT_EQ(r::distance_bits(d), 11);
  EXPECT_EQ(r::entries_per_particle(d), 3);  // 480 + 6 x 11 > 512 bits
  const r::Estimate n6 = r::estimate(d);
  // 2 x 16 + 11 + 6 x 11 + 5 x 11 = 164 LUTs per unit, 4 units: 328 slices.
  EXPECT_EQ(n6.slices_ccus - e6.slices_ccus, 328);
  d.fpga.slots = 10;
  EXPECT_EQ(r::entries_per_particle(d), 4);  // 672 + 110 > 768 bits
  EXPECT_FALSE(r::estimate(d).fits);         // 6 x 32 + 4 block RAMs > 160
  d.fpga.slots = 8;
  EXPECT_TRUE(r::estimate(d).fits);
}

// The keys: fpga.slots 1 .. 10, fpga.slot_policy first | nearest | sector (default sector, six
// slots, the paper record); first and nearest with the full record.
TEST(SlotPolicy, ConfigKeys) {
  Config c;
  EXPECT_EQ(c.fpga.slot_policy, SlotPolicy::sector);
  apply_override(c, "fpga.record_layout=full");
  apply_override(c, "fpga.slot_policy=nearest");
  apply_override(c, "fpga.slots=10");
  validate(c);
  EXPECT_EQ(c.fpga.slot_policy, SlotPolicy::nearest);
  EXPECT_EQ(c.fpga.slots, 10);
  auto bad = [](const char* kv) {
    Config d;
    apply_override(d, kv);
    validate(d);
  };
  EXPECT_THROW(bad("fpga.slots=11"), ConfigError);
  EXPECT_THROW(bad("fpga.slots=0"), ConfigError);
  EXPECT_THROW(bad("fpga.slot_policy=farthest"), ConfigError);
}

// A checkpoint keeps the distance fields: a restored engine under `nearest` continues exactly
// (a dense lattice with three slots, so that candidates are displaced before and after the cut).
TEST(SlotPolicy, CheckpointKeepsDistances) {
  Assembly a;
  a.domain = {20, 20};
  uint32_t id = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      a.particles.push_back({id++, 5 + 0.97 * i, 5 + 0.97 * j, (i % 3 - 1) * 0.5, (j % 3 - 1) * 0.5, 0, false});
  Config c = test::engine_config();
  c.fpga.slots = 3;
  c.fpga.slot_policy = SlotPolicy::nearest;
  ColumnEngine whole(c, a), first_half(c, a);
  whole.run(40);
  first_half.run(20);
  Archive out = Archive::saving();
  first_half.checkpoint(out);
  ColumnEngine second_half(c, a);
  Archive in = Archive::loading(out.data());
  second_half.checkpoint(in);
  second_half.run(20);
  EXPECT_GT(first_half.stats().slot_replacements, 0u);
  EXPECT_GT(whole.stats().slot_replacements, first_half.stats().slot_replacements);
  EXPECT_EQ(whole.stats().slot_replacements, second_half.stats().slot_replacements);
  EXPECT_EQ(whole.stats().slot_replaced_touching, second_half.stats().slot_replaced_touching);
  const std::vector<Record> rw = whole.records(), rs = second_half.records();
  ASSERT_EQ(rw.size(), rs.size());
  for (size_t i = 0; i < rw.size(); ++i) {
    EXPECT_TRUE(rw[i].x == rs[i].x && rw[i].y == rs[i].y && rw[i].vx == rs[i].vx && rw[i].vy == rs[i].vy &&
                rw[i].dist == rs[i].dist && rw[i].touch == rs[i].touch)
        << "particle " << rw[i].id;
    for (size_t k = 0; k < rw[i].slots.size(); ++k)
      EXPECT_TRUE(rw[i].slots[k].id == rs[i].slots[k].id && rw[i].slots[k].fs == rs[i].slots[k].fs);
  }
}
