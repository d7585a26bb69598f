// The control unit's module: construction, the interrupt line, the state signal, the restart
// and the host's registers. Its FSM (section 4.3.1, Fig. 8) is in
// sc_models/modules/control_fsm.cpp.
#include "modules/control_unit.hpp"

#include <cstring>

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

void ControlUnit::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  delay += period();  // one register access per fast-clock cycle
  transport_dbg(gp);
}

unsigned ControlUnit::transport_dbg(tlm::tlm_generic_payload& gp) {
  const uint64_t a = gp.get_address();
  if (gp.get_data_length() != 4 || (a & 3) != 0 || a > kRegBytes - 4) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  uint32_t v = 0;
  if (gp.is_write()) {
    std::memcpy(&v, gp.get_data_ptr(), 4);
    if (a == kRegCtrl) {
      if (v & 2u) set_irq(false);
      if ((v & 1u) && (m_state == State::idle || m_state == State::done)) {
        m_start_pending = true;
        m_start.notify(sc_core::SC_ZERO_TIME);
      }
    } else if (a == kRegSteps) {
      m_reg_steps = v;
    } else {
      gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);  // read-only register
      return 0;
    }
  } else {
    if (a == kRegCtrl) v = 0;
    else if (a == kRegSteps) v = m_reg_steps;
    else if (a == kRegStatus) v = (m_done_flag ? 1u : 0u) | (m_state != State::idle && m_state != State::done ? 2u : 0u);
    else v = static_cast<uint32_t>(m_steps_done);
    std::memcpy(gp.get_data_ptr(), &v, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
  return 4;
}

}  // namespace demvp::sc
