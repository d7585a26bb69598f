// The host PC (section 4.2, Fig. 2): a 1 GHz Pentium III running the host driver. It loads the
// generated particles into each board's SRAM by DMA over PCI, writes the FPGA's registers,
// gives the banks to the FPGA, waits for the done interrupt, takes the banks back and reads the
// results by DMA. Runs all steps in one go, or one step per start when a per-step hook is set
// (the debugger).
//
// It reaches a board only as host software does: transactions on its PCI socket to the board's
// window (the SRAM banks and the register file, sc_models/modules/board_registers.hpp) and the
// board's interrupt line. Each board's interrupt is served by a handler thread that waits the
// interrupt latency, reads and clears the cause register and wakes whoever waits for a cause;
// nothing polls in zero time. What it knows of a board besides is the configuration it computed
// when it downloaded: the board's column layout (sc_models/modules/column_layout.hpp).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "modules/archive_sc.hpp"
#include "modules/board_registers.hpp"
#include "modules/column_layout.hpp"

namespace demvp::sc {

// The host's own software run (section 4.2: "the user can decide to run the simulation in
// software"): what the host computes instead of the boards, and what that costs it in time.
class HostSoftware {
 public:
  virtual ~HostSoftware() = default;
  virtual void start() = 0;                   // before the first step
  virtual void step() = 0;                    // one time step computed
  virtual double seconds() const = 0;         // host time of every step computed so far
};

class HostCpu : public sc_core::sc_module {
 public:
  struct Params {
    int64_t steps = 1;
    bool per_step = false;                // one start per step (debugger, progress)
    sc_core::sc_time interrupt_latency;   // driver wake-up after the interrupt
    uint64_t host_buffer_base = 0;        // PCI address of the particle buffer in host memory
    uint64_t host_column_bytes = 0;       // its room per column (column k at k x this)
    std::vector<uint64_t> board_base;     // PCI address of each board's window
    std::vector<ColumnLayout> layout;     // each board's columns in its SRAM
    std::vector<int> records;             // records of every column in the particle buffer
    double board_clock_hz = 30e6;         // the boards' fast clock (their cycle counter)
    unsigned pci_burst_bytes = 4096;      // the bus's longest transaction (pci.burst_bytes)
    int record_bytes = 34;
    // The edge-column exchange between boards (section 6.1, platform.exchange): through host
    // memory (each column read by its board's DMA into a host buffer, then written by the
    // neighbour's DMA into its SRAM), or board to board (the source's DMA writes into the
    // neighbour's window). The host path's buffers: one per edge lane, `exchange_slot_bytes`
    // apart from `exchange_buffer_base` (PCI address in host memory).
    bool exchange_via_host = true;
    uint64_t exchange_buffer_base = 0;
    uint64_t exchange_slot_bytes = 0;
    // The host runs this software instead of the boards, each step taking the time it costs.
    HostSoftware* software = nullptr;
    std::function<bool()> stop_requested;  // checked between steps (SIGINT/SIGTERM)
    // Called when an edge column has landed in board `board`'s halo area `which` in step
    // `step` (counted from 0): fault injection into the exchange (--inject-fault exchange=...).
    std::function<void(size_t board, int which, int64_t step)> delivered;
    // Several boards: the step boundary of every board's engine, at the host's barrier
    // (docs/architecture.md, "Where a particle's bytes are").
    std::function<void()> step_barrier;
    // A restart from a checkpoint taken inside a one-board run of all its steps: that run goes
    // on for `steps` more steps. It is the state the checkpoint restores (STEPS and CTRL were
    // written before it was taken), not a register access; a debug write starts nothing.
    std::function<void(size_t board, uint32_t steps)> resume_run;
    // The boards hold the particles (the download is over, or a restart resumes): the host
    // software frees its particle buffer until the read-back fills it again.
    std::function<void()> boards_hold_particles;
    // The run's steps are over; the read-back begins.
    std::function<void()> steps_over;
  };
  struct Phases {
    sc_core::sc_time download, compute, readback, total;
    void checkpoint(Archive& ar) { ar & download & compute & readback & total; }
  };
  // Several boards (section 6): per board, time computing and time waiting at the step barrier;
  // the edge-column exchange over PCI.
  struct BoardTimes {
    sc_core::sc_time compute, barrier_wait;
    uint64_t bytes_sent = 0;  // edge columns this board sent to its neighbours
    void checkpoint(Archive& ar) { ar & compute & barrier_wait & bytes_sent; }
  };
  // One row per step with several boards.
  struct StepRow {
    sc_core::sc_time time;             // the step's length, barrier to barrier
    sc_core::sc_time slowest_compute;  // the slowest board's compute
    sc_core::sc_time barrier_wait_max; // the longest wait of a board at the barrier
    uint64_t bytes = 0;                // edge bytes moved over the bus in this step
    uint64_t hidden_bytes = 0;         // of those, finished before the last board was done
    void checkpoint(Archive& ar) { ar & time & slowest_compute & barrier_wait_max & bytes & hidden_bytes; }
  };
  // `bytes`: edge-column bytes delivered to neighbours (each column once, either path);
  // `bus_bytes`: what the exchange put on the PCI bus (the host path moves each column twice,
  // board to host and host to board, as Eq. 6 counts it; the peer path once); `transfers`: DMA
  // jobs (host path: two per column); `columns`: edge columns delivered.
  struct Exchange {
    uint64_t bytes = 0, transfers = 0;
    uint64_t hidden_bytes = 0;          // columns delivered before the last board was done
    sc_core::sc_time exposed;           // barrier time after the last board was done
    sc_core::sc_time bank_wait;         // transfers waiting for a bank the FPGA held
    uint64_t bus_bytes = 0, columns = 0;
    void checkpoint(Archive& ar) {
      ar & bytes & transfers & hidden_bytes & exposed & bank_wait & bus_bytes & columns;
    }
  };

  tlm_utils::simple_initiator_socket<HostCpu> i_pci;
  sc_core::sc_vector<sc_core::sc_in<bool>> irq_i;

  SC_HAS_PROCESS(HostCpu);
  HostCpu(sc_core::sc_module_name name, Params p);

  // Called in per-step mode after every step, with the step count completed.
  std::function<void(int64_t)> on_step;
  // Called at every step boundary the host sees (one start per step: several boards, or
  // per_step) after on_step, with whether the run stops there; the platform is quiescent then
  // and can be checkpointed. With one board and one start for all steps the control
  // unit's step hook plays this part.
  std::function<void(int64_t steps_done, bool stopping)> on_boundary;
  // The host's statistics for a checkpoint (between steps).
  void checkpoint(Archive& ar);
  // Restart: instead of loading the particles, wait until `at` (the checkpoint's simulated time)
  // and go on from step `step` with the state the checkpoint restored.
  void resume_at(int64_t step, sc_core::sc_time at) {
    m_resume = true;
    m_resume_step = step;
    m_resume_time = at;
  }
  const Phases& phases() const { return m_phases; }
  const std::vector<BoardTimes>& board_times() const { return m_board_times; }
  const Exchange& exchange() const { return m_exchange; }
  const std::vector<StepRow>& step_rows() const { return m_step_rows; }
  bool finished() const { return m_finished; }

 private:
  size_t boards() const { return m_p.board_base.size(); }
  void driver();
  // One transaction on the PCI socket to board `board`'s register window, waiting its time.
  void pci(size_t board, tlm::tlm_command cmd, uint64_t reg, void* data, unsigned bytes);
  uint32_t read_reg(size_t board, const regs::RegSpec& reg);
  void write_reg(size_t board, const regs::RegSpec& reg, uint32_t value);
  void resume_run(size_t board, uint32_t steps);  // Params::resume_run
  void isr(size_t board);                 // one handler thread per board
  uint64_t irq_seen(size_t board, uint32_t causes) const;
  void wait_irq(size_t board, uint32_t causes, uint64_t seen);
  void wait_done(size_t board);
  void acquire_banks(size_t board, uint32_t banks);
  void release_banks(size_t board, uint32_t banks);
  // Programs one DMA job on `board` (its registers under a host lock) and returns its ticket.
  uint64_t queue_dma(size_t board, bool to_pci, uint64_t pci_addr, int bank, uint64_t offset,
                     uint64_t bytes, bool irq);
  void wait_dma(size_t board, uint64_t ticket);
  // Records of the board's local column once its write-back of step `step` (from 0) is in SRAM.
  uint64_t stored_records(size_t board, int local, int64_t step);
  void dma_all(bool to_board);
  void run_steps_together(int64_t first_step);
  bool stop_here(int64_t steps_done);
  void run_software();
  void transfer(size_t src, int column, size_t dst, int which, int64_t step);
  void transfer_via_host(size_t src, int column, size_t dst, int which, int64_t step, uint64_t host_addr);
  void exchanged(size_t src, uint64_t bytes);
  void lane(size_t board, int side);
  struct Lane {
    bool pending = false;
    int column = 0;
    int64_t step = 0;
  };
  std::vector<Lane> m_lane_work;  // [2 b] left edge, [2 b + 1] right edge of board b
  sc_core::sc_event m_step_start;
  sc_core::sc_mutex& host_bank_lock(size_t board, int bank);

  Params m_p;
  sc_core::sc_time m_cycle;          // the boards' fast-clock period
  Phases m_phases;
  sc_core::sc_time m_compute_start;  // when the first start was given (end of the download)
  bool m_resume = false;
  int64_t m_resume_step = 0;
  sc_core::sc_time m_resume_time;
  bool m_finished = false;
  std::vector<BoardTimes> m_board_times;
  Exchange m_exchange;
  std::vector<StepRow> m_step_rows;
  std::vector<uint64_t> m_dma_started;  // jobs given to each board's DMA engine
  std::map<std::pair<size_t, int>, std::unique_ptr<sc_core::sc_mutex>> m_bank_locks;
  std::vector<std::unique_ptr<sc_core::sc_mutex>> m_dma_locks;  // one driver lock per DMA engine
  // The interrupt handlers' view: causes served per board and bit, the done interrupts not yet
  // taken, the done time read with them (several boards).
  std::vector<std::array<uint64_t, 32>> m_irq_count;
  std::vector<int> m_done_pending;
  std::vector<sc_core::sc_time> m_done_time;
  // Where each board's handler is: waiting for the line, in its wake-up latency (it reads the
  // causes at `wake`), or serving them on the bus. A step boundary can fall in the latency (a
  // DMA job's interrupt raised just before the last edge transfer ended): the checkpoint keeps
  // the time left, so that a restart reads the causes when the run did.
  enum class IsrPhase : int { idle = 0, waking = 1, serving = 2 };
  struct Isr {
    IsrPhase phase = IsrPhase::idle;
    sc_core::sc_time wake;
  };
  std::vector<Isr> m_isr;
  bool m_want_done_time = false;
  sc_core::sc_event m_irq_served;
  int m_pending = 0;                    // exchange transfers of this step still running
  sc_core::sc_event m_transfer_done;
  std::vector<std::pair<sc_core::sc_time, uint64_t>> m_delivered;  // this step's columns
};

}  // namespace demvp::sc
