// The untimed functional engine: hardware structure rules and the orderings the platform's
// control unit relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/column_engine.hpp"
#include "scenario/scenario.hpp"
#include "engine_test_config.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

Config base_config() { return test::engine_config(); }

// A jittered lattice cluster in the middle of a box, random velocities.
Assembly cluster(int nx, int ny, double width, double height, uint64_t seed, double speed) {
  Assembly a;
  a.domain = {width, height};
  std::mt19937_64 rng(seed);
  auto u = [&] { return (rng() >> 11) * 0x1.0p-53; };
  uint32_t id = 0;
  const double x0 = width / 2 - nx * 0.55, y0 = height / 2 - ny * 0.55;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      ParticleInit p{};
      p.id = id++;
      p.x = x0 + i * 1.1 + 0.05 * u();
      p.y = y0 + j * 1.1 + 0.05 * u();
      const double ang = 2 * M_PI * u();
      p.vx = speed * std::cos(ang);
      p.vy = speed * std::sin(ang);
      a.particles.push_back(p);
    }
  return a;
}

// One step of several boards, each running its own columns in its own order, the last board
// first (first: every board's first column, then the column count).
void step_boards_last_first(ColumnEngine& e, const std::vector<int>& first) {
  e.set_loaded_limit(0);  // a board's columns all loaded at once
  for (size_t b = first.size() - 1; b-- > 0;) {
    const int lo = first[b], hi = first[b + 1];
    for (int k = lo; k < hi; ++k) e.load(k);
    for (int k = lo; k < hi; ++k) e.contact_check(k);
    for (int k = lo; k < hi; ++k) e.force_update(k);
    for (int k = lo; k < hi; ++k) e.movement_update(k);
    for (int k = hi; k-- > lo;) e.store(k);
  }
  e.end_step();
}

bool same(const Snapshot& a, const Snapshot& b) {
  return a.id == b.id && a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy &&
         a.omega == b.omega;
}

}  // namespace

TEST(Engine, TwoDiscsHeadOnBounce) {
  Config c = base_config();
  Assembly a;
  a.domain = {40, 10};
  a.particles.push_back({0, 19.0, 5.0, 1.0, 0, 0, false});
  a.particles.push_back({1, 21.0, 5.0, -1.0, 0, 0, false});
  ColumnEngine e(c, a);
  const double t_contact = M_PI / std::sqrt(2 * c.physics.kn / c.physics.mass);
  e.run(static_cast<int64_t>((1.0 + 2 * t_contact) / e.physics().dt) + 50);
  const Snapshot s = e.snapshot();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_LT(s.vx[0], -0.9);  // bounced back, nearly elastic
  EXPECT_GT(s.vx[1], 0.9);
  EXPECT_DOUBLE_EQ(s.vx[0], -s.vx[1]);  // symmetric arithmetic: exactly opposite
  EXPECT_GT(e.stats().touching, 0u);
}

TEST(Engine, MomentumExactWithoutWallsAndDamping) {
  Config c = base_config();
  c.fpga.col_target = 20;
  Assembly a = cluster(12, 12, 60, 40, 7, 1.0);
  ColumnEngine e(c, a);
  auto momentum = [&] {
    int64_t px = 0, py = 0;
    for (const Record& r : e.records()) { px += r.vx; py += r.vy; }
    return std::pair<int64_t, int64_t>{px, py};
  };
  const auto p0 = momentum();
  e.run(400);
  EXPECT_GT(e.stats().touching, 100u);
  EXPECT_GT(e.stats().reboxed, 0u);
  EXPECT_EQ(e.stats().wall_contacts, 0u);
  EXPECT_EQ(momentum(), p0);
}

TEST(Engine, DeterministicBitIdentical) {
  Config c = base_config();
  c.physics.local_damping = 0.1;
  c.fpga.col_target = 20;
  Assembly a = cluster(10, 10, 30, 30, 3, 2.0);
  ColumnEngine e1(c, a), e2(c, a);
  e1.run(300);
  e2.run(300);
  EXPECT_TRUE(same(e1.snapshot(), e2.snapshot()));
}

// The platform's control unit may interleave units in any order that keeps the documented
// dependencies; the physics must not change. "All loads, all contact checks, all force updates
// (backwards), all movement updates, all stores (backwards)" is such an order and differs
// maximally from run_step's.
TEST(Engine, ScheduleIndependent) {
  Config c = base_config();
  c.fpga.col_target = 15;
  c.physics.local_damping = 0.05;
  Assembly a = cluster(14, 10, 40, 30, 11, 2.0);
  ColumnEngine e1(c, a), e2(c, a);
  e2.set_loaded_limit(0);  // every column loaded at once
  for (int s = 0; s < 200; ++s) {
    e1.run_step();
    const int C = e2.columns();
    for (int k = 0; k < C; ++k) e2.load(k);
    for (int k = 0; k < C; ++k) e2.contact_check(k);
    for (int k = C; k-- > 0;) e2.force_update(k);
    for (int k = 0; k < C; ++k) e2.movement_update(k);
    for (int k = C; k-- > 0;) e2.store(k);
    e2.end_step();
  }
  EXPECT_GT(e1.stats().reboxed, 0u);
  EXPECT_TRUE(same(e1.snapshot(), e2.snapshot()));
  EXPECT_EQ(e1.stats().boundary_moves, e2.stats().boundary_moves);
}

TEST(Engine, OverflowDropsAndNamesParticles) {
  Config c = base_config();
  c.fpga.bram_capacity = 16;
  c.fpga.col_high = 15;
  c.fpga.col_low = 2;
  c.fpga.col_target = 10;
  c.fpga.col_min_width = 2.0;
  // 60 particles in a 2.2-diameter wide strip: a single column of capacity 16.
  Assembly a;
  a.domain = {2.2, 40};
  for (uint32_t i = 0; i < 60; ++i)
    a.particles.push_back({i, 0.6 + 1.0 * (i % 2), 0.6 + 0.65 * (i / 2), 0, 0, 0, false});
  ColumnEngine e(c, a);
  ASSERT_EQ(e.columns(), 1);
  EXPECT_EQ(e.particles(), 16);
  ASSERT_EQ(e.stats().lost.size(), 44u);
  EXPECT_EQ(e.stats().lost.front().id, 16u);
  EXPECT_EQ(e.stats().lost.front().reason, "column overflow at load");
  c.fpga.overflow = OverflowPolicy::abort;
  EXPECT_THROW(ColumnEngine(c, a), std::runtime_error);
}

// fpga.slot_policy = sector: two true contacts in one direction sector (at 0 and 25 degrees,
// both 0.9 d away): the nearer by |dx| + |dy| keeps the slot, the other is refused and counted as a
// true contact refused, and the pair's other record (sector 3 and 4 of the neighbours) keeps it.
TEST(Engine, SectorCollisionCounted) {
  Config c = base_config();
  ASSERT_EQ(c.fpga.slot_policy, SlotPolicy::sector);
  Assembly a;
  a.domain = {20, 20};
  const double k = 3.14159265358979323846 / 180;
  a.particles.push_back({0, 10, 10, 0, 0, 0, false});
  a.particles.push_back({1, 10.9, 10, 0, 0, 0, false});
  a.particles.push_back({2, 10 + 0.9 * std::cos(25 * k), 10 + 0.9 * std::sin(25 * k), 0, 0, 0, false});
  ColumnEngine e(c, a);
  std::vector<ColumnEngine::Insert> log;
  e.set_insert_log(&log);
  e.run_step();
  EXPECT_EQ(e.stats().slot_overflows, 1u);
  EXPECT_EQ(e.stats().slot_overflow_touching, 1u);
  int refused = 0;
  for (const ColumnEngine::Insert& in : log)
    if (in.outcome == ColumnEngine::kRefused) {
      ++refused;
      EXPECT_EQ(in.to, 0u);
    }
  EXPECT_EQ(refused, 1);
}

TEST(Engine, SlotOverflowCounted) {
  Config c = base_config();
  c.fpga.slots = 6;
  c.fpga.slot_policy = SlotPolicy::first;
  // A disc with 8 neighbours inside its bounding box (square arrangement, overlapping).
  Assembly a;
  a.domain = {20, 20};
  uint32_t id = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) a.particles.push_back({id++, 10 + 0.9 * i, 10 + 0.9 * j, 0, 0, 0, false});
  ColumnEngine e(c, a);
  e.run_step();
  EXPECT_GT(e.stats().slot_overflows, 0u);
  EXPECT_GT(e.stats().slot_overflow_touching, 0u);
}

TEST(Engine, AdaptiveBoundariesMoveByRadius) {
  Config c = base_config();
  c.fpga.col_target = 30;  // 200 particles: six columns of 30 and a last one of 20 < col_low
  c.fpga.col_high = 35;
  c.fpga.col_low = 25;
  c.fpga.bram_capacity = 128;
  Assembly a = cluster(20, 10, 30, 20, 5, 0.5);
  ColumnEngine e(c, a);
  std::vector<int64_t> b0;
  for (int k = 0; k <= e.columns(); ++k) b0.push_back(e.boundary(k));
  e.run(50);
  EXPECT_GT(e.stats().boundary_moves, 0u);
  const int64_t R = e.constants().radius;
  for (int k = 0; k <= e.columns(); ++k) EXPECT_EQ((e.boundary(k) - b0[static_cast<size_t>(k)]) % R, 0);
  for (int k = 0; k < e.columns(); ++k)
    EXPECT_GE(e.boundary(k + 1) - e.boundary(k), static_cast<int64_t>(2 * e.constants().diameter));
  EXPECT_EQ(e.particles(), 200);
}

// Several boards (section 6): each board runs its own columns in its own order, seeing its
// neighbours' edge columns as they were at the start of the step; the physics is the same for
// every partition, bit for bit (boards run here one after the other, last board first).
TEST(Engine, PartitionIndependent) {
  Config c = base_config();
  c.fpga.col_target = 15;
  c.physics.local_damping = 0.05;
  Assembly a = cluster(20, 10, 50, 30, 13, 2.0);
  ColumnEngine one(c, a);
  const int C = one.columns();
  ASSERT_GE(C, 8);
  for (int boards : {2, 3, 4}) {
    ColumnEngine e(c, a);
    std::vector<int> first;
    for (int b = 0; b < boards; ++b) first.push_back(b * C / boards);
    first[1] = 1;  // a one-column board as well
    e.set_partition(first);
    first.push_back(C);
    ColumnEngine ref(c, a);
    for (int s = 0; s < 150; ++s) {
      ref.run_step();
      step_boards_last_first(e, first);
    }
    EXPECT_GT(ref.stats().reboxed, 0u);
    EXPECT_GT(e.stats().halo_pair_checks, 0u);
    EXPECT_TRUE(same(ref.snapshot(), e.snapshot())) << boards << " boards";
    EXPECT_EQ(ref.stats().pair_checks, e.stats().pair_checks);
    EXPECT_EQ(ref.stats().candidates, e.stats().candidates);
    EXPECT_EQ(ref.stats().slot_overflows, e.stats().slot_overflows);
    EXPECT_EQ(ref.stats().touching, e.stats().touching);
  }
}

// Over 1,000 steps of an implosion on 4 boards, every particle is in exactly
// one place after every step (none lost or duplicated), and particles do cross board boundaries.
TEST(Engine, FourBoardsConserveParticlesEveryStep) {
  Config c;
  c.scenario.particles = 3000;
  c.scenario.speed = 1.0;
  validate(c);
  const Assembly a = generate(c);
  ColumnEngine e(c, a);
  const int C = e.columns();
  std::vector<int> first{0, C / 4, C / 2, 3 * C / 4};
  e.set_partition(first);
  first.push_back(C);
  uint64_t crossings = 0;
  std::vector<int> board_of_id(a.particles.size(), -1);
  for (int s = 0; s < 1000; ++s) {
    step_boards_last_first(e, first);
    std::vector<int> seen(a.particles.size(), 0);
    for (int k = 0; k < C; ++k)
      for (const Record& r : e.column(k)) {
        ++seen[r.id];
        if (board_of_id[r.id] >= 0 && board_of_id[r.id] != e.board_of(k)) ++crossings;
        board_of_id[r.id] = e.board_of(k);
      }
    size_t lost = e.stats().lost.size();
    for (const LostParticle& l : e.stats().lost) ASSERT_EQ(seen[l.id], 0);
    size_t present = 0;
    for (int n : seen) {
      ASSERT_LE(n, 1) << "a particle is in two places after step " << s;
      present += static_cast<size_t>(n);
    }
    ASSERT_EQ(present + lost, a.particles.size()) << "step " << s;
  }
  EXPECT_GT(crossings, 10u);
}

// Between steps a particle exists once, as its SRAM record's bytes (ColumnEngine::column_bytes,
// the configured fpga.record_layout): no column is decoded, the bytes are what the codec makes of
// the column's records, and the engine holds little more than the bytes, the identities and the
// id index per particle (the block-RAM buffers are a few columns' worth). During a step at most
// four columns are decoded in the sequential schedule (k-1 to k+2), never more than the six block
// RAMs; a unit working on a column that is not loaded is refused.
TEST(Engine, OneCopyOfEachParticle) {
  Config c = base_config();
  c.scenario.particles = 20000;
  validate(c);
  const Assembly a = generate(c);
  ColumnEngine e(c, a);
  EXPECT_EQ(e.resident_columns(), 0);
  EXPECT_THROW(e.contact_check(0), std::logic_error);
  EXPECT_THROW(e.movement_update(1), std::logic_error);
  const SramRecord& L = e.codec();
  EXPECT_EQ(L.bytes(), 34u) << "the paper record at the defaults";
  for (int step = 0; step < 20; ++step) {
    e.run_step();
    ASSERT_EQ(e.resident_columns(), 0) << "step " << step;
  }
  EXPECT_GE(e.peak_resident_columns(), 3);
  EXPECT_LE(e.peak_resident_columns(), 4);
  int64_t n = 0;
  std::vector<uint8_t> bytes;
  for (int k = 0; k < e.columns(); ++k) {
    const std::vector<Record>& col = e.column(k);
    ASSERT_EQ(static_cast<int>(col.size()), e.population(k));
    ASSERT_EQ(e.column_ids(k).size(), col.size());
    bytes.resize(col.size() * L.bytes());
    L.pack_column(col.data(), col.size(), bytes.data());
    ASSERT_EQ(std::memcmp(bytes.data(), e.column_bytes(k), bytes.size()), 0) << "column " << k;
    for (size_t i = 0; i < col.size(); ++i) ASSERT_EQ(col[i].id, e.column_ids(k)[i]);
    n += e.population(k);
  }
  ASSERT_EQ(n, e.particles());
  ASSERT_GT(n, 19000);
  // Bytes, identity and the flat id index (8 bytes an id) per particle, 30 % for the vectors'
  // spare room, and the six block-RAM buffers.
  const double per = static_cast<double>(L.bytes() + 4 + 8) * 1.3;
  const double buffers = 6.0 * c.fpga.bram_capacity * sizeof(Record);
  EXPECT_LT(static_cast<double>(e.held_bytes()), per * static_cast<double>(n) + buffers)
      << e.held_bytes() / static_cast<uint64_t>(n) << " bytes per particle";
  EXPECT_GT(e.held_bytes(), static_cast<size_t>(n) * L.bytes());
}
