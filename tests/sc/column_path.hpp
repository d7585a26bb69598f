// What the unit-level SystemC tests share: one column of M discs in a domain one column wide, and
// the path that moves it: an SRAM bank, a block RAM, the write back, the movement update and the
// interface units. A test bench derives from sc_module first, then from ColumnPath, so that the
// units are the bench's children.
#pragma once

#include "sc_test_main.hpp"

#include "engine/column_engine.hpp"
#include "modules/compute_units.hpp"

namespace demvp::test {

// The timing harnesses charge the default configuration's SRAM record (fpga.record_layout =
// paper: 34 bytes, section 6.1, Eq. 8's 17M/2 words a column; docs/record-layout.md).
inline int default_record_bytes() { return sram_record_bytes(Config{}); }

// kn = 100 (not the 16-bit maximum), 128-particle block RAMs, and thresholds that keep one column.
inline Config one_column_config() {
  Config cfg;
  cfg.physics.kn_is_max = false;
  cfg.physics.kn = 100;
  cfg.fpga.col_target = 200;
  cfg.fpga.bram_capacity = 128;
  cfg.fpga.col_high = 127;
  cfg.fpga.col_low = 1;
  return cfg;
}

// M discs alternating between x = 0.75 and x = 2.25, `pitch` apart in y, drifting slowly.
inline Assembly one_column(int M, double pitch) {
  Assembly a;
  a.domain = {3.0, 60.0};
  for (int i = 0; i < M; ++i)
    a.particles.push_back({static_cast<uint32_t>(i), 0.75 + 1.5 * (i % 2), 0.6 + pitch * i, 0.01, 0, 0, false});
  return a;
}

// n columns of M discs each (as one_column, the columns 3 wide side by side); with
// fpga.col_target = M the host lays out one column per group.
inline Assembly columns(int n, int M, double pitch) {
  Assembly a;
  a.domain = {3.0 * n, 60.0};
  for (int c = 0; c < n; ++c)
    for (int i = 0; i < M; ++i)
      a.particles.push_back({static_cast<uint32_t>(c * M + i), 3.0 * c + 0.75 + 1.5 * (i % 2),
                             0.6 + pitch * i, 0.01, 0, 0, false});
  return a;
}

struct ColumnPath {
  ColumnPath(const Config& cfg, hw::ColumnEngine& e)
      : bank("bank0"),
        bram("bram0", cfg.fpga.bram_capacity),
        wb("write_back_unit", cfg.fpga.fast_clock_hz),
        mu("movement_update_unit", cfg.fpga.slow_clock_hz, cfg.fpga.mu_cycles_per_particle,
           cfg.fpga.mu_pipeline_depth, e, wb),
        ifu("interface_unit", cfg.fpga.fast_clock_hz, default_record_bytes(), e, {&bank},
            [](int) { return std::pair<int, uint64_t>{0, 0}; }) {
    i_host.bind(bank.t_host);  // the host side is unused here
  }
  tlm_utils::simple_initiator_socket<ColumnPath> i_host{"i_host"};
  sc::SramBank bank;
  sc::BlockRam bram;
  sc::WriteBackUnit wb;
  sc::MovementUpdateUnit mu;
  sc::InterfaceUnit ifu;
};

}  // namespace demvp::test
