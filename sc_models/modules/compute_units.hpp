// The FPGA's column-processing units (section 4.3, Fig. 3). Each is started on one column by
// the control unit, takes block-RAM ports on the columns it touches, has the functional engine
// compute its result (the datapath of sc_models/datapath), charges its own service time from
// that column's work and its cycle model, and streams its results through the write back unit.
// Stalls (ports, write back, SRAM bank) are booked by cause; waiting for work is booked by the
// control unit.
#pragma once

#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"
#include "modules/block_ram.hpp"
#include "modules/sram_bank.hpp"
#include "modules/write_back_unit.hpp"

namespace demvp::sc {

// The block RAMs one job touches (at most three: k-1, k, k+1), in slot order.
struct RamSet {
  BlockRam* ram[3] = {nullptr, nullptr, nullptr};
  int n = 0;
  RamSet() = default;
  // The given block RAMs, in slot order (a test's {&bram}; an aggregate would leave n at 0).
  RamSet(std::initializer_list<BlockRam*> rams) {
    if (rams.size() > 3) throw std::logic_error("RamSet: a job touches at most three block RAMs");
    for (BlockRam* b : rams) ram[n++] = b;
  }
  BlockRam** begin() { return ram; }
  BlockRam** end() { return ram + n; }
};

// A method's claim on the ports of a RamSet: one block RAM after the other, in slot order
// (ordered acquisition cannot deadlock). take() is true once every port is held; otherwise the
// caller waits for blocked_on() and calls take() again. Each wait that ends is passed to
// on_wait (the time waited, a "bram_port" stall for the caller).
class PortClaim {
 public:
  void reset(const RamSet& r) {
    m_rams = r;
    m_next = 0;
    m_waiting = false;
  }
  template <class OnWait>
  bool take(const sc_core::sc_time& now, OnWait&& on_wait) {
    for (; m_next < m_rams.n; ++m_next) {
      BlockRam* r = m_rams.ram[m_next];
      if (!r->try_acquire()) {
        if (!m_waiting) {
          m_waiting = true;
          m_since = now;
          r->wait_begin();
        }
        return false;
      }
      if (m_waiting) {
        m_waiting = false;
        r->wait_end(now - m_since);
        on_wait(now - m_since);
      }
    }
    return true;
  }
  const sc_core::sc_event& blocked_on() const { return m_rams.ram[m_next]->port_freed_event(); }
  void release() {
    for (BlockRam* r : m_rams) r->release();
  }

 private:
  RamSet m_rams;
  int m_next = 0;
  bool m_waiting = false;
  sc_core::sc_time m_since;
};

// Common start/done handshake with the control unit. A unit is one SC_METHOD, not a thread:
// start() runs in the caller's activation (the control unit's FSM, or a test's thread), takes the
// block-RAM ports, computes the column and notifies the job's end at its service time. At that
// end the unit books the work, waits for the write back if the results are not all written yet,
// gives the ports back and signals done. A unit driven by a control unit (observe_end()) has its
// end taken by the control unit's FSM, which is sensitive to end_event() and calls end_if_due():
// one process activation per job end for all the units that end at that time. Only a port, a
// bank or a write-back job that is not ready makes the unit wait in its own method, on the
// resource's event (docs/architecture.md, "Processes and events").
class ColumnUnit : public FpgaUnit {
 public:
  void start(int column, const RamSet& rams) {
    if (m_phase != Phase::idle)
      throw std::logic_error(std::string(name()) + ": start while busy");
    m_job_column = column;
    m_ports.reset(rams);
    m_phase = Phase::ports;
    advance(false);
  }
  bool idle() const { return m_phase == Phase::idle; }
  sc_core::sc_event& done_event() { return m_done; }
  // From elaboration on, the job's end is notified on end_event() for the caller to take with
  // end_if_due(), instead of on the unit's own method (done_event() is then notified only for
  // an end the unit took itself, after a wait).
  void observe_end() { m_observed = true; }
  sc_core::sc_event& end_event() { return m_end_observed; }
  // The job's end, if it has come: books it and, unless the unit must wait for the write back,
  // completes the job (idle() then). Does not notify done_event().
  void end_if_due() {
    if (m_phase == Phase::working && sim_now() >= m_end_time) advance(false);
  }

 protected:
  SC_HAS_PROCESS(ColumnUnit);
  ColumnUnit(sc_core::sc_module_name name, double clock_hz) : FpgaUnit(name, clock_hz) {
    SC_METHOD(serve);
    sensitive << m_resume << m_end;
    dont_initialize();
  }
  // What the unit needs besides its ports before it can work (the interface unit: its SRAM
  // bank). True when it has it; else the unit waits: in_process, on the resource's event through
  // next_trigger(); otherwise (called from start()) it calls resume_later() and tries again then.
  virtual bool acquire_resources(int, bool) { return true; }
  // The work on `column`: the engine's result, the write-back job (wait_for_write_back) and the
  // service time.
  virtual sc_core::sc_time begin_job(int column) = 0;
  // The job's results are complete only when the write back has written `t` of `wb`.
  void wait_for_write_back(WriteBackUnit& wb, WriteBackUnit::Ticket t) {
    m_wb = &wb;
    m_ticket = t;
  }
  void resume_later() { m_resume.notify(sc_core::SC_ZERO_TIME); }

 private:
  enum class Phase { idle, ports, working, write_back };
  void serve() { advance(true); }
  void advance(bool in_process);
  void finish(bool notify);
  int m_job_column = -1;
  PortClaim m_ports;
  Phase m_phase = Phase::idle;
  sc_core::sc_time m_wait_since;
  WriteBackUnit* m_wb = nullptr;
  WriteBackUnit::Ticket m_ticket = 0;
  bool m_observed = false;
  sc_core::sc_time m_end_time;
  sc_core::sc_event m_resume, m_end, m_end_observed, m_done;
};

// Contact check unit (section 4.3.2): one bounding-box pair test per fast-clock cycle; n of them
// share a column's pairs (section 4.3.9). Started by the contact check controller
// (sc_models/modules/contact_check_controller.hpp), which holds the timing rule: it gives each
// unit its share of the pairs and the time that share takes. The group shares no resource within
// a column, so the controller ends it with one timed event at the slowest unit's end instead of
// one process activation per unit; each unit keeps its own busy time, jobs, stalls and trace
// signals.
class ContactCheckUnit : public FpgaUnit {
 public:
  SC_HAS_PROCESS(ContactCheckUnit);
  ContactCheckUnit(sc_core::sc_module_name name, double clock_hz, int pipeline_depth)
      : FpgaUnit(name, clock_hz), p_pipeline_depth(pipeline_depth) {
    SC_METHOD(trace_busy);  // drives s_busy/s_column; triggered only when signals are enabled
    sensitive << m_trace;
    dont_initialize();
  }
  int pipeline_depth() const { return p_pipeline_depth; }  // fast-clock cycles of the compare pipeline
  // Starts checking `pairs` pairs of `column` now, for `service` (zero when it has no pairs).
  // The controller calls finish() once the time has passed.
  void start(int column, uint64_t pairs, const sc_core::sc_time& service) {
    m_column = column;
    m_pairs = pairs;
    m_service = service;
    m_idle = false;
    if (pairs > 0 && signals_enabled()) m_trace.notify(sc_core::SC_ZERO_TIME);
  }
  // The unit's share is checked (called at or after start + service time).
  void finish() {
    if (m_pairs > 0) book_work(m_service);
    m_total_pairs += m_pairs;
    m_idle = true;
  }
  bool idle() const { return m_idle; }
  uint64_t pairs_checked() const { return m_total_pairs; }
  void checkpoint(Archive& ar) override {
    FpgaUnit::checkpoint(ar);
    ar & m_total_pairs;
  }

 private:
  // Busy from start() to start + service time, on the VCD (the accounting is finish()'s).
  void trace_busy() {
    if (!m_trace_high) {
      m_trace_high = true;
      s_busy.write(true);
      s_column.write(m_column);
      next_trigger(m_service);
      return;
    }
    m_trace_high = false;
    s_busy.write(false);
  }
  const int p_pipeline_depth;
  int m_column = -1;
  uint64_t m_pairs = 0, m_total_pairs = 0;
  sc_core::sc_time m_service;
  bool m_idle = true, m_trace_high = false;
  sc_core::sc_event m_trace;
};

// Force update unit (section 4.3.3, Fig. 5): pipelined, one contact per slow-clock cycle (at
// least one cycle per particle), plus the pipeline's fill.
class ForceUpdateUnit : public ColumnUnit {
 public:
  SC_HAS_PROCESS(ForceUpdateUnit);
  ForceUpdateUnit(sc_core::sc_module_name name, double clock_hz, int pipeline_depth,
                  int wb_entries_per_particle, hw::WorkSource& work, WriteBackUnit& wb)
      : ColumnUnit(name, clock_hz),
        p_pipeline_depth(pipeline_depth),
        p_wb_entries(wb_entries_per_particle),
        m_wb(wb) {
    m_work = &work;
  }
  uint64_t contacts() const { return m_contacts; }
  void checkpoint(Archive& ar) override {
    FpgaUnit::checkpoint(ar);
    ar & m_contacts;
  }

 private:
  sc_core::sc_time begin_job(int k) override {
    const hw::FuWork w = m_work->force_update(k);
    m_contacts += w.contacts + w.wall_contacts;
    wait_for_write_back(m_wb, m_wb.post(w.particles * static_cast<uint64_t>(p_wb_entries), k));
    return cycles(static_cast<double>(w.cycles + (w.particles ? p_pipeline_depth : 0)));
  }
  const int p_pipeline_depth;  // slow-clock cycles (Fig. 5 columns)
  const int p_wb_entries;      // 256-bit entries written back per particle
  WriteBackUnit& m_wb;
  uint64_t m_contacts = 0;
};

// Movement update unit (section 4.3.4, Fig. 6): three pipelines (x, y, theta);
// fpga.mu_cycles_per_particle slow-clock cycles per particle (Eq. 8's 6M term) plus the fill.
class MovementUpdateUnit : public ColumnUnit {
 public:
  SC_HAS_PROCESS(MovementUpdateUnit);
  MovementUpdateUnit(sc_core::sc_module_name name, double clock_hz, double cycles_per_particle,
                     int pipeline_depth, hw::WorkSource& work, WriteBackUnit& wb)
      : ColumnUnit(name, clock_hz),
        p_cycles_per_particle(cycles_per_particle),
        p_pipeline_depth(pipeline_depth),
        m_wb(wb) {
    m_work = &work;
  }
  uint64_t particles() const { return m_particles; }
  void checkpoint(Archive& ar) override {
    FpgaUnit::checkpoint(ar);
    ar & m_particles;
  }

 private:
  sc_core::sc_time begin_job(int k) override {
    const hw::MuWork w = m_work->movement_update(k);
    m_particles += w.particles;
    wait_for_write_back(m_wb, m_wb.post(w.particles, k));
    const double n = static_cast<double>(w.particles);
    return cycles(n * p_cycles_per_particle + (w.particles ? p_pipeline_depth : 0));
  }
  const double p_cycles_per_particle;
  const int p_pipeline_depth;
  WriteBackUnit& m_wb;
  uint64_t m_particles = 0;
};

// Interface unit (section 4.3.6): moves a column between external SRAM and block RAM, one
// 32-bit word per fast-clock cycle (or the SRAM's access time if slower). A job is a load, a
// store, or a swap: the column just moved is written back while the next column is read into
// the same slot, through the slot's two ports, each stream on its own SRAM bank (the paper
// schedule's "write back ... and read the next column", sections 4.3.6 and 4.3.9; Eq. 8's 17M/2
// term is that whole job). Two streams on one bank share its port and take the sum of their
// times. The unit must own the banks of its job; it holds them until a job needs others, so that
// the host can transfer a released bank (section 6.1, Fig. 12).
class InterfaceUnit : public ColumnUnit {
 public:
  SC_HAS_PROCESS(InterfaceUnit);
  // bank_of(column) gives the bank and byte offset of a column's SRAM area.
  using BankMap = std::function<std::pair<int, uint64_t>(int column)>;
  // The board's unit: every load reads the column's records from its SRAM area and every store
  // writes them there, in `record`'s layout (sc_models/engine/sram_record.hpp); the engine
  // computes on what was read.
  InterfaceUnit(sc_core::sc_module_name name, double clock_hz, const hw::SramRecord& record,
                hw::ColumnEngine& engine, std::vector<SramBank*> banks, BankMap bank_of)
      : ColumnUnit(name, clock_hz),
        p_record_bytes(static_cast<int>(record.bytes())),
        m_record(&record),
        m_engine(engine),
        m_banks(std::move(banks)),
        m_bank_of(std::move(bank_of)) {
    m_work = &engine;
  }
  // A timing harness (tests/sc): the unit charges `record_bytes` per record and moves no bytes,
  // the engine keeping the columns.
  InterfaceUnit(sc_core::sc_module_name name, double clock_hz, int record_bytes,
                hw::ColumnEngine& engine, std::vector<SramBank*> banks, BankMap bank_of)
      : ColumnUnit(name, clock_hz),
        p_record_bytes(record_bytes),
        m_engine(engine),
        m_banks(std::move(banks)),
        m_bank_of(std::move(bank_of)) {
    m_work = &engine;
  }
  // The next job is a store (write-back to SRAM) rather than a load of the started column.
  void set_direction(bool store) {
    m_store = store;
    m_load_column = -1;
  }
  // The next job stores the started column and loads `load_column` into its slot.
  void set_swap(int load_column) {
    m_store = true;
    m_load_column = load_column;
  }
  uint64_t bytes() const { return m_bytes; }
  // For the benchmark of what the bytes cost (bench/bench_platform --no-bytes) only: false makes
  // the unit move no bytes, as the timing harness does, the engine keeping the columns (the
  // SRAM then holds the download's bytes, not the run's). The timing is the same.
  // The load hook is still called after each load (a block-RAM fault changes the engine's
  // records); the host's read-back then reads the download's bytes.
  void set_moves_bytes(bool on) { m_moves_bytes = on; }
  // Called after each load has put column k's records into its block-RAM slot (a fault
  // injected into the slot's contents, --inject-fault bram=...).
  void set_load_hook(std::function<void(int column)> f) { m_loaded = std::move(f); }
  // The banks the unit holds between steps are part of the state (SramBank::checkpoint restores
  // their owner).
  void checkpoint(Archive& ar) override {
    FpgaUnit::checkpoint(ar);
    ar & m_bytes & m_held[0] & m_held[1];
    for (int b : m_held)
      if (ar.is_loading() && (b < -1 || b >= static_cast<int>(m_banks.size())))
        throw ArchiveError("the checkpoint is corrupted (interface unit bank " + std::to_string(b) + ")");
  }
  // Gives every bank back to the host side (end of run).
  void release_banks();

 private:
  bool acquire_resources(int k, bool in_process) override;
  sc_core::sc_time begin_job(int k) override;
  bool holds(int bank) const { return bank >= 0 && (m_held[0] == bank || m_held[1] == bank); }
  const int p_record_bytes;  // SRAM record per particle (the layout's bytes)
  const hw::SramRecord* m_record = nullptr;  // null: a timing harness
  bool m_moves_bytes = true;                 // set_moves_bytes
  std::vector<uint8_t> m_bytes_buf;          // a column's SRAM bytes when they straddle a page
  void read_column(int k);                   // SRAM -> engine
  void loaded(int k) {                       // the load hook, after column k's load
    if (m_loaded) m_loaded(k);
  }
  std::function<void(int column)> m_loaded;
  void write_column(int k);                  // engine -> SRAM (the kept records)
  hw::ColumnEngine& m_engine;
  std::vector<SramBank*> m_banks;
  BankMap m_bank_of;
  bool m_store = false;
  int m_load_column = -1;      // a swap's load (-1: a single load or store)
  int m_held[2] = {-1, -1};    // banks owned by the FPGA side
  int m_need[2] = {-1, -1};    // the banks of the job being started, ascending
  bool m_asked[2] = {false, false};  // m_need[i] requested and not yet granted
  bool m_acquiring = false;
  sc_core::sc_time m_bank_asked;
  uint64_t m_bytes = 0;
};

}  // namespace demvp::sc
