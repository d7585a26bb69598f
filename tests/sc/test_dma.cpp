// DmaEngine with PciBridge, PciBus, HostMemory and SramBanks: host -> bank -> host round trip,
// memory-mapped host access through the bridge (timing, register window, errors), waiting for
// bank ownership, board-to-board copy through another board's window, two boards sharing the
// bus, and the dma_bandwidth cap when the bus is much faster.
#include "sc_test_main.hpp"

#include "modules/dma_engine.hpp"
#include "modules/host_memory.hpp"
#include "modules/pci_bridge.hpp"
#include "modules/pci_bus.hpp"
#include "modules/sram_bank.hpp"

#include <tlm_utils/simple_target_socket.h>

using namespace sc_core;
using demvp::sc::DmaEngine;
using demvp::sc::DmaJob;
using demvp::sc::HostMemory;
using demvp::sc::Owner;
using demvp::sc::PciBridge;
using demvp::sc::PciBus;
using demvp::sc::SramBank;
using demvp::test::TestInitiator;

namespace {

// The [pci] section with the DMA engine's or the bus's rate changed.
demvp::PciConfig dma_at(double bandwidth) {
  demvp::PciConfig p;
  p.dma_bandwidth = bandwidth;
  return p;
}
demvp::PciConfig bus_at(double bandwidth) {
  demvp::PciConfig p;
  p.bus_bandwidth = bandwidth;
  return p;
}

// Stands in for the FPGA control unit's register target.
struct DummyRegs : sc_module {
  tlm_utils::simple_target_socket<DummyRegs> t_regs{"t_regs"};
  uint64_t accesses = 0;
  uint64_t last_address = ~0ull;
  explicit DummyRegs(sc_module_name n) : sc_module(n) {
    t_regs.register_b_transport(this, &DummyRegs::b_transport);
  }
  void b_transport(tlm::tlm_generic_payload& gp, sc_time& delay) {
    ++accesses;
    last_address = gp.get_address();
    delay += sc_time(100, SC_NS);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
  }
};

struct Board : sc_module {
  sc_vector<SramBank> bank{"bank", 4};
  PciBridge bridge{"bridge"};
  DmaEngine dma;
  DummyRegs regs{"regs"};
  Board(sc_module_name n, double dma_bandwidth = 12e6)
      : sc_module(n), dma("dma", dma_at(dma_bandwidth)) {
    for (unsigned i = 0; i < 4; ++i) {
      bridge.i_bank[i].bind(bank[i].t_host);
      dma.bind_bank(i, bank[i]);
    }
    bridge.i_regs.bind(regs.t_regs);
  }
};

constexpr uint64_t host_bytes = 64 << 20;
constexpr uint64_t board_base[3] = {0x1000'0000, 0x2000'0000, 0x3000'0000};

struct Platform {
  // Main assembly: default bus; host CPU, board0 and board1 DMA as masters.
  PciBus bus{"bus"};
  HostMemory hm{"hm", host_bytes};
  TestInitiator cpu{"cpu"};
  Board b0{"board0"}, b1{"board1"};
  // Second assembly: a bus far faster than the DMA engines.
  PciBus fast_bus{"fast_bus", bus_at(1e9)};
  HostMemory hm_fast{"hm_fast", host_bytes};
  Board capped{"capped", 12e6};      // rate set by dma_bandwidth
  Board uncapped{"uncapped", 1e12};  // rate set by the SRAM's local-bus word time

  Platform() {
    cpu.i_socket.bind(bus.t_masters);           // master 0
    b0.dma.i_pci.bind(bus.t_masters);           // master 1
    b1.dma.i_pci.bind(bus.t_masters);           // master 2
    bus.i_targets.bind(hm.t_pci);
    bus.i_targets.bind(b0.bridge.t_pci);
    bus.i_targets.bind(b1.bridge.t_pci);
    bus.map(0, 0, host_bytes);
    bus.map(1, board_base[0], b0.bridge.window_bytes());
    bus.map(2, board_base[1], b1.bridge.window_bytes());

    capped.dma.i_pci.bind(fast_bus.t_masters);
    uncapped.dma.i_pci.bind(fast_bus.t_masters);
    fast_bus.i_targets.bind(hm_fast.t_pci);
    fast_bus.i_targets.bind(capped.bridge.t_pci);
    fast_bus.i_targets.bind(uncapped.bridge.t_pci);
    fast_bus.map(0, 0, host_bytes);
    fast_bus.map(1, board_base[0], capped.bridge.window_bytes());
    fast_bus.map(2, board_base[1], uncapped.bridge.window_bytes());
  }
};

uint64_t bursts_of(uint64_t bytes) { return (bytes + 4095) / 4096; }
sc_time rounding(uint64_t bursts) { return sc_get_time_resolution() * static_cast<double>(bursts); }
sc_time at_rate(uint64_t bytes, double bytes_per_s) { return sc_time(bytes / bytes_per_s, SC_SEC); }

// Runs one job to completion; returns its elapsed time.
sc_time run_job(DmaEngine& dma, const DmaJob& job) {
  const sc_time t0 = sc_time_stamp();
  const uint64_t done0 = dma.jobs_done();
  dma.start(job);
  SC_CHECK(dma.busy());
  while (dma.jobs_done() == done0) wait(dma.done_event());
  return sc_time_stamp() - t0;
}

std::vector<unsigned char> bank_bytes(SramBank& bank, uint64_t offset, uint64_t bytes) {
  std::vector<unsigned char> v(bytes);
  SC_CHECK(bank.dbg_read(offset, v.data(), bytes));
  return v;
}

void round_trip(Platform& p) {
  const uint64_t bytes = 40000;  // 9 full bursts and one of 3136 bytes
  const uint64_t n = bursts_of(bytes);
  const auto data = demvp::test::pattern(bytes, 31);
  SC_CHECK(p.hm.dbg_write(0x1'0000, data.data(), bytes));

  const sc_time t_in = run_job(p.b0.dma, {DmaJob::to_board, 0x1'0000, 1, 0x100, bytes});
  SC_CHECK_EQ(p.b0.dma.last_status(), tlm::TLM_OK_RESPONSE);
  SC_CHECK(bank_bytes(p.b0.bank[1], 0x100, bytes) == data);
  const sc_time t_out = run_job(p.b0.dma, {DmaJob::from_board, 0x8'0000, 1, 0x100, bytes});
  std::vector<unsigned char> back(bytes);
  SC_CHECK(p.hm.dbg_read(0x8'0000, back.data(), bytes));
  SC_CHECK(back == data);

  // Never faster than the slower of bus and DMA; per burst the bus overhead and bus time
  // dominate the DMA's floor and the overlapped SRAM time (host memory adds no delay).
  const double slowest = std::min(p.bus.bus_bandwidth(), p.b0.dma.dma_bandwidth());
  const sc_time expected = p.bus.transaction_overhead() * static_cast<double>(n) +
                           at_rate(bytes, p.bus.bus_bandwidth());
  for (const sc_time& t : {t_in, t_out}) {
    SC_CHECK(t >= at_rate(bytes, slowest));
    SC_CHECK_NEAR(t, expected, rounding(n));
  }
  SC_CHECK_EQ(p.b0.dma.jobs_done(), 2u);
  SC_CHECK_EQ(p.b0.dma.bytes_moved(), 2 * bytes);
  SC_CHECK_EQ(p.b0.dma.busy_time(), t_in + t_out);
  SC_CHECK(!p.b0.dma.busy());
  SC_CHECK_EQ(p.b0.bank[1].stats(Owner::host).bytes_written, bytes);  // local bus, not PCI
  SC_CHECK_EQ(p.b0.bank[1].stats(Owner::host).bytes_read, bytes);
  SC_CHECK_EQ(p.b0.bridge.transactions(), 0u);                        // the DMA bypasses it
  std::printf("round trip, %llu bytes: in %s, out %s (%.3f MB/s)\n",
              static_cast<unsigned long long>(bytes), t_in.to_string().c_str(),
              t_out.to_string().c_str(), bytes / t_in.to_seconds() / 1e6);
}

void memory_mapped(Platform& p) {
  PciBridge& br = p.b0.bridge;
  SC_CHECK_EQ(br.window_bytes(), 0x80'1000u);
  const auto data = demvp::test::pattern(256, 41);
  const uint64_t addr = board_base[0] + br.bank_base(2) + 0x40;
  auto w = p.cpu.do_write(addr, data.data(), 256);
  SC_CHECK(w.ok());
  // Bus burst, then the bridge latency and 64 SRAM words after the bus is released.
  const sc_time expected = p.bus.burst_time(256) + br.bridge_latency() +
                           p.b0.bank[2].access_time() * 64.0;
  SC_CHECK_EQ(w.elapsed, expected);
  SC_CHECK(bank_bytes(p.b0.bank[2], 0x40, 256) == data);
  std::vector<unsigned char> back(256);
  SC_CHECK(p.cpu.do_read(addr, back.data(), 256).ok() && back == data);
  std::fill(back.begin(), back.end(), 0);
  SC_CHECK_EQ(p.cpu.dbg_read(addr, back.data(), 256), 256u);  // debug through bus and bridge
  SC_CHECK(back == data);

  // Register window reaches the control unit's target, offset translated.
  uint32_t reg = 0x12345678;
  auto r = p.cpu.do_write(board_base[0] + br.regs_offset() + 0x10, &reg, 4);
  SC_CHECK(r.ok());
  SC_CHECK_EQ(p.b0.regs.accesses, 1u);
  SC_CHECK_EQ(p.b0.regs.last_address, 0x10u);
  SC_CHECK_EQ(r.elapsed, p.bus.burst_time(4) + br.bridge_latency() + sc_time(100, SC_NS));

  // Errors come back through bridge and bus: a transfer across a bank boundary, one past the
  // window, a bank the FPGA owns.
  unsigned char four[4] = {};
  SC_CHECK_EQ(p.cpu.do_write(board_base[0] + br.bank_base(1) - 2, four, 4).status,
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(p.cpu.do_read(board_base[0] + br.window_bytes(), four, 4).status,
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SramBank& b3 = p.b0.bank[3];
  b3.release(Owner::host);
  b3.request(Owner::fpga);
  SC_CHECK_EQ(p.cpu.do_write(board_base[0] + br.bank_base(3), four, 4).status,
              tlm::TLM_COMMAND_ERROR_RESPONSE);

  // A DMA job for a bank the FPGA holds waits until the FPGA releases it.
  const auto d3 = demvp::test::pattern(8192, 42);
  SC_CHECK(p.hm.dbg_write(0x20'0000, d3.data(), d3.size()));
  const sc_time t0 = sc_time_stamp();
  p.b0.dma.start({DmaJob::to_board, 0x20'0000, 3, 0, d3.size()});
  wait(100, SC_US);
  SC_CHECK(p.b0.dma.busy());
  SC_CHECK_EQ(p.b0.dma.bytes_moved(), 2 * 40000u);  // nothing moved yet
  const sc_time released_at = sc_time_stamp();
  b3.release(Owner::fpga);
  while (p.b0.dma.busy()) wait(p.b0.dma.done_event());
  SC_CHECK_EQ(p.b0.dma.last_status(), tlm::TLM_OK_RESPONSE);
  SC_CHECK(bank_bytes(b3, 0, d3.size()) == d3);
  SC_CHECK(b3.owner() == Owner::host);  // the DMA keeps it for the host
  SC_CHECK_EQ(b3.stats(Owner::host).wait_time, released_at - t0);
  SC_CHECK_NEAR(sc_time_stamp() - released_at,
                p.bus.burst_time(4096) * 2.0, rounding(2));
}

void board_to_board(Platform& p) {
  // board0 bank 1 (still holding the round-trip pattern) -> board1 bank 3 through board1's window.
  const uint64_t bytes = 40000;
  const auto data = bank_bytes(p.b0.bank[1], 0x100, bytes);
  const uint64_t dest = board_base[1] + p.b1.bridge.bank_base(3) + 0x200;
  const sc_time t = run_job(p.b0.dma, {DmaJob::from_board, dest, 1, 0x100, bytes});
  SC_CHECK_EQ(p.b0.dma.last_status(), tlm::TLM_OK_RESPONSE);
  SC_CHECK(bank_bytes(p.b1.bank[3], 0x200, bytes) == data);
  SC_CHECK(t >= at_rate(bytes, 12e6));
  // Per burst: bus time, then the far bridge and its SRAM words.
  sc_time expected;
  for (uint64_t done = 0; done < bytes; done += 4096) {
    const uint64_t n = std::min<uint64_t>(4096, bytes - done);
    expected += p.bus.burst_time(n) + p.b1.bridge.bridge_latency() + p.b1.bank[3].word_time(n);
  }
  SC_CHECK_EQ(t, expected);
  SC_CHECK_EQ(p.b1.bank[3].stats(Owner::host).bytes_written, bytes);
  SC_CHECK_EQ(p.b1.bridge.transactions(), bursts_of(bytes));
  std::printf("board to board, %llu bytes: %s (%.3f MB/s)\n",
              static_cast<unsigned long long>(bytes), t.to_string().c_str(),
              bytes / t.to_seconds() / 1e6);

  // Failed jobs: unmapped bus address, bank index out of range.
  const uint64_t failed0 = p.b0.dma.jobs_failed();
  run_job(p.b0.dma, {DmaJob::to_board, 0x7000'0000, 0, 0, 64});
  SC_CHECK_EQ(p.b0.dma.last_status(), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  run_job(p.b0.dma, {DmaJob::to_board, 0, 9, 0, 64});
  SC_CHECK_EQ(p.b0.dma.last_status(), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  run_job(p.b0.dma, {DmaJob::to_board, 0, 0, p.b0.bank[0].size_bytes() - 4, 64});
  SC_CHECK_EQ(p.b0.dma.jobs_failed() - failed0, 3u);
}

void two_boards_share(Platform& p) {
  const uint64_t bytes = 64 * 1024;
  const auto d0 = demvp::test::pattern(bytes, 51), d1 = demvp::test::pattern(bytes, 52);
  SC_CHECK(p.hm.dbg_write(0x100'0000, d0.data(), bytes));
  SC_CHECK(p.hm.dbg_write(0x200'0000, d1.data(), bytes));
  const sc_time t0 = sc_time_stamp();
  p.b0.dma.start({DmaJob::to_board, 0x100'0000, 0, 0, bytes});
  p.b1.dma.start({DmaJob::to_board, 0x200'0000, 0, 0, bytes});
  while (p.b0.dma.busy() || p.b1.dma.busy()) wait(p.b0.dma.done_event() | p.b1.dma.done_event());
  const sc_time t = sc_time_stamp() - t0;
  const uint64_t n = bursts_of(bytes);
  const sc_time alone = p.bus.burst_time(4096) * static_cast<double>(n);
  SC_CHECK(bank_bytes(p.b0.bank[0], 0, bytes) == d0);
  SC_CHECK(bank_bytes(p.b1.bank[0], 0, bytes) == d1);
  SC_CHECK(t >= at_rate(2 * bytes, p.bus.bus_bandwidth()));
  SC_CHECK_NEAR(t, alone * 2.0, rounding(2 * n));
  std::printf("two boards to_board, %llu bytes each: %s (alone %s)\n",
              static_cast<unsigned long long>(bytes), t.to_string().c_str(),
              alone.to_string().c_str());
}

void bandwidth_cap(Platform& p) {
  const uint64_t bytes = 64 * 1024;
  const uint64_t n = bursts_of(bytes);
  const auto data = demvp::test::pattern(bytes, 61);
  SC_CHECK(p.hm_fast.dbg_write(0, data.data(), bytes));

  const sc_time t = run_job(p.capped.dma, {DmaJob::to_board, 0, 2, 0, bytes});
  SC_CHECK(bank_bytes(p.capped.bank[2], 0, bytes) == data);
  const sc_time bus_only = p.fast_bus.burst_time(4096) * static_cast<double>(n);
  SC_CHECK(t > bus_only * 10.0);  // the bus alone would be far faster
  SC_CHECK(t >= at_rate(bytes, 12e6));
  SC_CHECK_NEAR(t, at_rate(4096, 12e6) * static_cast<double>(n), rounding(n));

  // Without the cap the local-bus SRAM time (1024 words per burst) is the floor.
  const sc_time u = run_job(p.uncapped.dma, {DmaJob::from_board, 0x10'0000, 2, 0, bytes});
  SC_CHECK_EQ(u, p.uncapped.bank[2].word_time(4096) * static_cast<double>(n));
  std::printf("fast bus: capped DMA %s (%.3f MB/s), uncapped DMA %s (%.3f MB/s)\n",
              t.to_string().c_str(), bytes / t.to_seconds() / 1e6, u.to_string().c_str(),
              bytes / u.to_seconds() / 1e6);
}

}  // namespace

int sc_main(int, char*[]) {
  Platform p;
  bool finished = false;
  sc_spawn([&] {
    round_trip(p);
    memory_mapped(p);
    board_to_board(p);
    two_boards_share(p);
    bandwidth_cap(p);
    finished = true;
  });
  sc_start();
  SC_CHECK(finished);
  return demvp::test::finish("test_dma");
}
