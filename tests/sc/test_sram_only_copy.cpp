// Where a particle's bytes are between steps (docs/architecture.md): in the platform the board's
// SRAM column areas are the only copy. Each board's engine keeps no bytes of its own, an SRAM
// area's bytes are the SRAM record of the engine's column, and a bit changed in an area between
// steps is what the engine's column shows (the engine reads the SRAM, not a copy of its own), and
// the host's particle buffer holds no pages between the download and the read-back. Two boards,
// 4 steps.
#include <algorithm>
#include <vector>

#include "sc_test_main.hpp"
#include "top/top.hpp"

using namespace demvp;

int sc_main(int, char*[]) {
  Config cfg = load_config_file(DEMVP_SOURCE_DIR "/tests/configs/dense.ini");
  cfg.run.steps = 4;
  cfg.platform.boards = 2;
  validate(cfg);
  const Assembly a = generate(cfg);
  tlm::tlm_global_quantum::instance().set(sc_core::sc_time(1, sc_core::SC_US));
  PlatformTop top("top", cfg, a, false);
  // Between the download and the read-back the host's particle buffer holds nothing: at every
  // step boundary the host memory's pages are those the exchange lanes touch (after the particle
  // part, a full column each: PlatformTop::make_host_memory).
  const uint64_t page = sc::SparseMemory::page_bytes;
  const uint64_t column =
      static_cast<uint64_t>(cfg.fpga.bram_capacity) * static_cast<uint64_t>(sram_record_bytes(cfg));
  const uint64_t particle_part = static_cast<uint64_t>(top.engine().columns()) * column;
  const uint64_t lanes_end =
      particle_part + 2 * static_cast<uint64_t>(cfg.platform.boards) * column;
  const uint64_t lane_pages = (lanes_end - 1) / page - particle_part / page + 1;
  uint64_t most_pages = 0;
  int boundaries = 0;
  top.set_boundary_hook([&](int64_t, bool) {
    most_pages = std::max(most_pages, top.host_memory().pages_allocated());
    ++boundaries;
  });
  sc_core::sc_start();
  SC_CHECK(boundaries >= 4);
  std::printf("host memory: at most %llu pages between steps\n",
              static_cast<unsigned long long>(most_pages));
  SC_CHECK(particle_part / page >= 2);
  SC_CHECK(most_pages <= lane_pages);
  // The read-back filled the particle part again.
  SC_CHECK(top.host_memory().pages_allocated() >= lane_pages + particle_part / page);
  SC_CHECK(top.host().finished());

  for (int b = 0; b < top.boards(); ++b) {
    sc::Board& board = top.board(b);
    hw::ColumnEngine& e = top.engine().part(b);
    const hw::SramRecord& codec = e.codec();
    const size_t rb = codec.bytes();
    SC_CHECK(!e.keeps_bytes());
    SC_CHECK_EQ(e.resident_columns(), 0);
    int64_t particles = 0;
    int compared = 0;
    for (int k = board.first_column(); k < board.first_column() + board.columns(); ++k) {
      const std::vector<hw::Record> recs = e.column(k);
      particles += static_cast<int64_t>(recs.size());
      if (recs.empty()) continue;
      std::vector<uint8_t> packed(recs.size() * rb), sram(recs.size() * rb);
      codec.pack_column(recs.data(), recs.size(), packed.data());
      const auto [bank, offset] = board.column_location(k);
      SC_CHECK(board.bank(bank).dbg_read(offset, sram.data(), sram.size()));
      SC_CHECK(packed == sram);
      ++compared;
    }
    SC_CHECK(compared > 10);
    SC_CHECK(particles > 1000);
    // Identities (4 bytes), the id index, the start positions and the block-RAM buffers stay
    // beside the bytes, but no bytes of a column.
    std::printf(
        "board %d: %lld particles, %zu bytes held by the engine, %zu of them column bytes\n", b,
        static_cast<long long>(particles), e.held_bytes(), e.column_byte_count());
    SC_CHECK_EQ(e.column_byte_count(), 0u);

    // The velocity's least significant bit of the first record of the board's first column
    // with records (the paper record: vx is bits 80..95): changed in SRAM, seen by the engine.
    int k = board.first_column();
    while (e.population(k) == 0) ++k;
    const int32_t vx = e.column(k)[0].vx;
    const auto [bank, offset] = board.column_location(k);
    uint8_t byte = 0;
    board.bank(bank).dbg_read(offset + 10, &byte, 1);
    byte ^= 1u;
    board.bank(bank).dbg_write(offset + 10, &byte, 1);
    const int32_t changed = e.column(k)[0].vx;
    SC_CHECK_EQ(changed ^ vx, 1);
  }
  return demvp::test::finish("sram_only_copy");
}
