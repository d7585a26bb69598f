// The control unit's module: construction, the interrupt line, the state signal, the restart
// and the host's registers. Its FSM (section 4.3.1, Fig. 8) is in
// sc_models/modules/control_fsm.cpp.
#include "modules/control_unit.hpp"

namespace demvp::sc {

const char* ControlUnit::state_name(State s) {
  switch (s) {
    case State::idle: return "IDLE";
    case State::prime: return "PRIME";
    case State::stream: return "STREAM";
    case State::drain: return "DRAIN";
    case State::step_end: return "STEP_END";
    case State::done: return "DONE";
  }
  return "?";
}

ControlUnit::ControlUnit(sc_core::sc_module_name name, double clock_hz, hw::WorkSource& work,
                         Units units, int first_column, int columns, bool owns_step_end,
                         Schedule schedule)
    : FpgaUnit(name, clock_hz), t_regs("t_regs"), irq_o("irq_o"), m_u(std::move(units)),
      m_first(first_column), m_ncols(columns), m_owns_step_end(owns_step_end), m_schedule(schedule),
      m_ccc("contact_check_controller", work, m_u.contact_checks, *m_u.write_back) {
  m_work = &work;
  r_ctrl.on_write([this](uint32_t v, sc_core::sc_time&) { write_ctrl(v); });
  r_status.on_read([this] {
    return (m_done_flag ? regs::kStatusDone : 0u) |
           (m_state != State::idle && m_state != State::done ? regs::kStatusRunning : 0u);
  });
  r_step.on_read([this] { return static_cast<uint32_t>(m_steps_done); });
  m_regs.complete();
  t_regs.register_b_transport(this, &ControlUnit::b_transport);
  t_regs.register_transport_dbg(this, &ControlUnit::transport_dbg);
  // The FSM takes the units' job ends itself (one activation for all the ends of a time); a
  // unit that had to wait for its write back signals done when it has.
  m_ccc.observe_end();
  SC_METHOD(fsm);  // the host's start, every job's end, every completion after a wait
  sensitive << m_start << m_ccc.end_event() << m_ccc.done_event();
  for (int u = 0; u < kUnits; ++u)
    if (ColumnUnit* c = column_unit(u)) {
      c->observe_end();
      sensitive << c->end_event() << c->done_event();
    }
  dont_initialize();
  SC_METHOD(drive_irq);
  sensitive << m_irq_change;
  dont_initialize();
}

void ControlUnit::drive_irq() { irq_o.write(m_irq_level); }

void ControlUnit::set_irq(bool level) {
  m_irq_level = level;
  m_irq_change.notify(sc_core::SC_ZERO_TIME);
}

void ControlUnit::set_state(State s) {
  m_state = s;
  s_state.write(static_cast<int>(s));
}

void ControlUnit::resume(uint32_t steps) {
  m_reg_steps = steps;
  m_start_pending = true;
  m_start.notify(sc_core::SC_ZERO_TIME);
}

// CTRL: bit 1 drops the done interrupt; bit 0 starts a run of STEPS steps unless one runs.
void ControlUnit::write_ctrl(uint32_t v) {
  if (v & regs::kCtrlAck) set_irq(false);
  if ((v & regs::kCtrlStart) && (m_state == State::idle || m_state == State::done)) {
    m_start_pending = true;
    m_start.notify(sc_core::SC_ZERO_TIME);
  }
}

}  // namespace demvp::sc
