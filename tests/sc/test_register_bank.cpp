// The register objects (sc_models/modules/reg.hpp) on the rows of the board's register map
// (sc_models/modules/board_registers.hpp), served here by stand-in storage and callbacks instead
// of the control unit and the register file: reset values put into the storage; the access
// errors (a write of a read-only register, a read of a write-only one, unaligned, part of a
// word, longer than the bank takes, unmapped, byte enables, streaming, other commands), each
// taking no time and doing nothing, not even for the valid words of the access; one cycle per
// word otherwise, before a write's callback; the read mask; write 1 to clear; array rows;
// debug access, which never calls a write callback and is refused whole for any register whose
// write acts; and the bank's checks against the map when it is completed.
#include "sc_test_main.hpp"

#include <stdexcept>

#include "modules/reg.hpp"

using namespace sc_core;
using demvp::sc::Register;
using demvp::sc::RegisterBank;
namespace regs = demvp::sc::regs;

namespace {

const sc_time kCycle(10, SC_NS);

struct Access {
  tlm::tlm_response_status status;
  sc_time delay;
  unsigned debug_bytes;
};

// One access of `bytes` at `a` (a debug one without a delay).
Access go(RegisterBank& bank, tlm::tlm_command cmd, uint64_t a, uint32_t* data, unsigned bytes, bool debug = false,
          unsigned streaming = 0, unsigned char* byte_enables = nullptr) {
  tlm::tlm_generic_payload gp;
  gp.set_command(cmd);
  gp.set_address(a);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(data));
  gp.set_data_length(bytes);
  gp.set_streaming_width(streaming ? streaming : bytes);
  gp.set_byte_enable_ptr(byte_enables);
  gp.set_byte_enable_length(byte_enables ? bytes : 0);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  Access r{tlm::TLM_INCOMPLETE_RESPONSE, SC_ZERO_TIME, 0};
  if (debug) r.debug_bytes = bank.transport_dbg(gp);
  else bank.b_transport(gp, r.delay);
  r.status = gp.get_response_status();
  return r;
}

uint32_t read1(RegisterBank& bank, const regs::RegSpec& r, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE) {
  uint32_t v = 0xdeadbeef;
  const Access x = go(bank, tlm::TLM_READ_COMMAND, r.offset, &v, 4);
  SC_CHECK_EQ(x.status, want);
  SC_CHECK_EQ(x.delay, want == tlm::TLM_OK_RESPONSE ? kCycle : SC_ZERO_TIME);
  return v;
}

void write1(RegisterBank& bank, const regs::RegSpec& r, uint32_t v, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE) {
  const Access x = go(bank, tlm::TLM_WRITE_COMMAND, r.offset, &v, 4);
  SC_CHECK_EQ(x.status, want);
  SC_CHECK_EQ(x.delay, want == tlm::TLM_OK_RESPONSE ? kCycle : SC_ZERO_TIME);
}

// The control unit's block: CTRL acts and reads 0, STEPS stores, STATUS and STEP are computed.
struct ControlBlock {
  uint32_t steps = 77, status = 5, step = 9;
  std::vector<uint32_t> ctrl_writes;
  sc_time ctrl_delay;  // the delay CTRL's callback saw
  RegisterBank bank{"control", regs::Block::control_unit, kCycle, 4, 0};
  Register ctrl{bank, regs::kCtrl}, steps_reg{bank, regs::kSteps, &steps}, status_reg{bank, regs::kStatus},
      step_reg{bank, regs::kStep};
  ControlBlock() {
    ctrl.on_write([this](uint32_t v, sc_time& d) {
      ctrl_writes.push_back(v);
      ctrl_delay = d;
    });
    status_reg.on_read([this] { return status; });
    step_reg.on_read([this] { return step; });
    bank.complete();
  }
};

void control_block() {
  ControlBlock c;
  SC_CHECK_EQ(c.steps, regs::kSteps.reset);  // complete() put the reset value there
  SC_CHECK_EQ(c.steps, 1u);
  SC_CHECK_EQ(read1(c.bank, regs::kSteps), 1u);
  SC_CHECK_EQ(read1(c.bank, regs::kCtrl), 0u);  // read mask 0
  SC_CHECK_EQ(read1(c.bank, regs::kStatus), 5u);
  SC_CHECK_EQ(read1(c.bank, regs::kStep), 9u);
  write1(c.bank, regs::kSteps, 12);
  SC_CHECK_EQ(c.steps, 12u);
  write1(c.bank, regs::kCtrl, 3);
  SC_CHECK_EQ(c.ctrl_writes.size(), 1u);
  SC_CHECK_EQ(c.ctrl_writes.back(), 3u);
  SC_CHECK_EQ(c.ctrl_delay, kCycle);  // the cycle is added before the callback runs
  // Read-only registers refuse writes.
  write1(c.bank, regs::kStatus, 1, tlm::TLM_COMMAND_ERROR_RESPONSE);
  write1(c.bank, regs::kStep, 1, tlm::TLM_COMMAND_ERROR_RESPONSE);
  // More than one word (this bank takes one), unaligned, part of a word, none, outside the block.
  uint32_t two[2] = {0, 0};
  SC_CHECK_EQ(go(c.bank, tlm::TLM_READ_COMMAND, regs::kSteps.offset, two, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(go(c.bank, tlm::TLM_WRITE_COMMAND, regs::kCtrl.offset, two, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK(c.ctrl_writes.size() == 1u && c.steps == 12u);
  uint32_t v = 0;
  for (uint64_t a : {uint64_t{0x002}, uint64_t{0x006}, uint64_t{0x010}, uint64_t{0x100}})
    SC_CHECK_EQ(go(c.bank, tlm::TLM_WRITE_COMMAND, a, &v, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(go(c.bank, tlm::TLM_READ_COMMAND, regs::kSteps.offset, &v, 2).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(go(c.bank, tlm::TLM_READ_COMMAND, regs::kSteps.offset, &v, 0).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  unsigned char be[4] = {0xff, 0xff, 0, 0};
  const Access e = go(c.bank, tlm::TLM_WRITE_COMMAND, regs::kSteps.offset, &v, 4, false, 0, be);
  SC_CHECK_EQ(e.status, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  SC_CHECK_EQ(e.delay, SC_ZERO_TIME);
  SC_CHECK_EQ(go(c.bank, tlm::TLM_WRITE_COMMAND, regs::kSteps.offset, &v, 4, false, 2).status,
              tlm::TLM_BURST_ERROR_RESPONSE);
  SC_CHECK_EQ(go(c.bank, tlm::TLM_IGNORE_COMMAND, regs::kSteps.offset, &v, 4).status, tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK_EQ(c.steps, 12u);
  // Debug: reads as a timed read would, in no time; a write to STEPS (it only stores) sets it;
  // a write to CTRL (it acts) or to a read-only register is refused and calls nothing.
  Access d = go(c.bank, tlm::TLM_READ_COMMAND, regs::kStatus.offset, &v, 4, true);
  SC_CHECK(d.status == tlm::TLM_OK_RESPONSE && d.debug_bytes == 4u && v == 5u);
  v = 40;
  d = go(c.bank, tlm::TLM_WRITE_COMMAND, regs::kSteps.offset, &v, 4, true);
  SC_CHECK(d.status == tlm::TLM_OK_RESPONSE && d.debug_bytes == 4u);
  SC_CHECK_EQ(c.steps, 40u);
  for (const regs::RegSpec* r : {&regs::kCtrl, &regs::kStatus, &regs::kStep}) {
    v = 1;
    d = go(c.bank, tlm::TLM_WRITE_COMMAND, r->offset, &v, 4, true);
    SC_CHECK_EQ(d.status, tlm::TLM_COMMAND_ERROR_RESPONSE);
    SC_CHECK_EQ(d.debug_bytes, 0u);
  }
  SC_CHECK_EQ(c.ctrl_writes.size(), 1u);
  SC_CHECK_EQ(d.delay, SC_ZERO_TIME);
}

// The register file's block with stand-ins: IRQ_STATUS is W1C, the DMA descriptor stores, the
// column table is two arrays of two elements.
struct FileBlock {
  uint32_t status = 0, enable = 0, pci_lo = 0, pci_hi = 0, local_lo = 0, local_hi = 0, length = 0, dma_ctrl = 0;
  std::vector<std::pair<const char*, uint32_t>> writes;  // every write callback, in order
  RegisterBank bank{"file", regs::Block::register_file, kCycle, 0, 2};
  Register irq_status{bank, regs::kIrqStatus, &status}, irq_enable{bank, regs::kIrqEnable, &enable},
      lo{bank, regs::kDoneCyclesLo}, hi{bank, regs::kDoneCyclesHi}, columns{bank, regs::kColumns},
      request{bank, regs::kBankRequest}, release{bank, regs::kBankRelease}, grant{bank, regs::kBankGrant},
      a{bank, regs::kDmaPciLo, &pci_lo}, b{bank, regs::kDmaPciHi, &pci_hi}, c{bank, regs::kDmaLocalLo, &local_lo},
      d{bank, regs::kDmaLocalHi, &local_hi}, len{bank, regs::kDmaLength, &length}, ctrl{bank, regs::kDmaCtrl, &dma_ctrl},
      dma_status{bank, regs::kDmaStatus}, done{bank, regs::kDmaDone}, records{bank, regs::kColumnRecords},
      stored{bank, regs::kColumnStored};
  FileBlock() {
    auto log = [this](const char* n) { return [this, n](uint32_t v, sc_time&) { writes.emplace_back(n, v); }; };
    irq_status.on_write(log("IRQ_STATUS"));
    irq_enable.on_write(log("IRQ_ENABLE"));
    request.on_write(log("BANK_REQUEST"));
    release.on_write(log("BANK_RELEASE"));
    ctrl.on_write(log("DMA_CTRL"));
    for (Register* r : {&lo, &hi, &columns, &grant, &dma_status, &done}) r->on_read([] { return 0u; });
    records.on_read([](uint64_t k) { return static_cast<uint32_t>(100 + k); });
    stored.on_read([](uint64_t k) { return static_cast<uint32_t>(200 + k); });
    bank.complete();
  }
};

void file_block() {
  FileBlock f;
  SC_CHECK_EQ(f.enable, regs::kIrqDone);  // IRQ_ENABLE's reset value
  SC_CHECK_EQ(read1(f.bank, regs::kIrqEnable), regs::kIrqDone);
  // Write 1 to clear: the stored bits set in the value written are cleared, the others stay;
  // the callback sees the value written.
  f.status = 0x10b;
  write1(f.bank, regs::kIrqStatus, 0x003);
  SC_CHECK_EQ(f.status, 0x108u);
  SC_CHECK_EQ(read1(f.bank, regs::kIrqStatus), 0x108u);
  SC_CHECK(f.writes.size() == 1u && f.writes.back().second == 0x003u);
  write1(f.bank, regs::kIrqStatus, 0);
  SC_CHECK_EQ(f.status, 0x108u);
  // Write-only registers refuse reads.
  read1(f.bank, regs::kBankRequest, tlm::TLM_COMMAND_ERROR_RESPONSE);
  read1(f.bank, regs::kBankRelease, tlm::TLM_COMMAND_ERROR_RESPONSE);
  // Several words: a cycle each, in address order; nothing at all if one word is refused.
  uint32_t w[2] = {64, regs::kDmaStart};
  Access x = go(f.bank, tlm::TLM_WRITE_COMMAND, regs::kDmaLength.offset, w, 8);
  SC_CHECK(x.status == tlm::TLM_OK_RESPONSE && x.delay == 2 * kCycle);
  SC_CHECK(f.length == 64u && f.dma_ctrl == regs::kDmaStart && f.writes.back().first == std::string("DMA_CTRL"));
  const size_t n = f.writes.size();
  uint32_t w2[2] = {regs::kDmaStart, 0};
  x = go(f.bank, tlm::TLM_WRITE_COMMAND, regs::kDmaCtrl.offset, w2, 8);  // DMA_CTRL, then read-only DMA_STATUS
  SC_CHECK(x.status == tlm::TLM_COMMAND_ERROR_RESPONSE && x.delay == SC_ZERO_TIME);
  x = go(f.bank, tlm::TLM_WRITE_COMMAND, regs::kDmaDone.offset, w2, 8);  // DMA_DONE, then reserved
  SC_CHECK_EQ(x.status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(f.writes.size(), n);
  // The arrays: element k of each, interleaved; past the board's columns nothing.
  uint32_t t[4] = {};
  x = go(f.bank, tlm::TLM_READ_COMMAND, regs::kColumnRecords.offset, t, 16);
  SC_CHECK(x.status == tlm::TLM_OK_RESPONSE && x.delay == 4 * kCycle);
  SC_CHECK(t[0] == 100u && t[1] == 200u && t[2] == 101u && t[3] == 201u);
  SC_CHECK_EQ(go(f.bank, tlm::TLM_READ_COMMAND, regs::kColumnRecords.at(2), t, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  SC_CHECK_EQ(go(f.bank, tlm::TLM_WRITE_COMMAND, regs::kColumnStored.at(1), t, 4).status, tlm::TLM_COMMAND_ERROR_RESPONSE);
  SC_CHECK_EQ(go(f.bank, tlm::TLM_READ_COMMAND, 0x050, t, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  // Debug: the descriptor registers take a write (several words at once); a write that
  // touches a register whose write acts is refused whole, its storing words too; a read of
  // IRQ_STATUS clears nothing.
  uint32_t dsc[3] = {0x1000, 0, 0x2000};
  x = go(f.bank, tlm::TLM_WRITE_COMMAND, regs::kDmaPciLo.offset, dsc, 12, true);
  SC_CHECK(x.status == tlm::TLM_OK_RESPONSE && x.debug_bytes == 12u);
  SC_CHECK(f.pci_lo == 0x1000u && f.pci_hi == 0u && f.local_lo == 0x2000u);
  uint32_t both[2] = {128, regs::kDmaStart};
  x = go(f.bank, tlm::TLM_WRITE_COMMAND, regs::kDmaLength.offset, both, 8, true);
  SC_CHECK(x.status == tlm::TLM_COMMAND_ERROR_RESPONSE && x.debug_bytes == 0u);
  SC_CHECK_EQ(f.length, 64u);
  for (const regs::RegSpec* r : {&regs::kIrqStatus, &regs::kIrqEnable, &regs::kBankRequest, &regs::kBankRelease,
                                 &regs::kDmaCtrl, &regs::kDmaDone}) {
    uint32_t v = ~0u;
    x = go(f.bank, tlm::TLM_WRITE_COMMAND, r->offset, &v, 4, true);
    SC_CHECK(x.status == tlm::TLM_COMMAND_ERROR_RESPONSE && x.debug_bytes == 0u);
  }
  SC_CHECK_EQ(f.writes.size(), n);
  SC_CHECK(f.status == 0x108u && f.enable == regs::kIrqDone && f.dma_ctrl == regs::kDmaStart);
  uint32_t v = 0;
  x = go(f.bank, tlm::TLM_READ_COMMAND, regs::kIrqStatus.offset, &v, 4, true);
  SC_CHECK(x.status == tlm::TLM_OK_RESPONSE && v == 0x108u && f.status == 0x108u);
}

// complete() holds a bank to the map: each row of its block once, no other block's, each with
// what its access needs; and no access before it.
template <typename Declare>
void refused(const char* what, Declare declare) {
  uint32_t steps = 0;
  RegisterBank bank{"control", regs::Block::control_unit, kCycle, 4, 0};
  bool threw = false;
  try {
    declare(bank, steps);
  } catch (const std::logic_error& e) {
    threw = true;
    std::printf("refused (%s): %s\n", what, e.what());
  }
  demvp::test::check(threw, what, __FILE__, __LINE__);
}

void completeness() {
  auto full = [](RegisterBank& bank, uint32_t& steps, bool ctrl_acts, bool steps_acts, bool status_reads) {
    Register ctrl{bank, regs::kCtrl}, st{bank, regs::kSteps, &steps}, status{bank, regs::kStatus},
        step{bank, regs::kStep};
    if (ctrl_acts) ctrl.on_write([](uint32_t, sc_time&) {});
    if (steps_acts) st.on_write([](uint32_t, sc_time&) {});
    if (status_reads) status.on_read([] { return 0u; });
    step.on_read([] { return 0u; });
    bank.complete();
  };
  // The right declaration completes.
  bool ok = true;
  try {
    uint32_t steps = 0;
    RegisterBank bank{"control", regs::Block::control_unit, kCycle, 4, 0};
    full(bank, steps, true, false, true);
  } catch (const std::logic_error& e) {
    ok = false;
    std::printf("%s\n", e.what());
  }
  SC_CHECK(ok);
  refused("CTRL acts, but has no on_write", [&](RegisterBank& b, uint32_t& s) { full(b, s, false, false, true); });
  refused("STEPS only stores, but has an on_write", [&](RegisterBank& b, uint32_t& s) { full(b, s, true, true, true); });
  refused("STATUS has nothing to read", [&](RegisterBank& b, uint32_t& s) { full(b, s, true, false, false); });
  refused("STEP is missing", [](RegisterBank& b, uint32_t& s) {
    Register ctrl{b, regs::kCtrl}, st{b, regs::kSteps, &s}, status{b, regs::kStatus};
    ctrl.on_write([](uint32_t, sc_time&) {});
    status.on_read([] { return 0u; });
    b.complete();
  });
  refused("STEP twice", [](RegisterBank& b, uint32_t& s) {
    Register ctrl{b, regs::kCtrl}, st{b, regs::kSteps, &s}, status{b, regs::kStatus}, step{b, regs::kStep},
        again{b, regs::kStep};
    ctrl.on_write([](uint32_t, sc_time&) {});
    for (Register* r : {&status, &step, &again}) r->on_read([] { return 0u; });
    b.complete();
  });
  refused("STEPS without storage", [](RegisterBank& b, uint32_t&) {
    Register ctrl{b, regs::kCtrl}, st{b, regs::kSteps}, status{b, regs::kStatus}, step{b, regs::kStep};
    ctrl.on_write([](uint32_t, sc_time&) {});
    for (Register* r : {&st, &status, &step}) r->on_read([] { return 0u; });
    b.complete();
  });
  refused("a row of the register file's block", [&](RegisterBank& b, uint32_t& s) {
    Register other{b, regs::kDmaDone};
    other.on_read([] { return 0u; });
    full(b, s, true, false, true);
  });
  refused("an access before complete()", [](RegisterBank& b, uint32_t&) {
    uint32_t v = 0;
    go(b, tlm::TLM_READ_COMMAND, regs::kSteps.offset, &v, 4);
  });
}

}  // namespace

int sc_main(int, char*[]) {
  control_block();
  file_block();
  completeness();
  return demvp::test::finish("test_register_bank");
}
