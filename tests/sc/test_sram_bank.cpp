// SramBank: host data path, ownership protocol (errors, FIFO fairness, wait accounting),
// address and byte-enable errors, the word timing, in-place access, and the sparse store's
// pages (SparseMemory).
#include "sc_test_main.hpp"

#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "modules/sparse_memory.hpp"
#include "modules/sram_bank.hpp"

using namespace sc_core;
using demvp::sc::Owner;
using demvp::sc::SparseMemory;
using demvp::sc::SramBank;
using demvp::test::TestInitiator;

namespace {

struct Grant {
  Owner side;
  uint64_t request_seq;  // order in which the request was made
  sc_time waited;        // measured by the test thread
};

void host_data_path(TestInitiator& host, SramBank& bank) {
  const sc_time word = bank.access_time();
  SC_CHECK_EQ(word, sc_time(33.3, SC_NS));  // SramConfig::access_ns
  SC_CHECK(bank.owner() == Owner::host);    // start-up owner
  SC_CHECK_EQ(bank.s_owner.read(), 1);

  // Write then read back 4 KiB: data intact, 1024 words x access_time each way, no real wait.
  const auto data = demvp::test::pattern(4096, 1);
  auto w = host.do_write(0x1000, data.data(), data.size());
  SC_CHECK(w.ok());
  SC_CHECK_EQ(w.annotated, word * 1024.0);
  SC_CHECK_EQ(w.annotated, sc_time(34099.2, SC_NS));
  SC_CHECK_EQ(w.elapsed, w.annotated);
  std::vector<unsigned char> back(4096, 0xee);
  auto r = host.do_read(0x1000, back.data(), back.size());
  SC_CHECK(r.ok());
  SC_CHECK(back == data);
  SC_CHECK_EQ(r.annotated, word * 1024.0);

  // Unaligned: 4 bytes at offset 2 span two words; 1 byte is one word; 0 bytes cost nothing.
  unsigned char four[4] = {1, 2, 3, 4};
  SC_CHECK_EQ(host.do_write(0x2002, four, 4).annotated, word * 2.0);
  SC_CHECK_EQ(host.do_read(0x2003, four, 1).annotated, word);
  SC_CHECK_EQ(host.do_read(0x2003, four, 0).annotated, SC_ZERO_TIME);
  SC_CHECK_EQ(bank.word_time(4097), word * 1025.0);

  // Unwritten memory reads as zero; sparse pages.
  std::vector<unsigned char> zeros(64, 0xff);
  SC_CHECK(host.do_read(bank.size_bytes() - 64, zeros.data(), 64).ok());
  SC_CHECK(std::all_of(zeros.begin(), zeros.end(), [](unsigned char c) { return c == 0; }));

  // Out of range: no time, error status.
  auto oor = host.do_read(bank.size_bytes() - 2, four, 4);
  SC_CHECK_EQ(oor.status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(oor.annotated, SC_ZERO_TIME);
  SC_CHECK_EQ(host.do_write(bank.size_bytes(), four, 1).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(host.do_write(~0ull - 1, four, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);

  // Byte enables are not supported.
  tlm::tlm_generic_payload gp;
  unsigned char be[4] = {0xff, 0, 0xff, 0};
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(0);
  gp.set_data_ptr(four);
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(be);
  gp.set_byte_enable_length(4);
  SC_CHECK_EQ(host.do_transport(gp).status, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);

  // Debug access: same bytes, no time.
  std::vector<unsigned char> dbg(4096);
  const sc_time t0 = sc_time_stamp();
  SC_CHECK_EQ(host.dbg_read(0x1000, dbg.data(), dbg.size()), 4096u);
  SC_CHECK(dbg == data);
  SC_CHECK_EQ(sc_time_stamp(), t0);
  SC_CHECK_EQ(bank.stats(Owner::host).bytes_written, 4096u + 4u);
}

void fpga_ownership(TestInitiator& host, SramBank& bank) {
  const auto before = demvp::test::pattern(256, 2);
  SC_CHECK(host.do_write(0x4000, before.data(), before.size()).ok());

  // The FPGA asks; the host still holds the bank, so the FPGA waits until the host releases.
  sc_time fpga_granted_at;
  sc_spawn([&] {
    bank.request(Owner::fpga);
    fpga_granted_at = sc_time_stamp();
  });
  wait(1, SC_US);
  SC_CHECK(bank.owner() == Owner::host);
  bank.release(Owner::host);
  wait(SC_ZERO_TIME);
  SC_CHECK(bank.owner() == Owner::fpga);
  SC_CHECK_EQ(fpga_granted_at, sc_time_stamp());
  wait(SC_ZERO_TIME);
  SC_CHECK_EQ(bank.s_owner.read(), 2);
  SC_CHECK_EQ(bank.stats(Owner::fpga).wait_time, sc_time(1, SC_US));
  SC_CHECK_EQ(bank.stats(Owner::fpga).grants, 1u);

  // Host access while the FPGA owns the bank: command error, memory unchanged, no time.
  const auto other = demvp::test::pattern(256, 3);
  auto w = host.do_write(0x4000, other.data(), other.size());
  SC_CHECK_EQ(w.status, tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK_EQ(w.annotated, SC_ZERO_TIME);
  std::vector<unsigned char> got(256, 0x5a);
  auto r = host.do_read(0x4000, got.data(), got.size());
  SC_CHECK_EQ(r.status, tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK(std::all_of(got.begin(), got.end(), [](unsigned char c) { return c == 0x5a; }));
  SC_CHECK(bank.dbg_read(0x4000, got.data(), got.size()));
  SC_CHECK(got == before);

  // FPGA side: word timing, counted, real bytes.
  SC_CHECK_EQ(bank.fpga_access(256, true), bank.access_time() * 64.0);
  SC_CHECK_EQ(bank.fpga_access(3, false), bank.access_time());
  SC_CHECK(bank.fpga_write(0x4000, other.data(), other.size()));
  SC_CHECK(bank.fpga_read(0x4000, got.data(), got.size()));
  SC_CHECK(got == other);
  SC_CHECK_EQ(bank.stats(Owner::fpga).bytes_written, 256u);
  SC_CHECK_EQ(bank.stats(Owner::fpga).bytes_read, 3u);

  // Without the copy: a range inside one 64 KiB page is read and written in place, one across
  // a page boundary through the buffer; the bytes are read()'s and write()'s, nothing counted.
  {
    const uint64_t page = SparseMemory::page_bytes;
    const auto a = demvp::test::pattern(300, 4);
    auto fill = [&](uint8_t* d) { std::copy(a.begin(), a.end(), d); };
    const SramBank::SideStats st0 = bank.stats(Owner::fpga);
    std::vector<uint8_t> buf;
    SC_CHECK(bank.fpga_write_with(3 * page + 100, a.size(), buf, fill));
    SC_CHECK(buf.empty());  // in place
    std::vector<unsigned char> back(a.size());
    SC_CHECK(bank.fpga_read(3 * page + 100, back.data(), back.size()));
    SC_CHECK(back == a);
    const uint8_t* v = bank.fpga_read_view(3 * page + 100, a.size(), buf);
    SC_CHECK(buf.empty());
    SC_CHECK(std::equal(a.begin(), a.end(), v));
    SC_CHECK(bank.fpga_write_with(6 * page - 150, a.size(), buf, fill));  // pages 5 and 6
    SC_CHECK_EQ(buf.size(), a.size());
    SC_CHECK(bank.dbg_read(6 * page - 150, back.data(), back.size()));
    SC_CHECK(back == a);
    buf.clear();
    v = bank.fpga_read_view(6 * page - 150, a.size(), buf);
    SC_CHECK(v == buf.data());
    SC_CHECK(std::equal(a.begin(), a.end(), v));
    v = bank.fpga_read_view(20 * page + 8, 64, buf);  // never written: zeros
    SC_CHECK(std::all_of(v, v + 64, [](uint8_t c) { return c == 0; }));
    SC_CHECK(bank.fpga_read_view(bank.size_bytes(), 0, buf) != nullptr);  // empty, at the end
    SC_CHECK_EQ(bank.stats(Owner::fpga).bytes_read, st0.bytes_read);
    SC_CHECK_EQ(bank.stats(Owner::fpga).bytes_written, st0.bytes_written);
  }

  // A request for a bank already held returns at once.
  const sc_time t0 = sc_time_stamp();
  bank.request(Owner::fpga);
  SC_CHECK_EQ(sc_time_stamp(), t0);

  // Misuse is reported (counted here instead of thrown) and changes nothing.
  const int errors0 = sc_report_handler::get_count(SramBank::msg_type);
  bank.release(Owner::host);                 // not the owner
  bank.fpga_access(4, false);                // still fine: the FPGA owns it
  SC_CHECK(bank.owner() == Owner::fpga);
  bank.release(Owner::fpga);
  wait(SC_ZERO_TIME);
  SC_CHECK(bank.owner() == Owner::none);
  SC_CHECK_EQ(bank.s_owner.read(), 0);
  bank.fpga_access(4, false);                // the FPGA no longer owns it
  SC_CHECK(!bank.fpga_read(0, got.data(), 4));
  {
    std::vector<uint8_t> buf(2, 0x77);
    SC_CHECK(bank.fpga_read_view(0, 4, buf) == buf.data());  // the buffer, as it was
    SC_CHECK_EQ(buf.size(), 4u);
    SC_CHECK_EQ(buf[0], 0x77);
    bool filled = false;
    SC_CHECK(!bank.fpga_write_with(0, 4, buf, [&](uint8_t* d) { filled = d == buf.data(); }));
    SC_CHECK(filled);
    SC_CHECK(bank.dbg_read(0, got.data(), 4));
    SC_CHECK(std::all_of(got.begin(), got.begin() + 4, [](unsigned char c) { return c == 0; }));
  }
  SC_CHECK_EQ(sc_report_handler::get_count(SramBank::msg_type) - errors0, 5);
  demvp::test::tally().expected_errors += 5;

  // Free bank: host request granted at once (and counted as a grant).
  bank.request(Owner::host);
  SC_CHECK_EQ(sc_time_stamp(), t0);
  SC_CHECK(bank.owner() == Owner::host);
  SC_CHECK_EQ(bank.stats(Owner::host).grants, 1u);
}

void contention(SramBank& bank) {
  constexpr int rounds = 100;
  std::vector<Grant> log;
  uint64_t next_seq = 0;
  int finished = 0;
  sc_time measured_wait[2];
  const uint64_t grants0[2] = {bank.stats(Owner::host).grants, bank.stats(Owner::fpga).grants};
  const sc_time waits0[2] = {bank.stats(Owner::host).wait_time, bank.stats(Owner::fpga).wait_time};
  int signal_mismatches = 0;
  sc_event all_done;

  // Each side holds the bank for longer than the other side's gap, so both are always waiting
  // when the other releases: the strongest test of fairness.
  auto side = [&](Owner who, sc_time hold, sc_time gap) {
    const int idx = who == Owner::host ? 0 : 1;
    for (int i = 0; i < rounds; ++i) {
      const uint64_t seq = next_seq++;
      const sc_time t0 = sc_time_stamp();
      bank.request(who);
      const sc_time waited = sc_time_stamp() - t0;
      measured_wait[idx] += waited;
      log.push_back({who, seq, waited});
      wait(hold);
      if (bank.s_owner.read() != static_cast<int>(who)) ++signal_mismatches;
      bank.release(who);
      wait(gap);
    }
    if (++finished == 2) all_done.notify();
  };
  sc_spawn([&] { side(Owner::host, sc_time(10, SC_NS), sc_time(1, SC_NS)); });
  sc_spawn([&] { side(Owner::fpga, sc_time(7, SC_NS), sc_time(2, SC_NS)); });
  wait(all_done);

  SC_CHECK_EQ(log.size(), 2u * rounds);
  int host_grants = 0;
  int alternations = 0;
  bool in_request_order = true;
  for (size_t i = 0; i < log.size(); ++i) {
    if (log[i].side == Owner::host) ++host_grants;
    if (i > 0 && log[i].side != log[i - 1].side) ++alternations;
    if (i > 0 && log[i].request_seq < log[i - 1].request_seq) in_request_order = false;
  }
  const int fpga_grants = static_cast<int>(log.size()) - host_grants;
  SC_CHECK(host_grants >= 0.4 * log.size());
  SC_CHECK(fpga_grants >= 0.4 * log.size());
  SC_CHECK_EQ(alternations, 2 * rounds - 1);  // strict alternation
  SC_CHECK(in_request_order);
  SC_CHECK_EQ(signal_mismatches, 0);
  // The bank's own counters agree with what the threads saw.
  const uint64_t host_transfers = bank.stats(Owner::host).grants - grants0[0];
  const uint64_t fpga_transfers = bank.stats(Owner::fpga).grants - grants0[1];
  SC_CHECK_EQ(fpga_transfers, static_cast<uint64_t>(rounds));
  SC_CHECK_EQ(host_transfers, static_cast<uint64_t>(rounds - 1));  // the first: already held
  SC_CHECK_EQ(bank.stats(Owner::host).wait_time - waits0[0], measured_wait[0]);
  SC_CHECK_EQ(bank.stats(Owner::fpga).wait_time - waits0[1], measured_wait[1]);
  SC_CHECK(measured_wait[0] > SC_ZERO_TIME);
  SC_CHECK(measured_wait[1] > SC_ZERO_TIME);
  std::printf("contention: host %d grants waited %s, fpga %d grants waited %s\n", host_grants,
              measured_wait[0].to_string().c_str(), fpga_grants, measured_wait[1].to_string().c_str());
}

// The store under the bank: pages allocated on first write only, and threads that read and
// write different pages of one memory at the same time (each allocating its pages as it goes)
// each see their own bytes.
void sparse_pages() {
  const uint64_t page = SparseMemory::page_bytes;
  SparseMemory mem(64 * page + 10);
  SC_CHECK_EQ(mem.pages_allocated(), 0u);
  uint8_t b[4] = {1, 2, 3, 4};
  mem.write(65 * page / 2, b, 4);  // the middle of page 32
  SC_CHECK_EQ(mem.pages_allocated(), 1u);
  mem.write(64 * page + 6, b, 4);  // the last, partial page
  SC_CHECK_EQ(mem.pages_allocated(), 2u);
  SC_CHECK(std::equal(b, b + 4, mem.view(64 * page + 6)));
  SC_CHECK(!SparseMemory::in_one_page(page - 2, 4));
  SC_CHECK(SparseMemory::in_one_page(page, page));
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&mem, t, page] {
      for (uint64_t p = static_cast<uint64_t>(t); p < 32; p += 2) {
        std::vector<uint8_t> v(page - 16, static_cast<uint8_t>(p));
        mem.write(p * page + 8, v.data(), v.size());
        std::vector<uint8_t> back(v.size());
        mem.read(p * page + 8, back.data(), back.size());
        if (back != v) throw std::runtime_error("page " + std::to_string(p));
      }
    });
  for (std::thread& t : threads) t.join();
  SC_CHECK_EQ(mem.pages_allocated(), 34u);
  for (uint64_t p = 0; p < 32; ++p) SC_CHECK_EQ(mem.view(p * page + 9)[0], static_cast<uint8_t>(p));
  SC_CHECK_EQ(mem.view(33 * page)[0], 0);
  // Discarding from page 5's byte 100 to page 8's byte 200: pages 6 and 7 are given back, the
  // parts of pages 5 and 8 read as zeros, the bytes around the range stay.
  SC_CHECK(mem.discard(5 * page + 100, 3 * page + 100));
  SC_CHECK_EQ(mem.pages_allocated(), 32u);
  SC_CHECK_EQ(mem.view(5 * page + 9)[0], 5);
  SC_CHECK_EQ(mem.view(5 * page + 100)[0], 0);
  SC_CHECK_EQ(mem.view(6 * page + 9)[0], 0);
  SC_CHECK_EQ(mem.view(7 * page + 9)[0], 0);
  SC_CHECK_EQ(mem.view(8 * page + 150)[0], 0);
  SC_CHECK_EQ(mem.view(8 * page + 300)[0], 8);
  SC_CHECK(!mem.discard(64 * page, 11));  // past the end: refused
}

}  // namespace

int sc_main(int, char*[]) {
  sparse_pages();
  demvp::test::count_errors_of(SramBank::msg_type);
  TestInitiator host("host");
  SramBank bank("bank");
  host.i_socket.bind(bank.t_host);

  bool finished = false;
  sc_spawn([&] {
    host_data_path(host, bank);
    fpga_ownership(host, bank);
    contention(bank);
    finished = true;
  });
  sc_start();
  SC_CHECK(finished);
  return demvp::test::finish("test_sram_bank");
}
