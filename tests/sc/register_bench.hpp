// The register file of one board on a test bench (tests/sc/test_register_file.cpp,
// test_register_debug.cpp): the register file with two SRAM banks, the DMA engine on a PCI bus
// with host memory, a stub in place of the control unit's registers (it records the last access
// and takes 100 ns), and a test initiator in place of the bridge; three columns with 10, 11 and
// 12 records and the write-back steps a test sets.
#pragma once

#include "sc_test_main.hpp"

#include <memory>

#include <tlm_utils/simple_target_socket.h>

#include "modules/board_registers.hpp"
#include "modules/dma_engine.hpp"
#include "modules/host_memory.hpp"
#include "modules/pci_bus.hpp"
#include "modules/register_file.hpp"
#include "modules/sram_bank.hpp"

namespace demvp::test::register_bench {

using namespace sc_core;
using demvp::sc::DmaEngine;
using demvp::sc::HostMemory;
using demvp::sc::PciBus;
using demvp::sc::RegisterFile;
using demvp::sc::SramBank;
namespace regs = demvp::sc::regs;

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

  Bench()
      : bank("bank", 2, [](const char* n, size_t) {
          demvp::SramConfig small;
          small.bank_bytes = kBankBytes;
          return new SramBank(n, small);
        }) {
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

inline const sc_time cycle = sc_time(1.0 / kClock, SC_SEC);

// One register read: the value, after checking the status and the latency (`words` cycles).
inline uint32_t rd(Bench& b, uint64_t a, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE) {
  uint32_t v = 0xdeadbeef;
  const TestInitiator::Result r = b.cpu.do_read(a, &v, 4);
  SC_CHECK_EQ(r.status, want);
  SC_CHECK_EQ(r.annotated, want == tlm::TLM_OK_RESPONSE ? cycle : SC_ZERO_TIME);
  SC_CHECK_EQ(r.elapsed, r.annotated);
  return v;
}

inline void wr(Bench& b, uint64_t a, uint32_t v, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE,
               sc_time latency = cycle) {
  const TestInitiator::Result r = b.cpu.do_write(a, &v, 4);
  SC_CHECK_EQ(r.status, want);
  SC_CHECK_EQ(r.annotated, want == tlm::TLM_OK_RESPONSE ? latency : SC_ZERO_TIME);
  SC_CHECK_EQ(r.elapsed, r.annotated);
}

inline void settle() { wait(SC_ZERO_TIME), wait(SC_ZERO_TIME), wait(SC_ZERO_TIME); }

inline uint32_t rd(Bench& b, const regs::RegSpec& r, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE) {
  return rd(b, r.offset, want);
}
inline void wr(Bench& b, const regs::RegSpec& r, uint32_t v, tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE,
               sc_time latency = cycle) {
  wr(b, r.offset, v, want, latency);
}

}  // namespace demvp::test::register_bench
