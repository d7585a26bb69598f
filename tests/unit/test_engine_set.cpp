// engine/engine_set.hpp: one engine per board, sharing no state. Each board's engine holds only
// its own columns' particles; a neighbour's edge column is a copy handed over at the step
// boundary, a particle crossing a board boundary leaves one engine and joins the other; the
// physics is the whole engine's, bit for bit. Also IdIndex, the id index of both kinds.
#include <gtest/gtest.h>

#include <random>

#include "engine/engine_set.hpp"
#include "engine_test_config.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

Assembly cloud(int n, double width, double height, uint64_t seed, double speed) {
  Assembly a;
  a.domain = {width, height};
  std::mt19937_64 rng(seed);
  auto u = [&] { return (rng() >> 11) * 0x1.0p-53; };
  // A jittered lattice, ids shuffled so that a board's ids are spread over the whole range.
  std::vector<uint32_t> ids(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) ids[static_cast<size_t>(i)] = static_cast<uint32_t>(i);
  std::shuffle(ids.begin(), ids.end(), rng);
  const int nx = static_cast<int>(width / 1.15) - 2;
  for (int i = 0; i < n; ++i) {
    ParticleInit p{};
    p.id = ids[static_cast<size_t>(i)];
    p.x = 1.5 + (i % nx) * 1.15 + 0.05 * u();
    p.y = 1.5 + (i / nx) * 1.15 + 0.05 * u();
    p.vx = speed * (2 * u() - 1);
    p.vy = speed * (2 * u() - 1);
    a.particles.push_back(p);
  }
  return a;
}

bool same_records(const std::vector<Record>& a, const std::vector<Record>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const Record &p = a[i], &q = b[i];
    if (p.id != q.id || p.x != q.x || p.y != q.y || p.vx != q.vx || p.vy != q.vy || p.w != q.w ||
        p.theta != q.theta || p.fx != q.fx || p.fy != q.fy || p.m != q.m || p.live != q.live)
      return false;
    for (size_t s = 0; s < p.slots.size(); ++s)
      if (p.slots[s].id != q.slots[s].id || p.slots[s].state != q.slots[s].state ||
          p.slots[s].fn != q.slots[s].fn || p.slots[s].fs != q.slots[s].fs)
        return false;
  }
  return true;
}

}  // namespace

// 2, 3 and 4 boards over 200 steps, with both kinds of id index: the set's records, boundaries and counts equal the whole
// engine's after every 20 steps; every board's engine holds only particles of its own columns;
// particles cross board boundaries.
TEST(EngineSet, PerBoardEnginesEqualTheWholeEngine) {
  Config c = test::engine_config();
  c.fpga.col_target = 15;
  c.physics.local_damping = 0.02;
  const Assembly a = cloud(400, 40, 30, 5, 3.0);
  for (const auto& [boards, index] : {std::pair{2, EngineSet::Index::table}, std::pair{3, EngineSet::Index::flat},
                                      std::pair{4, EngineSet::Index::table}, std::pair{4, EngineSet::Index::automatic}}) {
    ColumnEngine whole(c, a), parted(c, a);  // parted: one engine told the partition
    EngineSet set(c, a, boards, index);
    ASSERT_EQ(set.boards(), boards);
    parted.set_partition(std::vector<int>(set.first().begin(), set.first().end() - 1));
    ASSERT_EQ(set.columns(), whole.columns());
    uint64_t crossed = 0;
    std::vector<int> board_of_id(a.particles.size(), -1);
    for (int s = 1; s <= 200; ++s) {
      whole.run_step();
      parted.run_step();
      set.run_step();
      for (int b = 0; b < boards; ++b)
        for (int k = 0; k < set.columns(); ++k) {
          const bool own = set.owner(k) == b;
          if (!own) {
            ASSERT_TRUE(set.part(b).column(k).empty()) << "board " << b << " holds column " << k;
          }
          for (const Record& r : set.part(b).column(k)) {
            int& was = board_of_id[r.id];
            crossed += was >= 0 && was != b;
            was = b;
          }
        }
      if (s % 20) continue;
      ASSERT_TRUE(same_records(whole.records(), set.records())) << boards << " boards, step " << s;
      for (int k = 0; k <= whole.columns(); ++k) ASSERT_EQ(whole.boundary(k), set.boundary(k)) << k;
    }
    EXPECT_GT(crossed, 0u) << boards << " boards: no particle crossed a board boundary";
    EXPECT_GT(set.stats().halo_pair_checks, 0u);
    EXPECT_EQ(whole.particles(), set.particles());
    ASSERT_TRUE(same_records(parted.records(), set.records()));
    const EngineStats &p = parted.stats(), &q = set.stats();
    EXPECT_EQ(p.pair_checks, q.pair_checks);
    EXPECT_EQ(p.halo_pair_checks, q.halo_pair_checks);
    EXPECT_EQ(p.candidates, q.candidates);
    EXPECT_EQ(p.contacts_evaluated, q.contacts_evaluated);
    EXPECT_EQ(p.touching, q.touching);
    EXPECT_EQ(p.reboxed, q.reboxed);
    EXPECT_EQ(p.boundary_moves, q.boundary_moves);
    EXPECT_EQ(p.boundary_clamps, q.boundary_clamps);
    EXPECT_EQ(p.max_column_population, q.max_column_population);
    EXPECT_EQ(p.slot_overflows, q.slot_overflows);
    EXPECT_TRUE(whole.snapshot().id == set.snapshot().id);
    EXPECT_TRUE(whole.snapshot().x == set.snapshot().x);
  }
}

// A board's engine does not see another board's particles: with the copy of the edge columns
// off, the physics across the board boundary changes (the test above is not passing because
// the parts read each other's state).
TEST(EngineSet, WithoutTheEdgeCopiesThePhysicsDiffers) {
  Config c = test::engine_config();
  c.fpga.col_target = 15;
  const Assembly a = cloud(400, 40, 30, 5, 3.0);
  ColumnEngine whole(c, a);
  EngineSet set(c, a, 2, EngineSet::Index::table);
  set.set_copy_halos(false);
  for (int s = 0; s < 50; ++s) {
    whole.run_step();
    set.run_step();
  }
  EXPECT_FALSE(same_records(whole.records(), set.records()));
}

// A step without touching contacts over overlapping discs on two boards is found by the check
// over every board's positions: discs 0 and 2 overlap in columns 0 and 2 with a column narrower
// than a diameter between them (the contact check only pairs neighbouring columns), each column
// on its own board, so neither board holds both.
TEST(EngineSet, MissedContactCheckSpansBoards) {
  Config c = test::engine_config();
  c.fpga.col_target = 1;
  c.fpga.col_min_width = 0.1;  // refused by the configuration; given to the engine directly
  Assembly a;
  a.domain = {10.0, 20.0};
  a.particles = {ParticleInit{0, 4.0, 10.0, 0, 0, 0, false}, ParticleInit{1, 4.3, 16.0, 0, 0, 0, false},
                 ParticleInit{2, 4.6, 10.0, 0, 0, 0, false}};
  EngineSet set(c, a, 3);
  ASSERT_EQ(set.columns(), 3);
  for (int b = 0; b < 3; ++b) ASSERT_EQ(set.part(b).particles(), 1) << b;
  set.run_step();
  set.run_step();
  const EngineStats& s = set.stats();
  EXPECT_EQ(s.touching, 0u);
  EXPECT_EQ(s.missed_contact_steps, 2u);
  ASSERT_EQ(s.missed_contacts.size(), 2u);
  EXPECT_EQ(s.missed_contacts[1].step, 2);
  EXPECT_EQ(s.missed_contacts[0].id_a, 0u);
  EXPECT_EQ(s.missed_contacts[0].id_b, 2u);
  for (int b = 0; b < 3; ++b) EXPECT_EQ(set.part(b).stats().missed_contact_steps, 0u);
}

TEST(IdIndex, TableAndArrayAgree) {
  IdIndex dense, table;
  const size_t ids = 100000;
  dense.reset(ids, true, 10);
  table.reset(ids, false, 10);  // grows from 64 entries
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20000; ++i) {
    const uint32_t id = static_cast<uint32_t>(rng() % ids);
    const IdIndex::Where w{static_cast<int32_t>(rng() % 50), static_cast<int32_t>(rng() % 200)};
    dense.at(id) = w;
    table.at(id) = w;
  }
  for (uint32_t id = 0; id < ids; ++id) {
    ASSERT_EQ(dense.get(id).col, table.get(id).col) << id;
    ASSERT_EQ(dense.get(id).idx, table.get(id).idx) << id;
  }
  table.clear_where();
  EXPECT_EQ(table.get(7).col, -1);
}
