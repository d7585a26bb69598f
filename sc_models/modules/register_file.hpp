// The board's register file: the registers the host sees behind the PCI bridge (section 4.1,
// Fig. 1: the RC1000-PP's control and status registers, the SRAM banks' arbitration, the DMA
// controller; section 4.3.9: the control unit's start and status and the count of particles
// it monitors in every column). The map is sc_models/modules/board_registers.hpp; each of its
// rows is a register object below (sc_models/modules/reg.hpp: access checks, timing, debug
// access without side effects).
//
// It owns no behaviour of its own: the control unit's registers are forwarded to it unchanged
// (i_control), a bank request or release is the bank's ownership protocol (SramBank::
// request_or_queue / release, FIFO with the FPGA), a DMA job is queued on the board's DMA engine,
// the column table reads the control unit's per-column counts and write-back steps. It latches
// the interrupt causes and drives the board's interrupt line with those enabled. Time: one
// fast-clock cycle per 32-bit word of its own registers; a forwarded access takes the control
// unit's time.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "modules/archive_sc.hpp"
#include "modules/board_registers.hpp"
#include "modules/dma_engine.hpp"
#include "modules/reg.hpp"
#include "modules/sram_bank.hpp"

namespace demvp::sc {

class RegisterFile : public sc_core::sc_module {
 public:
  // What the registers read and drive on the board (wired by Board, or by a test).
  struct Sources {
    DmaEngine* dma = nullptr;
    std::vector<SramBank*> banks;
    int columns = 0;
    std::function<int(int local)> records;             // records of local column k
    std::function<int64_t(int local)> stored_in_step;  // step (from 0) of its last store, -1 none
    sc_core::sc_event* stored_event = nullptr;         // notified at every write-back
  };

  tlm_utils::simple_target_socket<RegisterFile> t_regs;         // from PciBridge::i_regs
  tlm_utils::simple_initiator_socket<RegisterFile> i_control;   // to ControlUnit::t_regs
  sc_core::sc_in<bool> done_i;                                  // the control unit's interrupt
  sc_core::sc_out<bool> irq_o;                                  // the board's interrupt line

  SC_HAS_PROCESS(RegisterFile);
  RegisterFile(sc_core::sc_module_name name, double clock_hz, Sources sources);

  uint64_t window_bytes() const { return regs::window_bytes(m_src.columns); }
  sc_core::sc_time cycle() const { return m_bank.cycle(); }
  // State for a checkpoint, between steps (no DMA job or bank request in flight).
  void checkpoint(Archive& ar);

  static constexpr const char* msg_type = "demvp/register_file";

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& gp);
  uint32_t irq_status() const;
  uint32_t bank_grant() const;
  void write_irq_status(uint32_t v, sc_core::sc_time& delay);
  void request_banks(uint32_t v);
  void release_banks(uint32_t v);
  void start_dma(uint32_t v);
  void forward_ack(sc_core::sc_time& delay);
  void latch(uint32_t causes);
  void watch_done();    // SC_METHOD: done_i
  void watch_stores();  // SC_METHOD: the control unit's write-backs
  void watch_dma();     // SC_METHOD: the DMA engine's job ends
  void watch_banks();   // SC_METHOD: every bank's grants
  void drive_irq();     // SC_METHOD: the only writer of irq_o

  Sources m_src;
  // The stored registers' values (their reset values are the map's).
  uint32_t m_status = 0;  // IRQ_STATUS's latched causes (kIrqDone is the control unit's level instead)
  uint32_t m_enable = 0;  // IRQ_ENABLE
  uint32_t m_dma_pci_lo = 0, m_dma_pci_hi = 0, m_dma_local_lo = 0, m_dma_local_hi = 0, m_dma_length = 0, m_dma_ctrl = 0;
  uint64_t m_done_cycles = 0;
  uint64_t m_jobs_queued = 0;          // jobs this register file gave the DMA engine
  std::deque<uint64_t> m_irq_jobs;     // ordinals of queued jobs that raise kIrqDma at their end
  uint32_t m_bank_pending = 0;         // host requests queued behind the FPGA
  int64_t m_seen_first = -1, m_seen_last = -1;  // write-back steps already latched
  sc_core::sc_event m_irq_change;

  // The register file's rows of the map (r_: a register object).
  RegisterBank m_bank;
  Register r_irq_status{m_bank, regs::kIrqStatus, &m_status};
  Register r_irq_enable{m_bank, regs::kIrqEnable, &m_enable};
  Register r_done_cycles_lo{m_bank, regs::kDoneCyclesLo};
  Register r_done_cycles_hi{m_bank, regs::kDoneCyclesHi};
  Register r_columns{m_bank, regs::kColumns};
  Register r_bank_request{m_bank, regs::kBankRequest};
  Register r_bank_release{m_bank, regs::kBankRelease};
  Register r_bank_grant{m_bank, regs::kBankGrant};
  Register r_dma_pci_lo{m_bank, regs::kDmaPciLo, &m_dma_pci_lo};
  Register r_dma_pci_hi{m_bank, regs::kDmaPciHi, &m_dma_pci_hi};
  Register r_dma_local_lo{m_bank, regs::kDmaLocalLo, &m_dma_local_lo};
  Register r_dma_local_hi{m_bank, regs::kDmaLocalHi, &m_dma_local_hi};
  Register r_dma_length{m_bank, regs::kDmaLength, &m_dma_length};
  Register r_dma_ctrl{m_bank, regs::kDmaCtrl, &m_dma_ctrl};
  Register r_dma_status{m_bank, regs::kDmaStatus};
  Register r_dma_done{m_bank, regs::kDmaDone};
  Register r_column_records{m_bank, regs::kColumnRecords};
  Register r_column_stored{m_bank, regs::kColumnStored};
};

}  // namespace demvp::sc
