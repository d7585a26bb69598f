// Where a particle's bytes are between steps (docs/architecture.md): in the platform the board's
// SRAM column areas are the only copy. Each board's engine keeps no bytes of its own, an SRAM
// area's bytes are the SRAM record of the engine's column, and a bit changed in an area between
// steps is what the engine's column shows (the engine reads the SRAM, not a copy of its own).
// Two boards, 4 steps.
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
  sc_core::sc_start();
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
