// The board's register file (sc_models/modules/register_file.hpp; section 4.1's control, status
// and bank arbitration registers, section 4.3.9's start, status and column counts): every
// register written and read through a TLM socket, with the exact response status and latency
// (one fast-clock cycle per word of its own registers, the control unit's time for the forwarded
// block), errors for reserved and out-of-range offsets, wrong directions, unaligned, byte-enabled
// and streaming accesses; the interrupt causes (done, first and last column written back, a
// queued bank grant, a DMA job's end) on the interrupt line; a bank request queued behind the
// FPGA; DMA jobs in both directions programmed through the registers.
#include "sc_test_main.hpp"

#include "modules/board_registers.hpp"
#include "modules/dma_engine.hpp"
#include "modules/host_memory.hpp"
#include "modules/pci_bus.hpp"
#include "modules/register_file.hpp"
#include "modules/sram_bank.hpp"

#include <tlm_utils/simple_target_socket.h>

using namespace sc_core;
using demvp::sc::DmaEngine;
using demvp::sc::HostMemory;
using demvp::sc::Owner;
using demvp::sc::PciBus;
using demvp::sc::RegisterFile;
using demvp::sc::SramBank;
using demvp::test::TestInitiator;
namespace regs = demvp::sc::regs;

namespace {

constexpr double kClock = 30e6;
constexpr uint64_t kBankBytes = 64 * 1024;
constexpr int kColumns = 3;

// Stands in for the control unit's register target: records the last access, takes 100 ns.
struct ControlStub : sc_module {
  tlm_utils::simple_target_socket<ControlStub> t_regs{"t_regs"};
  uint64_t accesses = 0, last_address = ~0ull;
  uint32_t last_value = 0;
  explicit ControlStub(sc_module_name n) : sc_module(n) {
    t_regs.register_b_transport(this, &ControlStub::b_transport);
    t_regs.register_transport_dbg(this, &ControlStub::transport_dbg);
  }
  void b_transport(tlm::tlm_generic_payload& gp, sc_time& delay) {
    delay += sc_time(100, SC_NS);
    transport_dbg(gp);
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& gp) {
    if (gp.get_data_length() != 4) {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return 0;
    }
    ++accesses;
    last_address = gp.get_address();
    if (gp.is_write()) std::memcpy(&last_value, gp.get_data_ptr(), 4);
    else std::memcpy(gp.get_data_ptr(), &last_value, 4);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return 4;
  }
};

struct Bench {
  PciBus bus{"bus"};
  HostMemory hm{"hm", 1 << 20};
  sc_vector<SramBank> bank;
  DmaEngine dma{"dma"};
  ControlStub control{"control"};
  TestInitiator cpu{"cpu"};
  sc_vector<TestInitiator> bridge_side{"bridge_side", 2};  // the banks' PCI side, unused here
  sc_signal<bool> done{"done", false}, irq{"irq", false};
  int64_t stored[kColumns] = {-1, -1, -1};
  sc_event stored_event;
  std::unique_ptr<RegisterFile> rf;

  Bench() : bank("bank", 2, [](const char* n, size_t) { return new SramBank(n, kBankBytes); }) {
    dma.bind_bank(0, bank[0]);
    dma.bind_bank(1, bank[1]);
    for (int i = 0; i < 2; ++i) bridge_side[i].i_socket.bind(bank[i].t_host);
    dma.i_pci.bind(bus.t_masters);
    bus.i_targets.bind(hm.t_pci);
    bus.map(0, 0, 1 << 20);
    RegisterFile::Sources s;
    s.dma = &dma;
    s.banks = {&bank[0], &bank[1]};
    s.columns = kColumns;
    s.records = [](int k) { return 10 + k; };
    s.stored_in_step = [this](int k) { return stored[k]; };
    s.stored_event = &stored_event;
    rf = std::make_unique<RegisterFile>("registers", kClock, std::move(s));
    cpu.i_socket.bind(rf->t_regs);
    rf->i_control.bind(control.t_regs);
    rf->done_i(done);
    rf->irq_o(irq);
  }
};

const sc_time cycle = sc_time(1.0 / kClock, SC_SEC);

// One register read: the value, after checking the status and the latency (`words` cycles).
uint32_t rd(Bench& b, uint64_t a, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE) {
  uint32_t v = 0xdeadbeef;
  const TestInitiator::Result r = b.cpu.do_read(a, &v, 4);
  SC_CHECK_EQ(r.status, want);
  SC_CHECK_EQ(r.annotated, want == tlm::TLM_OK_RESPONSE ? cycle : SC_ZERO_TIME);
  SC_CHECK_EQ(r.elapsed, r.annotated);
  return v;
}

void wr(Bench& b, uint64_t a, uint32_t v, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE,
        sc_time latency = cycle) {
  const TestInitiator::Result r = b.cpu.do_write(a, &v, 4);
  SC_CHECK_EQ(r.status, want);
  SC_CHECK_EQ(r.annotated, want == tlm::TLM_OK_RESPONSE ? latency : SC_ZERO_TIME);
  SC_CHECK_EQ(r.elapsed, r.annotated);
}

void settle() { wait(SC_ZERO_TIME), wait(SC_ZERO_TIME), wait(SC_ZERO_TIME); }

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
  for (uint64_t a : {regs::kDmaPciLo, regs::kDmaPciHi, regs::kDmaLocalLo, regs::kDmaLocalHi,
                     regs::kDmaLength, regs::kDmaCtrl})
    SC_CHECK_EQ(rd(b, a), 0u);
  SC_CHECK(!b.irq.read());
}

void forwarded(Bench& b) {
  // The control unit's block goes through unchanged, in its own time (no cycle added here).
  wr(b, regs::kSteps, 7, tlm::TLM_OK_RESPONSE, sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.last_address, regs::kSteps);
  SC_CHECK_EQ(b.control.last_value, 7u);
  wr(b, regs::kCtrl, 1, tlm::TLM_OK_RESPONSE, sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.last_address, regs::kCtrl);
  uint32_t v = 0;
  const TestInitiator::Result r = b.cpu.do_read(regs::kStep, &v, 4);
  SC_CHECK(r.ok());
  SC_CHECK_EQ(r.annotated, sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.last_address, regs::kStep);
  SC_CHECK_EQ(b.control.accesses, 3u);
  // Its own errors come back: an 8-byte access.
  uint32_t two[2] = {};
  SC_CHECK_EQ(b.cpu.do_read(regs::kCtrl, two, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

void read_write(Bench& b) {
  const std::pair<uint64_t, uint32_t> rw[] = {
      {regs::kIrqEnable, 0x0003'0f0fu}, {regs::kDmaPciLo, 0x1234'5678u}, {regs::kDmaPciHi, 0x1u},
      {regs::kDmaLocalLo, 0x0001'0100u}, {regs::kDmaLocalHi, 0x2u}, {regs::kDmaLength, 4096u},
      {regs::kDmaCtrl, regs::kDmaToPci}};  // no start bit: nothing queued
  for (const auto& [a, v] : rw) {
    wr(b, a, v);
    SC_CHECK_EQ(rd(b, a), v);
  }
  SC_CHECK_EQ(b.dma.jobs_done(), 0u);
  SC_CHECK(!b.dma.busy());
  // Read-only registers refuse writes; write-only ones refuse reads; nothing changes.
  for (uint64_t a : {regs::kDoneCyclesLo, regs::kDoneCyclesHi, regs::kColumns, regs::kBankGrant,
                     regs::kDmaStatus, regs::kDmaDone, regs::kColumnBase, regs::kColumnBase + 4})
    wr(b, a, 1, tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK_EQ(rd(b, regs::kColumns), static_cast<uint32_t>(kColumns));
  rd(b, regs::kBankRequest, tlm::TLM_COMMAND_ERROR_RESPONSE);
  rd(b, regs::kBankRelease, tlm::TLM_COMMAND_ERROR_RESPONSE);
  // Reserved offsets, one past the column table, unaligned and short accesses.
  for (uint64_t a : {regs::kOwnEnd, uint64_t{0x0FC}, regs::kColumnBase + regs::kColumnStride * kColumns,
                     uint64_t{0x0FFC}, uint64_t{0x1000}}) {
    rd(b, a, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    wr(b, a, 0, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  }
  rd(b, regs::kIrqEnable + 2, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  uint16_t half = 0;
  SC_CHECK_EQ(b.cpu.do_read(regs::kIrqEnable, &half, 2).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  uint32_t two[2] = {};
  SC_CHECK_EQ(b.cpu.do_read(regs::kDmaDone, two, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);  // into reserved
  // A byte-enabled and a streaming access.
  uint32_t v = 0;
  unsigned char be[4] = {0xff, 0, 0xff, 0};
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(regs::kIrqEnable);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(be);
  gp.set_byte_enable_length(4);
  SC_CHECK_EQ(b.cpu.do_transport(gp).status, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_byte_enable_length(0);
  gp.set_address(regs::kDoneCyclesLo);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(two));
  gp.set_data_length(8);
  gp.set_streaming_width(4);
  SC_CHECK_EQ(b.cpu.do_transport(gp).status, tlm::TLM_BURST_ERROR_RESPONSE);
  // The debug interface: no time.
  const sc_time t0 = sc_time_stamp();
  SC_CHECK_EQ(b.cpu.dbg_read(regs::kColumns, &v, 4), 4u);
  SC_CHECK_EQ(v, static_cast<uint32_t>(kColumns));
  SC_CHECK_EQ(b.cpu.dbg_read(regs::kOwnEnd, &v, 4), 0u);
  SC_CHECK_EQ(sc_time_stamp(), t0);
  wr(b, regs::kIrqEnable, regs::kIrqDone);
}

void column_table(Bench& b) {
  uint32_t t[2 * kColumns] = {};
  TestInitiator::Result r = b.cpu.do_read(regs::kColumnBase, t, sizeof t);
  SC_CHECK(r.ok());
  SC_CHECK_EQ(r.annotated, cycle * static_cast<double>(2 * kColumns));  // a cycle per word
  for (int k = 0; k < kColumns; ++k) {
    SC_CHECK_EQ(t[2 * k], static_cast<uint32_t>(10 + k));
    SC_CHECK_EQ(t[2 * k + 1], 0u);  // never written back
  }
  b.stored[1] = 4;  // written back in step 4 (from 0): the entry counts from 1
  SC_CHECK_EQ(rd(b, regs::kColumnBase + regs::kColumnStride + 4), 5u);
}

void done_interrupt(Bench& b) {
  wait(sc_time(1, SC_US) + sc_time(7, SC_NS));
  const uint64_t cycles = sc_time_stamp().value() / cycle.value();
  b.done.write(true);
  settle();
  SC_CHECK(b.irq.read());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), regs::kIrqDone);
  uint32_t c[2] = {};
  SC_CHECK(b.cpu.do_read(regs::kDoneCyclesLo, c, 8).ok());
  SC_CHECK_EQ((static_cast<uint64_t>(c[1]) << 32) | c[0], cycles);
  // Clearing the done cause is the control unit's acknowledge: its control register, bit 1.
  const uint64_t n = b.control.accesses;
  wr(b, regs::kIrqStatus, regs::kIrqDone, tlm::TLM_OK_RESPONSE, cycle + sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.accesses, n + 1);
  SC_CHECK_EQ(b.control.last_address, regs::kCtrl);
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
