// Debug access to the board's registers (transport_dbg; sc_models/modules/reg.hpp,
// docs/architecture.md, "How the host reaches a board") on the models themselves: no simulated
// time, and no side effect. A debug read returns what a timed read would and clears nothing; a
// debug write sets the value of a register whose write only stores (STEPS, the DMA descriptor)
// and is refused whole for any other: it never starts the FSM, acknowledges or clears the
// interrupt, enables a cause, requests or releases a bank or queues a DMA job. The same writes,
// timed, do act. Without an argument: the register file (tests/sc/register_bench.hpp); with
// "control_unit": the control unit on the FPGA of tests/sc/fpga_bench.hpp, its reset values
// and a run started with the step count a debug write set.
#include "fpga_bench.hpp"
#include "register_bench.hpp"

using namespace sc_core;
namespace regs = demvp::sc::regs;
using demvp::sc::Owner;
using demvp::test::TestInitiator;
using demvp::Assembly;
using demvp::Config;

namespace {

// A debug write of `words` at `a` that must be refused.
void refused(TestInitiator& cpu, uint64_t a, std::vector<uint32_t> words) {
  const sc_time t0 = sc_time_stamp();
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(a);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(words.data()));
  gp.set_data_length(static_cast<unsigned>(4 * words.size()));
  gp.set_streaming_width(static_cast<unsigned>(4 * words.size()));
  gp.set_byte_enable_ptr(nullptr);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  SC_CHECK_EQ(cpu.i_socket->transport_dbg(gp), 0u);
  SC_CHECK_EQ(gp.get_response_status(), tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK_EQ(sc_time_stamp(), t0);
}

uint32_t dbg_read(TestInitiator& cpu, uint64_t a) {
  uint32_t v = 0xdeadbeef;
  SC_CHECK_EQ(cpu.dbg_read(a, &v, 4), 4u);
  return v;
}

// ---- The register file --------------------------------------------------------------------

void register_file(demvp::test::register_bench::Bench& b) {
  using demvp::test::register_bench::rd;
  using demvp::test::register_bench::settle;
  using demvp::test::register_bench::wr;
  const uint32_t latched = regs::kIrqDone | regs::kIrqFirstStored;
  b.done.write(true);
  b.stored[0] = 0;
  b.stored_event.notify();
  settle();
  SC_CHECK(b.irq.read());  // IRQ_ENABLE's reset value enables the done cause
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), latched);
  const uint64_t control_accesses = b.control.accesses;

  // Reads clear nothing.
  const sc_time t0 = sc_time_stamp();
  for (int i = 0; i < 3; ++i) SC_CHECK_EQ(dbg_read(b.cpu, regs::kIrqStatus.offset), latched);
  SC_CHECK_EQ(sc_time_stamp(), t0);
  // No cause is cleared and the control unit is not acknowledged; no cause is enabled or
  // disabled.
  refused(b.cpu, regs::kIrqStatus.offset, {~0u});
  refused(b.cpu, regs::kIrqEnable.offset, {0u});
  refused(b.cpu, regs::kIrqStatus.offset, {latched, 0u});  // both, in one access
  settle();
  SC_CHECK(b.irq.read());
  SC_CHECK_EQ(rd(b, regs::kIrqStatus), latched);
  SC_CHECK_EQ(rd(b, regs::kIrqEnable), regs::kIrqDone);
  SC_CHECK_EQ(b.control.accesses, control_accesses);

  // No bank is released or requested.
  refused(b.cpu, regs::kBankRelease.offset, {3u});
  SC_CHECK(b.bank[0].owner() == Owner::host && b.bank[1].owner() == Owner::host);
  wr(b, regs::kIrqEnable, regs::kIrqDone | regs::irq_bank(1));
  wr(b, regs::kBankRelease, 2u);
  b.bank[1].request(Owner::fpga);
  refused(b.cpu, regs::kBankRequest.offset, {2u});
  b.bank[1].release(Owner::fpga);
  settle();
  SC_CHECK(b.bank[1].owner() == Owner::none);  // nobody queued for it
  SC_CHECK_EQ(rd(b, regs::kIrqStatus) & regs::irq_bank(1), 0u);
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 1u);
  wr(b, regs::kBankRequest, 2u);  // timed: free, granted at once
  SC_CHECK_EQ(rd(b, regs::kBankGrant), 3u);

  // The DMA descriptor takes debug writes (five words in one); DMA_CTRL does not, alone or
  // with a descriptor word, and no job is queued.
  uint32_t dsc[5] = {0x4000, 0, static_cast<uint32_t>(demvp::test::register_bench::kBankBytes + 256), 0, 64};
  SC_CHECK_EQ(b.cpu.dbg_write(regs::kDmaPciLo.offset, dsc, sizeof dsc), static_cast<unsigned>(sizeof dsc));
  const regs::RegSpec* desc[5] = {&regs::kDmaPciLo, &regs::kDmaPciHi, &regs::kDmaLocalLo, &regs::kDmaLocalHi,
                                  &regs::kDmaLength};
  for (int i = 0; i < 5; ++i) SC_CHECK_EQ(rd(b, *desc[i]), dsc[i]);
  refused(b.cpu, regs::kDmaCtrl.offset, {regs::kDmaStart | regs::kDmaIrq});
  refused(b.cpu, regs::kDmaLength.offset, {128u, regs::kDmaStart});
  wait(sc_time(10, SC_US));
  SC_CHECK(!b.dma.busy());
  SC_CHECK_EQ(b.dma.jobs_done(), 0u);
  SC_CHECK_EQ(rd(b, regs::kDmaLength), 64u);
  SC_CHECK_EQ(rd(b, regs::kDmaCtrl), 0u);
  SC_CHECK_EQ(rd(b, regs::kDmaDone), 0u);
  // Read-only registers refuse debug writes too.
  refused(b.cpu, regs::kDmaDone.offset, {5u});
  refused(b.cpu, regs::kColumnStored.offset, {5u});

  // The same writes, timed, act: the descriptor the debug writes set is the job's.
  wr(b, regs::kIrqEnable, regs::kIrqDone | regs::kIrqDma);
  wr(b, regs::kDmaCtrl, regs::kDmaStart);
  SC_CHECK(b.dma.busy());
  while (b.dma.busy()) wait(b.dma.done_event());
  SC_CHECK_EQ(rd(b, regs::kDmaDone), 1u);
  SC_CHECK_EQ(rd(b, regs::kDmaStatus), 0u);
  wr(b, regs::kIrqStatus, regs::kIrqDone, tlm::TLM_OK_RESPONSE, demvp::test::register_bench::cycle + sc_time(100, SC_NS));
  SC_CHECK_EQ(b.control.accesses, control_accesses + 1);  // the acknowledge
  SC_CHECK_EQ(b.control.last_value, regs::kCtrlAck);
}

// ---- The control unit ---------------------------------------------------------------------

struct ControlBench : demvp::test::FpgaBench {
  SC_HAS_PROCESS(ControlBench);
  ControlBench(sc_module_name n, const Config& cfg, demvp::hw::ColumnEngine& e) : FpgaBench(n, cfg, e, 2) {
    SC_THREAD(run);
  }
  // The test initiator on the control unit's register socket.
  TestInitiator& cpu() { return FpgaBench::regs; }
  uint32_t timed_read(const regs::RegSpec& r) {
    uint32_t v = 0xdeadbeef;
    const TestInitiator::Result x = cpu().do_read(r.offset, &v, 4);
    SC_CHECK(x.ok());
    SC_CHECK_EQ(x.annotated, cu->period());
    return v;
  }
  void timed_write(const regs::RegSpec& r, uint32_t v) { SC_CHECK(cpu().do_write(r.offset, &v, 4).ok()); }
  void run() {
    // Reset values, every row of the block.
    int rows = 0;
    for (const regs::RegSpec& r : regs::kMap) {
      if (r.block != regs::Block::control_unit) continue;
      ++rows;
      SC_CHECK_EQ(timed_read(r), r.reset & r.read_mask);
    }
    SC_CHECK_EQ(rows, 4);
    SC_CHECK_EQ(timed_read(regs::kSteps), 1u);
    for (auto& b : bank) b->release(demvp::sc::Owner::host);
    // A debug write of the start bit starts nothing.
    refused(cpu(), regs::kCtrl.offset, {regs::kCtrlStart});
    refused(cpu(), regs::kCtrl.offset, {regs::kCtrlStart | regs::kCtrlAck});
    wait(sc_time(50, SC_US));
    SC_CHECK(cu->state() == demvp::sc::ControlUnit::State::idle);
    SC_CHECK_EQ(cu->steps_done(), 0);
    SC_CHECK(!irq.read());
    SC_CHECK_EQ(dbg_read(cpu(), regs::kStatus.offset), 0u);
    // A debug write of STEPS sets it; the next timed start runs that many steps.
    const uint32_t two = 2;
    SC_CHECK_EQ(cpu().dbg_write(regs::kSteps.offset, &two, 4), 4u);
    SC_CHECK_EQ(dbg_read(cpu(), regs::kSteps.offset), 2u);
    SC_CHECK_EQ(timed_read(regs::kSteps), 2u);
    SC_CHECK(cu->state() == demvp::sc::ControlUnit::State::idle);
    timed_write(regs::kCtrl, regs::kCtrlStart);
    while (!irq.read()) wait(irq.value_changed_event());
    SC_CHECK_EQ(cu->steps_done(), 2);
    // Done: a debug write of the acknowledge leaves the interrupt up; debug reads change
    // nothing; a debug start does not start another run.
    refused(cpu(), regs::kCtrl.offset, {regs::kCtrlAck});
    refused(cpu(), regs::kCtrl.offset, {regs::kCtrlStart});
    refused(cpu(), regs::kStatus.offset, {0u});
    refused(cpu(), regs::kStep.offset, {0u});
    for (int i = 0; i < 3; ++i) {
      SC_CHECK_EQ(dbg_read(cpu(), regs::kStatus.offset), regs::kStatusDone);
      SC_CHECK_EQ(dbg_read(cpu(), regs::kStep.offset), 2u);
      SC_CHECK_EQ(dbg_read(cpu(), regs::kCtrl.offset), 0u);
    }
    wait(sc_time(50, SC_US));
    SC_CHECK(irq.read());
    SC_CHECK(cu->state() == demvp::sc::ControlUnit::State::done);
    SC_CHECK_EQ(cu->steps_done(), 2);
    // More than a word is refused on the debug path as on the timed one.
    uint32_t w2[2] = {};
    SC_CHECK_EQ(cpu().dbg_read(regs::kSteps.offset, w2, 8), 0u);
    // The acknowledge, timed, drops the interrupt.
    timed_write(regs::kCtrl, regs::kCtrlAck);
    wait(SC_ZERO_TIME);
    wait(SC_ZERO_TIME);
    SC_CHECK(!irq.read());
    SC_CHECK_EQ(timed_read(regs::kStatus), regs::kStatusDone);
    finished = true;
  }
  bool finished = false;
};

}  // namespace

int sc_main(int argc, char* argv[]) {
  const bool control = argc > 1 && std::string(argv[1]) == "control_unit";
  if (control) {
    Config cfg = demvp::test::one_column_config();
    cfg.fpga.col_target = 20;
    const Assembly a = demvp::test::columns(4, 20, 0.45);
    demvp::hw::ColumnEngine e(cfg, a);
    ControlBench b("bench", cfg, e);
    sc_start();
    SC_CHECK(b.finished);
    return demvp::test::finish("test_register_debug control_unit");
  }
  sc_report_handler::set_actions(demvp::sc::DmaEngine::msg_type, SC_WARNING, SC_DO_NOTHING);
  demvp::test::register_bench::Bench b;
  bool finished = false;
  sc_spawn([&] {
    register_file(b);
    finished = true;
  });
  sc_start();
  SC_CHECK(finished);
  return demvp::test::finish("test_register_debug");
}
