// The board's register file (sc_models/modules/register_file.hpp; section 4.1's control, status
// and bank arbitration registers, section 4.3.9's start, status and column counts): every
// readable row of the map (sc_models/modules/board_registers.hpp) at its declared reset value;
// every register written and read through a TLM socket, with the exact response status and
// latency (one fast-clock cycle per word of its own registers, the control unit's time for the
// forwarded block), errors for reserved and out-of-range offsets, wrong directions, unaligned,
// byte-enabled and streaming accesses; the interrupt causes (done, first and last column written
// back, a queued bank grant, a DMA job's end) on the interrupt line, cleared by writing 1; a bank
// request queued behind the FPGA; DMA jobs in both directions programmed through the registers.
#include "register_bench.hpp"

using namespace sc_core;
using namespace demvp::test::register_bench;
using demvp::sc::Owner;
using demvp::test::TestInitiator;

namespace {

void reset_values(Bench& b) {
  SC_CHECK_EQ(b.rf->window_bytes(), 0x1000u);
  SC_CHECK_EQ(regs::window_bytes(600), 0x2000u);  // 0x100 + 600 x 8 bytes
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
  SC_CHECK_EQ(rd(b, regs::kIrqEnable), regs::kIrqDone);
  SC_CHECK_EQ(rd(b, regs::kDoneCyclesLo), 0u);
  SC_CHECK_EQ(rd(b, regs::kDoneCyclesHi), 0u);
  SC_CHECK_EQ(rd(b, regs::kColumns), static_cast<uint32_t>(kColumns));
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 3u);  // the banks start as the host's
  SC_CHECK_EQ(rd(b, regs::kDmaStatus), 0u);
  SC_CHECK_EQ(rd(b, regs::kDmaDone), 0u);
  for (uint64_t a : {regs::kDmaPciLo.offset, regs::kDmaPciHi.offset, regs::kDmaLocalLo.offset, regs::kDmaLocalHi.offset,
                     regs::kDmaLength.offset, regs::kDmaCtrl.offset})
    SC_CHECK_EQ(rd(b, a), 0u);
  // Every readable row of the map reads its declared reset value (every element of an array);
  // the rows whose value depends on the board, what the bench's board has.
  int rows = 0;
  for (const regs::RegSpec& r : regs::kMap) {
    if (r.block != regs::Block::register_file || !regs::readable(r.access)) continue;
    ++rows;
    for (int k = 0; k < (r.is_array() ? kColumns : 1); ++k) {
      const uint32_t v = rd(b, r.at(static_cast<uint64_t>(k)));
      if (!r.reset_note) SC_CHECK_EQ(v, r.reset);
      else if (&r == &regs::kColumns) SC_CHECK_EQ(v, static_cast<uint32_t>(kColumns));
      else if (&r == &regs::kBankGrant) SC_CHECK_EQ(v, 3u);
      else if (&r == &regs::kColumnRecords) SC_CHECK_EQ(v, static_cast<uint32_t>(10 + k));
      else SC_CHECK(!"a reset note this test does not know");
    }
  }
  SC_CHECK_EQ(rows, 16);
  SC_CHECK(!b.irq.read());
}

void forwarded(Bench& b) {
  // The control unit's block goes through unchanged, in its own time (no cycle added here).
  wr(b, regs::kSteps, 7, tlm::TLM_OK_RESPONSE, sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.last_address, regs::kSteps.offset);
  SC_CHECK_EQ(b.control.last_value, 7u);
  wr(b, regs::kCtrl, 1, tlm::TLM_OK_RESPONSE, sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.last_address, regs::kCtrl.offset);
  uint32_t v = 0;
  const TestInitiator::Result r = b.cpu.do_read(regs::kStep.offset, &v, 4);
  SC_CHECK(r.ok());
  SC_CHECK_EQ(r.annotated, sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.last_address, regs::kStep.offset);
  SC_CHECK_EQ(b.control.accesses, 3u);
  // Its own errors come back: an 8-byte access.
  uint32_t two[2] = {};
  SC_CHECK_EQ(b.cpu.do_read(regs::kCtrl.offset, two, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

void read_write(Bench& b) {
  const std::pair<uint64_t, uint32_t> rw[] = {
      {regs::kIrqEnable.offset, 0x0003'0f0fu}, {regs::kDmaPciLo.offset, 0x1234'5678u}, {regs::kDmaPciHi.offset, 0x1u},
      {regs::kDmaLocalLo.offset, 0x0001'0100u}, {regs::kDmaLocalHi.offset, 0x2u}, {regs::kDmaLength.offset, 4096u},
      {regs::kDmaCtrl.offset, regs::kDmaToPci}};  // no start bit: nothing queued
  for (const auto& [a, v] : rw) {
    wr(b, a, v);
    SC_CHECK_EQ(rd(b, a), v);
  }
  SC_CHECK_EQ(b.dma.jobs_done(), 0u);
  SC_CHECK(!b.dma.busy());
  // Read-only registers refuse writes; write-only ones refuse reads; nothing changes.
  for (uint64_t a : {regs::kDoneCyclesLo.offset, regs::kDoneCyclesHi.offset, regs::kColumns.offset, regs::kBankGrant.offset,
                     regs::kDmaStatus.offset, regs::kDmaDone.offset, regs::kColumnRecords.offset, regs::kColumnStored.offset})
    wr(b, a, 1, tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK_EQ(rd(b, regs::kColumns), static_cast<uint32_t>(kColumns));
  rd(b, regs::kBankRequest, tlm::TLM_COMMAND_ERROR_RESPONSE);
  rd(b, regs::kBankRelease, tlm::TLM_COMMAND_ERROR_RESPONSE);
  // Reserved offsets, one past the column table, unaligned and short accesses.
  for (uint64_t a : {uint64_t{0x050}, uint64_t{0x0FC}, regs::kColumnRecords.at(kColumns),
                     uint64_t{0x0FFC}, uint64_t{0x1000}}) {
    rd(b, a, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    wr(b, a, 0, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  }
  rd(b, regs::kIrqEnable.offset + 2, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  uint16_t half = 0;
  SC_CHECK_EQ(b.cpu.do_read(regs::kIrqEnable.offset, &half, 2).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  uint32_t two[2] = {};
  SC_CHECK_EQ(b.cpu.do_read(regs::kDmaDone.offset, two, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);  // into reserved
  // A byte-enabled and a streaming access.
  uint32_t v = 0;
  unsigned char be[4] = {0xff, 0, 0xff, 0};
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(regs::kIrqEnable.offset);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(be);
  gp.set_byte_enable_length(4);
  SC_CHECK_EQ(b.cpu.do_transport(gp).status, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_byte_enable_length(0);
  gp.set_address(regs::kDoneCyclesLo.offset);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(two));
  gp.set_data_length(8);
  gp.set_streaming_width(4);
  SC_CHECK_EQ(b.cpu.do_transport(gp).status, tlm::TLM_BURST_ERROR_RESPONSE);
  // The debug interface: no time.
  const sc_time t0 = sc_time_stamp();
  SC_CHECK_EQ(b.cpu.dbg_read(regs::kColumns.offset, &v, 4), 4u);
  SC_CHECK_EQ(v, static_cast<uint32_t>(kColumns));
  SC_CHECK_EQ(b.cpu.dbg_read(uint64_t{0x050}, &v, 4), 0u);
  SC_CHECK_EQ(sc_time_stamp(), t0);
  wr(b, regs::kIrqEnable, regs::kIrqDone);
}

void column_table(Bench& b) {
  uint32_t t[2 * kColumns] = {};
  TestInitiator::Result r = b.cpu.do_read(regs::kColumnRecords.offset, t, sizeof t);
  SC_CHECK(r.ok());
  SC_CHECK_EQ(r.annotated, cycle * static_cast<double>(2 * kColumns));  // a cycle per word
  for (int k = 0; k < kColumns; ++k) {
    SC_CHECK_EQ(t[2 * k], static_cast<uint32_t>(10 + k));
    SC_CHECK_EQ(t[2 * k + 1], 0u);  // never written back
  }
  b.stored[1] = 4;  // written back in step 4 (from 0): the entry counts from 1
  SC_CHECK_EQ(rd(b, regs::kColumnStored.at(1)), 5u);
}

void done_interrupt(Bench& b) {
  wait(sc_time(1, SC_US) + sc_time(7, SC_NS));
  const uint64_t cycles = sc_time_stamp().value() / cycle.value();
  b.done.write(true);
  settle();
  SC_CHECK(b.irq.read());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), regs::kIrqDone);
  uint32_t c[2] = {};
  SC_CHECK(b.cpu.do_read(regs::kDoneCyclesLo.offset, c, 8).ok());
  SC_CHECK_EQ((static_cast<uint64_t>(c[1]) << 32) | c[0], cycles);
  // Clearing the done cause is the control unit's acknowledge: its control register, bit 1.
  const uint64_t n = b.control.accesses;
  wr(b, regs::kIrqStatus, regs::kIrqDone, tlm::TLM_OK_RESPONSE, cycle + sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.accesses, n + 1);
  SC_CHECK_EQ(b.control.last_address, regs::kCtrl.offset);
  SC_CHECK_EQ(b.control.last_value, 2u);
  b.done.write(false);  // as the control unit drops its line
  settle();
  SC_CHECK(!b.irq.read());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
}

void stored_interrupts(Bench& b) {
  // Latched whether enabled or not; the line only when enabled.
  b.stored[0] = 0;
  b.stored_event.notify();
  settle();
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), regs::kIrqFirstStored);
  SC_CHECK(!b.irq.read());
  wr(b, regs::kIrqEnable, regs::kIrqDone | regs::kIrqFirstStored | regs::kIrqLastStored);
  settle();
  SC_CHECK(b.irq.read());
  wr(b, regs::kIrqStatus, regs::kIrqFirstStored);
  settle();
  SC_CHECK(!b.irq.read());
  b.stored[1] = 0;  // a middle column: no cause
  b.stored_event.notify();
  settle();
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
  b.stored[2] = 0;
  b.stored_event.notify();
  settle();
  SC_CHECK(b.irq.read());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), regs::kIrqLastStored);
  wr(b, regs::kIrqStatus, regs::kIrqLastStored);
  b.stored_event.notify();  // the same write-back step again: nothing new
  settle();
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
  SC_CHECK(!b.irq.read());
}

void bank_handshake(Bench& b) {
  wr(b, regs::kIrqEnable, regs::kIrqDone | regs::irq_bank(0) | regs::irq_bank(1));
  wr(b, regs::kBankRelease, 2u);
  SC_CHECK(b.bank[1].owner() == Owner::none);
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 1u);
  b.bank[1].request(Owner::fpga);
  wr(b, regs::kBankRequest, 2u);  // queued behind the FPGA
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 1u);
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
  SC_CHECK(!b.irq.read());
  b.bank[1].release(Owner::fpga);
  settle();
  SC_CHECK(b.bank[1].owner() == Owner::host);
  SC_CHECK(b.irq.read());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), regs::irq_bank(1));
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 3u);
  wr(b, regs::kIrqStatus, regs::irq_bank(1));
  settle();
  SC_CHECK(!b.irq.read());
  // A request for a bank the host holds, a release of one it does not: no change, no cause.
  wr(b, regs::kBankRequest, 1u);
  wr(b, regs::kBankRelease, 1u);
  wr(b, regs::kBankRelease, 1u);
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 2u);
  wr(b, regs::kBankRequest, 1u);  // free: granted at once, no interrupt
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 3u);
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
}

void dma_jobs(Bench& b) {
  wr(b, regs::kIrqEnable, regs::kIrqDone | regs::kIrqDma);
  const auto data = demvp::test::pattern(64, 7);
  SC_CHECK(b.hm.dbg_write(0x4000, data.data(), data.size()));
  // PCI -> bank 1 at offset 256.
  wr(b, regs::kDmaPciLo, 0x4000);
  wr(b, regs::kDmaPciHi, 0);
  wr(b, regs::kDmaLocalLo, static_cast<uint32_t>(kBankBytes + 256));
  wr(b, regs::kDmaLocalHi, 0);
  wr(b, regs::kDmaLength, 64);
  wr(b, regs::kDmaCtrl, regs::kDmaStart | regs::kDmaIrq);
  SC_CHECK_EQ(rd(b, regs::kDmaStatus), 1u);  // busy
  while (!b.irq.read()) wait(b.irq.value_changed_event());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), regs::kIrqDma);
  SC_CHECK_EQ(rd(b, regs::kDmaDone), 1u);
  SC_CHECK_EQ(rd(b, regs::kDmaStatus), 0u);
  std::vector<unsigned char> got(64);
  SC_CHECK(b.bank[1].dbg_read(256, got.data(), 64));
  SC_CHECK(got == data);
  wr(b, regs::kIrqStatus, regs::kIrqDma);
  // Bank 1 -> PCI, without the interrupt bit: no cause at its end.
  wr(b, regs::kDmaPciLo, 0x8000);
  wr(b, regs::kDmaCtrl, regs::kDmaStart | regs::kDmaToPci);
  while (b.dma.busy()) wait(b.dma.done_event());
  settle();
  SC_CHECK_EQ(rd(b, regs::kDmaDone), 2u);
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), 0u);
  SC_CHECK(!b.irq.read());
  std::fill(got.begin(), got.end(), 0);
  SC_CHECK(b.hm.dbg_read(0x8000, got.data(), 64));
  SC_CHECK(got == data);
  // A local address past the banks: the job fails, the status says so.
  wr(b, regs::kDmaLocalLo, static_cast<uint32_t>(5 * kBankBytes));
  wr(b, regs::kDmaCtrl, regs::kDmaStart | regs::kDmaIrq);
  while (!b.irq.read()) wait(b.irq.value_changed_event());
  SC_CHECK_EQ(rd(b, regs::kDmaDone), 3u);
  SC_CHECK_EQ(rd(b, regs::kDmaStatus), 2u);  // the last job failed
}

}  // namespace

int sc_main(int, char*[]) {
  sc_report_handler::set_actions(DmaEngine::msg_type, SC_WARNING, SC_DO_NOTHING);
  Bench b;
  bool finished = false;
  sc_spawn([&] {
    reset_values(b);
    forwarded(b);
    read_write(b);
    column_table(b);
    done_interrupt(b);
    stored_interrupts(b);
    bank_handshake(b);
    dma_jobs(b);
    finished = true;
  });
  sc_start();
  SC_CHECK(finished);
  return demvp::test::finish("test_register_file");
}
