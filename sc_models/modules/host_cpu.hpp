// The host PC (section 4.2, Fig. 2): a 1 GHz Pentium III running the host driver. It loads the
// generated particles into each board's SRAM by DMA over PCI, writes the FPGA's registers,
// gives the banks to the FPGA, waits for the done interrupt, takes the banks back and reads the
// results by DMA. Runs all steps in one go, or one step per start when a per-step hook is set
// (the debugger).
#pragma once

#include <functional>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "modules/board.hpp"

namespace demvp::sc {

class HostCpu : public sc_core::sc_module {
 public:
  struct Params {
    int64_t steps = 1;
    bool per_step = false;                // one start per step (debugger, progress)
    sc_core::sc_time interrupt_latency;   // driver wake-up after the interrupt
    uint64_t host_buffer_base = 0;        // PCI address of the particle buffer in host memory
    std::vector<uint64_t> board_base;     // PCI address of each board's window
    int record_bytes = 34;
  };
  struct Phases {
    sc_core::sc_time download, compute, readback, total;
  };

  tlm_utils::simple_initiator_socket<HostCpu> i_pci;
  sc_core::sc_vector<sc_core::sc_in<bool>> irq_i;

  SC_HAS_PROCESS(HostCpu);
  HostCpu(sc_core::sc_module_name name, Params p, std::vector<Board*> boards);

  // Called in per-step mode after every step, with the step count completed.
  std::function<void(int64_t)> on_step;
  const Phases& phases() const { return m_phases; }
  bool finished() const { return m_finished; }

 private:
  void driver();
  void write_reg(size_t board, uint64_t reg, uint32_t value);
  void dma_all(DmaJob::Dir dir);
  void wait_irqs();

  Params m_p;
  std::vector<Board*> m_boards;
  tlm_utils::tlm_quantumkeeper m_qk;
  Phases m_phases;
  bool m_finished = false;
};

}  // namespace demvp::sc
