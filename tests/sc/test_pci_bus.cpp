// PciBus: burst timing of one master, burst-by-burst FIFO sharing between two masters (bandwidth
// never exceeded, interleaving, utilisation), decode errors, target delay, debug transport.
//
// Oracle: the expected times below are the architecture's arithmetic (paper section 6.1 and docs/architecture.md,
// "Timing model of each unit": per burst overhead + bytes / bandwidth), written independently of the bus model.
#include "sc_test_main.hpp"

#include <cmath>

#include "modules/host_memory.hpp"
#include "modules/pci_bus.hpp"

using namespace sc_core;
using demvp::sc::HostMemory;
using demvp::sc::PciBus;
using demvp::test::TestInitiator;

namespace {

constexpr uint64_t fast_base = 0;           // hm_fast: no access delay
constexpr uint64_t slow_base = 0x4000'0000; // hm_slow: 1 us access delay
constexpr uint64_t mem_bytes = 16 << 20;

// sc_time rounds each burst's bytes/bandwidth to the 1 ps resolution.
sc_time rounding(uint64_t bursts) { return sc_get_time_resolution() * static_cast<double>(bursts); }

uint64_t bursts_of(uint64_t bytes, uint64_t burst) { return (bytes + burst - 1) / burst; }

// 16 MB/s, 2 us per burst, 4096-byte bursts.
demvp::PciConfig exact_pci() {
  demvp::PciConfig p;
  p.bus_bandwidth = 16e6;
  p.transaction_overhead = 2e-6;
  p.burst_bytes = 4096;
  return p;
}

struct Platform {
  PciBus bus{"bus"};
  PciBus exact_bus{"exact_bus", exact_pci()};  // 62.5 ns per byte: exact in ps
  TestInitiator m0{"m0"}, m1{"m1"}, m_exact{"m_exact"};
  HostMemory hm_fast{"hm_fast", mem_bytes};
  HostMemory hm_slow{"hm_slow", mem_bytes, sc_time(1, SC_US)};
  HostMemory hm_exact{"hm_exact", mem_bytes};

  Platform() {
    m0.i_socket.bind(bus.t_masters);
    m1.i_socket.bind(bus.t_masters);
    bus.i_targets.bind(hm_fast.t_pci);
    bus.i_targets.bind(hm_slow.t_pci);
    bus.map(0, fast_base, mem_bytes);
    bus.map(1, slow_base, mem_bytes);
    m_exact.i_socket.bind(exact_bus.t_masters);
    exact_bus.i_targets.bind(hm_exact.t_pci);
    exact_bus.map(0, 0, mem_bytes);
  }
};

void one_master(Platform& p) {
  const double bw = p.bus.bus_bandwidth();
  SC_CHECK_EQ(bw, 12e6);  // PciConfig default
  const sc_time overhead(2, SC_US);
  const uint64_t burst = 4096;
  SC_CHECK_EQ(p.bus.transaction_overhead(), overhead);
  SC_CHECK_EQ(p.bus.burst_bytes(), burst);

  // 16 full bursts and one of 100 bytes.
  const uint64_t bytes = 16 * burst + 100;
  const auto data = demvp::test::pattern(bytes, 7);
  auto w = p.m0.do_write(fast_base + 0x1000, data.data(), bytes);
  SC_CHECK(w.ok());
  const uint64_t n = bursts_of(bytes, burst);
  const sc_time expected = overhead * static_cast<double>(n) + sc_time(bytes / bw, SC_SEC);
  SC_CHECK_NEAR(w.elapsed, expected, rounding(n));
  SC_CHECK_EQ(w.annotated, SC_ZERO_TIME);  // the bus waits for real and returns zero delay
  SC_CHECK_EQ(p.bus.master_stats(0).bursts, n);
  SC_CHECK_EQ(p.bus.master_stats(0).bytes, bytes);
  SC_CHECK_EQ(p.bus.master_stats(0).wait_time, SC_ZERO_TIME);  // nobody else on the bus
  SC_CHECK_EQ(p.bus.busy_time(), w.elapsed);
  std::printf("one master, %llu bytes: %s (%.3f MB/s)\n", static_cast<unsigned long long>(bytes),
              w.elapsed.to_string().c_str(), bytes / w.elapsed.to_seconds() / 1e6);

  // Data arrived intact across the bursts.
  std::vector<unsigned char> back(bytes);
  SC_CHECK(p.hm_fast.dbg_read(0x1000, back.data(), bytes));
  SC_CHECK(back == data);

  // Exactly representable rates: strict equality.
  auto e = p.m_exact.do_write(0, data.data(), bytes);
  SC_CHECK(e.ok());
  SC_CHECK_EQ(e.elapsed, overhead * static_cast<double>(n) + sc_time(62.5 * bytes, SC_NS));

  // A read costs the same as a write; a zero-length transaction costs one overhead.
  auto r = p.m_exact.do_read(0, back.data(), 4096);
  SC_CHECK_EQ(r.elapsed, overhead + sc_time(62.5 * 4096, SC_NS));
  SC_CHECK_EQ(p.m_exact.do_read(0, back.data(), 0).elapsed, overhead);

  // The master's annotated local time is waited for before arbitration.
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(0);
  gp.set_data_ptr(back.data());
  gp.set_data_length(100);
  gp.set_streaming_width(100);
  auto q = p.m_exact.do_transport(gp, sc_time(5, SC_US));
  SC_CHECK(q.ok());
  SC_CHECK_EQ(q.annotated, SC_ZERO_TIME);
  SC_CHECK_EQ(q.elapsed, sc_time(5, SC_US) + overhead + sc_time(62.5 * 100, SC_NS));
  SC_CHECK_EQ(gp.get_address(), 0u);            // payload restored after splitting
  SC_CHECK_EQ(gp.get_data_length(), 100u);

  // The target's annotated delay is charged to the master, after the bus is released.
  const sc_time busy0 = p.bus.busy_time();
  auto s = p.m0.do_write(slow_base + 0x10, data.data(), 100);
  SC_CHECK(s.ok());
  SC_CHECK_NEAR(s.elapsed, overhead + sc_time(100 / bw, SC_SEC) + sc_time(1, SC_US), rounding(1));
  SC_CHECK_NEAR(p.bus.busy_time() - busy0, overhead + sc_time(100 / bw, SC_SEC), rounding(1));
}

void two_masters(Platform& p) {
  const double bw = p.bus.bus_bandwidth();
  const uint64_t burst = p.bus.burst_bytes();
  const uint64_t bytes = 32 * burst;
  const uint64_t n = bursts_of(bytes, burst);
  const sc_time overhead = p.bus.transaction_overhead();
  const sc_time alone = overhead * static_cast<double>(n) + sc_time(bytes / bw, SC_SEC);
  const sc_time both = overhead * static_cast<double>(2 * n) + sc_time(2 * bytes / bw, SC_SEC);

  const auto d0 = demvp::test::pattern(bytes, 11);
  const auto d1 = demvp::test::pattern(bytes, 12);
  const sc_time t0 = sc_time_stamp();
  const sc_time busy0 = p.bus.busy_time();
  const uint64_t b0 = p.bus.master_stats(0).bytes, b1 = p.bus.master_stats(1).bytes;
  const sc_time w0 = p.bus.master_stats(0).wait_time, w1 = p.bus.master_stats(1).wait_time;
  sc_time e0, e1;
  int running = 2;
  sc_event done;
  sc_spawn([&] { e0 = p.m0.do_write(fast_base + 0x10'0000, d0.data(), bytes).elapsed; if (--running == 0) done.notify(); });
  sc_spawn([&] { e1 = p.m1.do_write(fast_base + 0x20'0000, d1.data(), bytes).elapsed; if (--running == 0) done.notify(); });

  // Midpoint: both have moved about half, within one burst of each other.
  wait(both / 2);
  const uint64_t mid0 = p.bus.master_stats(0).bytes - b0, mid1 = p.bus.master_stats(1).bytes - b1;
  const int owner_mid = p.bus.s_owner.read();
  const unsigned burst_mid = p.bus.s_burst_bytes.read();
  SC_CHECK(mid0 + burst >= mid1 && mid1 + burst >= mid0);
  SC_CHECK(mid0 > bytes / 4 && mid1 > bytes / 4);
  SC_CHECK(owner_mid == 0 || owner_mid == 1);
  SC_CHECK_EQ(burst_mid, static_cast<unsigned>(burst));
  const double util_mid = (p.bus.busy_time() - busy0) / (sc_time_stamp() - t0);
  wait(done);
  const sc_time elapsed = sc_time_stamp() - t0;

  std::printf("two masters, %llu bytes each: %s and %s, alone %s, utilisation %.5f at midpoint\n",
              static_cast<unsigned long long>(bytes), e0.to_string().c_str(),
              e1.to_string().c_str(), alone.to_string().c_str(), util_mid);
  SC_CHECK(e0 > alone);
  SC_CHECK(e1 > alone);
  SC_CHECK_NEAR(elapsed, both, rounding(2 * n));
  SC_CHECK(elapsed >= sc_time(2 * bytes / bw, SC_SEC));  // never faster than the bandwidth
  // The one that started first finishes one burst before the other.
  const sc_time first = e0 < e1 ? e0 : e1;
  SC_CHECK_NEAR(first, both - p.bus.burst_time(burst), rounding(2 * n));
  SC_CHECK(util_mid > 0.999);
  SC_CHECK(p.bus.utilisation(sc_time_stamp()) <= 1.0);
  SC_CHECK_NEAR(p.bus.busy_time() - busy0, both, rounding(2 * n));
  // Each waited about the other's share of the bus.
  const sc_time wait0 = p.bus.master_stats(0).wait_time - w0;
  const sc_time wait1 = p.bus.master_stats(1).wait_time - w1;
  SC_CHECK(wait0 > alone * 0.9 && wait1 > alone * 0.9);
  SC_CHECK_EQ(p.bus.s_owner.read(), -1);
  SC_CHECK_EQ(p.bus.s_burst_bytes.read(), 0u);

  std::vector<unsigned char> back(bytes);
  SC_CHECK(p.hm_fast.dbg_read(0x10'0000, back.data(), bytes) && back == d0);
  SC_CHECK(p.hm_fast.dbg_read(0x20'0000, back.data(), bytes) && back == d1);
}

void errors_and_debug(Platform& p) {
  unsigned char buf[64] = {};
  const sc_time t0 = sc_time_stamp();
  // Unmapped, and straddling the end of a region.
  auto u = p.m0.do_read(0x2000'0000, buf, 4);
  SC_CHECK_EQ(u.status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(u.elapsed, SC_ZERO_TIME);
  SC_CHECK_EQ(p.m0.do_write(fast_base + mem_bytes - 2, buf, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(p.m1.do_write(slow_base + mem_bytes, buf, 1).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(p.m0.dbg_read(0x2000'0000, buf, 4), 0u);
  SC_CHECK_EQ(sc_time_stamp(), t0);
  SC_CHECK(p.bus.master_stats(0).errors == 2 && p.bus.master_stats(1).errors == 1);

  // Debug transport: address translated, data moved, no time.
  const auto data = demvp::test::pattern(64, 21);
  SC_CHECK_EQ(p.m1.dbg_write(slow_base + 0x300, data.data(), 64), 64u);
  std::vector<unsigned char> back(64);
  SC_CHECK(p.hm_slow.dbg_read(0x300, back.data(), 64) && back == data);
  std::fill(back.begin(), back.end(), 0);
  SC_CHECK_EQ(p.m0.dbg_read(slow_base + 0x300, back.data(), 64), 64u);
  SC_CHECK(back == data);
  SC_CHECK_EQ(sc_time_stamp(), t0);
}

}  // namespace

int sc_main(int, char*[]) {
  Platform p;
  bool finished = false;
  sc_spawn([&] {
    one_master(p);
    two_masters(p);
    errors_and_debug(p);
    finished = true;
  });
  sc_start();
  SC_CHECK(finished);
  return demvp::test::finish("test_pci_bus");
}
