// The FPGA of one board without the rest of the board, for the unit-time tests of the control
// unit and the contact check units (tests/sc/test_unit_times_*.cpp): the control unit with its
// six block-RAM slots, n contact check units, the force update, movement update, write back and
// interface units, and one or two SRAM banks. A test initiator writes the control unit's
// registers as the host's PCI writes would; a monitor records every unit's busy intervals from
// its busy/column signals (the ones a VCD shows). Columns alternate between the two banks, as a
// bank pair's areas do (docs/architecture.md, "SRAM layout"), so that a swap's two streams are
// on different banks; with one bank both are on it.
#pragma once

#include <memory>
#include <vector>

#include "column_path.hpp"
#include "modules/control_unit.hpp"

namespace demvp::test {

// One busy interval of a unit on a column.
struct Busy {
  sc_core::sc_time start, end;
  int column;
};

class FpgaBench : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(FpgaBench);
  FpgaBench(sc_core::sc_module_name n, const Config& cfg, hw::ColumnEngine& e, int banks)
      : sc_core::sc_module(n),
        wb("write_back_unit", cfg.fpga.fast_clock_hz),
        fu("force_update_unit", cfg.fpga.slow_clock_hz, cfg.fpga.fu_pipeline_depth,
           cfg.fpga.wb_cycles_per_particle, e, wb),
        mu("movement_update_unit", cfg.fpga.slow_clock_hz, cfg.fpga.mu_cycles_per_particle,
           cfg.fpga.mu_pipeline_depth, e, wb),
        regs("regs") {
    for (int i = 0; i < banks; ++i) {
      bank.push_back(
          std::make_unique<sc::SramBank>(("bank" + std::to_string(i)).c_str(), cfg.sram));
      host.push_back(std::make_unique<tlm_utils::simple_initiator_socket<FpgaBench>>(
          ("i_host" + std::to_string(i)).c_str()));
      host.back()->bind(bank.back()->t_host);  // the host side is unused here
    }
    std::vector<sc::SramBank*> b;
    for (auto& p : bank) b.push_back(p.get());
    const uint64_t area = static_cast<uint64_t>(cfg.fpga.bram_capacity) * sram_record_bytes(cfg);
    ifu = std::make_unique<sc::InterfaceUnit>(
        "interface_unit", cfg.fpga.fast_clock_hz, sram_record_bytes(cfg), e, b,
        [banks, area](int k) { return std::pair<int, uint64_t>{k % banks, static_cast<uint64_t>(k / banks) * area}; });
    sc::ControlUnit::Units u;
    for (int i = 0; i < 6; ++i) {
      slot.push_back(std::make_unique<sc::BlockRam>(("bram" + std::to_string(i)).c_str(), cfg.fpga.bram_capacity));
      u.block_rams.push_back(slot.back().get());
    }
    for (int i = 0; i < cfg.fpga.ccus; ++i) {
      ccu.push_back(std::make_unique<sc::ContactCheckUnit>(("ccu" + std::to_string(i)).c_str(),
                                                           cfg.fpga.fast_clock_hz, cfg.fpga.ccu_pipeline_depth));
      u.contact_checks.push_back(ccu.back().get());
    }
    u.force_update = &fu;
    u.movement_update = &mu;
    u.interface = ifu.get();
    u.write_back = &wb;
    cu = std::make_unique<sc::ControlUnit>("control_unit", cfg.fpga.fast_clock_hz, e, u, 0, e.columns(),
                                           true, cfg.fpga.schedule);
    regs.i_socket.bind(cu->t_regs);
    cu->irq_o(irq);
    for (sc::FpgaUnit* x : units()) x->enable_signals(true);
    m_busy.resize(units().size());
    m_col.assign(units().size(), -1);
    SC_METHOD(watch);
    for (sc::FpgaUnit* x : units()) sensitive << x->s_busy << x->s_column;
    dont_initialize();
  }
  // ccu0..n-1, then force update, movement update, interface.
  std::vector<sc::FpgaUnit*> units() {
    std::vector<sc::FpgaUnit*> v;
    for (auto& c : ccu) v.push_back(c.get());
    v.push_back(&fu);
    v.push_back(&mu);
    v.push_back(ifu.get());
    return v;
  }
  // From a test thread: gives the banks to the FPGA side, writes the step count and then the
  // start bit, and waits for the done interrupt. Returns the time of the start bit's write: the
  // control unit's FSM starts then.
  sc_core::sc_time run_steps(uint32_t steps) {
    for (auto& b : bank) b->release(sc::Owner::host);
    const TestInitiator::Result r = regs.do_write(sc::regs::kSteps.offset, &steps, 4);
    check(r.ok(), "the step count's register write", __FILE__, __LINE__);
    register_write = r.elapsed;
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    const uint32_t start = sc::regs::kCtrlStart;
    regs.do_write(sc::regs::kCtrl.offset, &start, 4);
    while (!irq.read()) sc_core::wait(irq.value_changed_event());
    return t0;
  }
  // The busy intervals of units()[i], in order.
  const std::vector<Busy>& busy(size_t i) const { return m_busy[i]; }

  sc::WriteBackUnit wb;
  sc::ForceUpdateUnit fu;
  sc::MovementUpdateUnit mu;
  std::unique_ptr<sc::InterfaceUnit> ifu;
  std::vector<std::unique_ptr<sc::SramBank>> bank;
  std::vector<std::unique_ptr<tlm_utils::simple_initiator_socket<FpgaBench>>> host;
  std::vector<std::unique_ptr<sc::BlockRam>> slot;
  std::vector<std::unique_ptr<sc::ContactCheckUnit>> ccu;
  TestInitiator regs;
  sc_core::sc_signal<bool> irq{"irq", false};
  std::unique_ptr<sc::ControlUnit> cu;  // bound to regs and irq, so destroyed before them
  sc_core::sc_time register_write;  // the time of run_steps' first register write

 private:
  // A unit's interval ends when its busy signal falls or its column changes, and a new one
  // begins when it is busy on a column.
  void watch() {
    const std::vector<sc::FpgaUnit*> us = units();
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    for (size_t i = 0; i < us.size(); ++i) {
      const int col = us[i]->s_busy.read() ? us[i]->s_column.read() : -1;
      if (col == m_col[i]) continue;
      if (m_col[i] >= 0) m_busy[i].back().end = now;
      if (col >= 0) m_busy[i].push_back({now, sc_core::SC_ZERO_TIME, col});
      m_col[i] = col;
    }
  }
  std::vector<std::vector<Busy>> m_busy;
  std::vector<int> m_col;
};

}  // namespace demvp::test
