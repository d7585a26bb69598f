// The control unit's FSM (section 4.3.1, Fig. 8; the paper schedule's fixed-cycle column
// periods, section 5.2): the step loop, the dispatch of the contact check controller
// (section 4.3.9) and the force update, movement update and interface units under the functional
// engine's ordering rules, the bookkeeping of what idle units wait for, and the FSM's state for a
// checkpoint. Its units' names, wait causes, block RAMs and start order come from the unit table
// (sc_models/modules/unit_table.hpp). The class is declared in control_unit.hpp.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/work_source.hpp"
#include "modules/control_unit.hpp"
#include "modules/unit_table.hpp"

namespace demvp::sc {

namespace {
// The FSM's view of its four dispatched units, taken from the unit table
// (sc_models/modules/unit_table.hpp) by role, in the index order of ControlUnit::Unit: their
// names, what an idle unit waits for, the block RAMs of a start and the order of the starts.
enum CauseIndex { kInterface, kStepEnd, kContactCheck, kForceUpdate, kMovementUpdate, kSlot, kPeriod, kNCauses };
struct FsmNames {
  static constexpr int kN = 4;
  std::string unit_str[kN];
  std::string cause_str[kNCauses];
  const char* unit[kN];
  // What an idle unit waits for (account_waits): stable pointers, so that the FSM compares
  // causes by pointer and a cause restored from a checkpoint is the same pointer.
  // "period": the paper schedule's unit has finished its column and waits for the period's end.
  const char* cause[kNCauses];
  std::vector<int> brams[kN];  // the columns of a start on column k: k + each
  int order[kN];               // the start order (the table's start_rank)
};

const FsmNames& fsm_names() {
  static const FsmNames n = [] {
    FsmNames f;
    const FsmRole roles[FsmNames::kN] = {FsmRole::contact_check, FsmRole::force_update,
                                         FsmRole::movement_update, FsmRole::interface};
    int rank[FsmNames::kN];
    for (int u = 0; u < FsmNames::kN; ++u) {
      const UnitSpec& s = unit_with_role(roles[u]);
      f.unit_str[u] = s.fsm_name;
      f.brams[u] = s.bram_columns;
      rank[u] = s.start_rank;
      f.order[u] = u;
      if (s.bram_columns.empty() || s.bram_columns.size() > 3)
        throw std::logic_error("unit table: " + s.name + " must take one to three block RAMs");
    }
    std::stable_sort(f.order, f.order + FsmNames::kN, [&](int a, int b) { return rank[a] < rank[b]; });
    const std::string causes[kNCauses] = {f.unit_str[3], "step_end", f.unit_str[0], f.unit_str[1],
                                          f.unit_str[2], "slot", "period"};
    for (int i = 0; i < kNCauses; ++i) f.cause_str[i] = causes[i];
    for (int i = 0; i < kNCauses; ++i) f.cause[i] = f.cause_str[i].c_str();
    for (int u = 0; u < FsmNames::kN; ++u) f.unit[u] = f.unit_str[u].c_str();
    return f;
  }();
  return n;
}
}  // namespace

BlockRam* ControlUnit::slot_of(int column) const {
  const int s = m_slot[static_cast<size_t>(column)];
  return s < 0 ? nullptr : m_u.block_rams[static_cast<size_t>(s)];
}

ColumnUnit* ControlUnit::column_unit(int u) const {
  switch (u) {
    case kForceUpdateUnit: return m_u.force_update;
    case kMovementUpdateUnit: return m_u.movement_update;
    case kInterfaceUnit: return m_u.interface;
    default: return nullptr;  // the contact check units: through their controller
  }
}

// The block RAMs unit u touches for a job on (local) column `column`: the unit table's
// bram_columns, in slot order (ordered acquisition cannot deadlock).
RamSet ControlUnit::rams(int u, int column) const {
  RamSet r;
  int slot[3];
  for (int off : fsm_names().brams[u]) {
    const int c = column + off;
    if (c < 0 || c >= m_cols || m_slot[static_cast<size_t>(c)] < 0) continue;
    int i = r.n++;
    const int s = m_slot[static_cast<size_t>(c)];
    while (i > 0 && slot[i - 1] > s) {  // insertion by slot index
      slot[i] = slot[i - 1];
      r.ram[i] = r.ram[i - 1];
      --i;
    }
    slot[i] = s;
    r.ram[i] = m_u.block_rams[static_cast<size_t>(s)];
  }
  return r;
}

// The FSM's step loop, as a method: each activation collects the units that are done, starts
// what can start, books what the idle units wait for, and ends the step (and starts the next, in
// the same activation) once the last column is stored.
void ControlUnit::fsm() {
  if (!m_running) {
    if (!m_start_pending) return;
    m_start_pending = false;
    m_done_flag = false;
    m_run_steps = m_reg_steps;
    m_run_done = 0;
    if (m_run_steps == 0) {
      end_run();
      return;
    }
    m_running = true;
    begin_step();
  }
  // The jobs that end now, in the order of the starts (movement, force, contact check,
  // interface: the unit table's start_rank).
  for (int u : fsm_names().order) {
    if (ColumnUnit* c = column_unit(u)) c->end_if_due();
    else m_ccc.end_if_due();
  }
  const bool periods = m_schedule == Schedule::paper;
  for (;;) {
    collect();
    if (periods) dispatch_period();
    if (!(m_next_store >= m_cols && m_run[kInterfaceUnit] < 0)) {
      if (!periods) dispatch();
      account_waits();
      return;
    }
    account_waits();  // the step is over
    m_u.write_back->settle();  // its last job has ended: book it
    set_state(State::step_end);
    m_work->step_ends(m_owns_step_end);
    const sc_core::sc_time t = sim_now() - m_step_start;
    if (m_steps_done == 0 || t < m_step_time_min) m_step_time_min = t;
    if (t > m_step_time_max) m_step_time_max = t;
    ++m_steps_done;
    s_step.write(static_cast<int>(m_steps_done));
    const bool stop = m_stop && m_stop();
    if (m_step_hook) m_step_hook(m_steps_done, stop);
    if (stop || ++m_run_done >= m_run_steps) {
      end_run();
      return;
    }
    begin_step();
  }
}

void ControlUnit::end_run() {
  m_running = false;
  m_u.interface->release_banks();  // the host may take every bank back
  m_done_time = sim_now();
  m_done_flag = true;
  set_state(State::done);
  set_irq(true);
}

void ControlUnit::begin_step() {
  m_step_start = sim_now();
  m_cols = m_ncols;  // local indices 0..m_cols-1; global = m_first + local
  const size_t C = static_cast<size_t>(m_cols);
  for (auto* v : {&m_loaded, &m_cc, &m_fu, &m_mu, &m_stored}) v->assign(C, 0);
  m_slot.assign(C, -1);
  m_next_load = m_next_cc = m_next_fu = m_next_mu = m_next_store = 0;
  m_period = false;
  m_store_after_mu = m_load_after_mu = -1;
  for (StarveCache& c : m_starve_cache) c = StarveCache{};  // m_starve may have been replaced
  set_state(State::prime);
  account_waits();  // books the wait since the last step ended
  m_work->step_begins();
}

void ControlUnit::collect() {
  auto finished = [&](Unit u, bool idle) {
    const int k = m_run[u];
    if (k < 0 || !idle) return -1;
    m_run[u] = -1;
    m_last_end = u;
    return k;
  };
  int k;
  if ((k = finished(kContactCheckUnit, m_ccc.idle())) >= 0) m_cc[static_cast<size_t>(k)] = 1;
  if ((k = finished(kForceUpdateUnit, m_u.force_update->idle())) >= 0) m_fu[static_cast<size_t>(k)] = 1;
  if ((k = finished(kMovementUpdateUnit, m_u.movement_update->idle())) >= 0) m_mu[static_cast<size_t>(k)] = 1;
  if ((k = finished(kInterfaceUnit, m_u.interface->idle())) >= 0) {
    if (m_if_store) {
      m_stored[static_cast<size_t>(k)] = 1;
      if (m_store_step.empty()) m_store_step.assign(static_cast<size_t>(m_ncols), -1);
      m_store_step[static_cast<size_t>(k)] = m_steps_done;
      m_stored_event.notify(sc_core::SC_ZERO_TIME);
      slot_of(k)->clear();
      if (m_if_load >= 0) {  // the swap's load now holds the slot
        const size_t l = static_cast<size_t>(m_if_load);
        m_if_load = -1;
        m_loaded[l] = 1;
        m_u.block_rams[static_cast<size_t>(m_slot[l])]->assign(m_first + static_cast<int>(l));
      }
      m_slot[static_cast<size_t>(k)] = -1;
    } else {
      m_loaded[static_cast<size_t>(k)] = 1;
    }
  }
}

// The dataflow schedule: decides which units start which column now, then starts them in the
// order movement, force, contact check, interface, which is the write back's priority among jobs
// posted at the same instant and the order in which they take block-RAM ports
// (docs/architecture.md, "Processes and events"). The decisions do not depend on each other's
// starts.
void ControlUnit::dispatch() {
  auto loaded = [&](int c) { return c >= m_cols || m_loaded[static_cast<size_t>(c)]; };
  int if_col = -1, cc_col = -1, fu_col = -1, mu_col = -1;
  // Interface unit: a store that frees a slot first, else the next load into a free slot.
  if (m_run[kInterfaceUnit] < 0) {
    const int s = m_next_store;
    const bool store_ready = s < m_cols && m_mu[static_cast<size_t>(s)] && loaded(s + 1);
    int free_slot = -1;
    if (!store_ready && m_next_load < m_cols)
      for (size_t i = 0; i < m_u.block_rams.size() && free_slot < 0; ++i)
        if (m_u.block_rams[i]->free()) free_slot = static_cast<int>(i);
    if (store_ready) {
      m_if_store = true;
      if_col = s;
      ++m_next_store;
    } else if (free_slot >= 0) {
      const int l = m_next_load++;
      m_slot[static_cast<size_t>(l)] = free_slot;
      m_u.block_rams[static_cast<size_t>(free_slot)]->assign(m_first + l);
      m_if_store = false;
      if_col = l;
    }
    m_run[kInterfaceUnit] = if_col;
  }
  // Contact check controller: column c once c and c+1 are resident and c-1 is checked.
  if (m_run[kContactCheckUnit] < 0 && m_ccc.idle()) {
    const int c = m_next_cc;
    if (c < m_cols && loaded(c) && loaded(c + 1)) {
      cc_col = c;
      m_run[kContactCheckUnit] = c;
      ++m_next_cc;
    }
  }
  // Force update: column f once its neighbour lists are complete.
  if (m_run[kForceUpdateUnit] < 0) {
    const int f = m_next_fu;
    if (f < m_cols && m_cc[static_cast<size_t>(f)]) {
      fu_col = f;
      m_run[kForceUpdateUnit] = f;
      ++m_next_fu;
    }
  }
  // Movement update: column m once its forces are summed and column m+1 no longer reads it.
  if (m_run[kMovementUpdateUnit] < 0) {
    const int m = m_next_mu;
    if (m < m_cols && m_fu[static_cast<size_t>(m)] &&
        (m + 1 >= m_cols || m_fu[static_cast<size_t>(m + 1)])) {
      mu_col = m;
      m_run[kMovementUpdateUnit] = m;
      ++m_next_mu;
    }
  }
  if (m_next_cc > 0 && m_state == State::prime) set_state(State::stream);
  if (m_next_cc >= m_cols && m_state == State::stream) set_state(State::drain);
  start_units({cc_col, fu_col, mu_col, if_col}, false);
}

// Starts the units given a column (-1: none) in the unit table's start order, which is the
// write back's priority among jobs posted at the same instant and the order in which they take
// block-RAM ports (docs/architecture.md, "Processes and events"). The interface unit's job:
// its direction was set by the dispatch (dataflow), or a load (a period's start).
void ControlUnit::start_units(std::array<int, kUnits> col, bool periods) {
  for (int u : fsm_names().order) {
    const int k = col[static_cast<size_t>(u)];
    if (k < 0) continue;
    if (u == kContactCheckUnit) {
      m_ccc.start(m_first + k, rams(u, k));
    } else if (u == kInterfaceUnit && periods) {
      start_interface(k, false, -1);
    } else {
      if (u == kInterfaceUnit) m_u.interface->set_direction(m_if_store);
      column_unit(u)->start(m_first + k, rams(u, k));
    }
  }
}

// The paper schedule (section 5.2, Fig. 8): one column period after the other. At a period's
// start the contact check, force update and movement update units take their next column under
// the same ordering rules as dispatch(); the interface unit's job of the period is the swap that
// follows the movement update (store its column, load the next one into that slot), or, while
// the pipeline fills, a load into a free slot. The period ends when every unit is done.
void ControlUnit::dispatch_period() {
  if (m_period) {
    if (m_store_after_mu >= 0 && m_run[kMovementUpdateUnit] < 0) {
      const int k = m_store_after_mu;
      m_store_after_mu = -1;
      m_if_followed_mu = true;
      start_interface(k, true, m_load_after_mu);
    }
    if (m_store_after_mu >= 0) return;
    for (int u = 0; u < kUnits; ++u)
      if (m_run[u] >= 0) return;
    m_period = false;  // every unit has finished its column
    if (m_last_end >= 0)
      ++m_period_ends[m_last_end == kInterfaceUnit && m_if_followed_mu ? "movement_update+interface"
                                                            : fsm_names().unit[m_last_end]];
  }
  auto loaded = [&](int c) { return c >= m_cols || m_loaded[static_cast<size_t>(c)]; };
  int cc_col = -1, fu_col = -1, mu_col = -1, if_col = -1;
  if (m_next_cc < m_cols && loaded(m_next_cc) && loaded(m_next_cc + 1)) cc_col = m_next_cc++;
  if (m_next_fu < m_cols && m_cc[static_cast<size_t>(m_next_fu)]) fu_col = m_next_fu++;
  if (m_next_mu < m_cols && m_fu[static_cast<size_t>(m_next_mu)] &&
      (m_next_mu + 1 >= m_cols || m_fu[static_cast<size_t>(m_next_mu + 1)]))
    mu_col = m_next_mu++;
  m_load_after_mu = -1;
  if (mu_col >= 0) {
    m_store_after_mu = mu_col;  // columns are stored in order: mu_col is m_next_store
    if (m_next_load < m_cols) {
      m_load_after_mu = m_next_load++;
      m_slot[static_cast<size_t>(m_load_after_mu)] = m_slot[static_cast<size_t>(mu_col)];
    }
  } else if (m_next_load < m_cols) {
    for (size_t i = 0; i < m_u.block_rams.size() && if_col < 0; ++i)
      if (m_u.block_rams[i]->free()) {
        if_col = m_next_load++;
        m_slot[static_cast<size_t>(if_col)] = static_cast<int>(i);
        m_u.block_rams[i]->assign(m_first + if_col);
      }
  }
  if (cc_col < 0 && fu_col < 0 && mu_col < 0 && if_col < 0) return;  // the step is over
  m_period = true;
  m_if_followed_mu = false;
  m_last_end = -1;
  m_period_col[kContactCheckUnit] = cc_col;
  m_period_col[kForceUpdateUnit] = fu_col;
  m_period_col[kMovementUpdateUnit] = mu_col;
  m_period_col[kInterfaceUnit] = mu_col >= 0 ? mu_col : if_col;
  m_run[kContactCheckUnit] = cc_col;
  m_run[kForceUpdateUnit] = fu_col;
  m_run[kMovementUpdateUnit] = mu_col;
  if (m_next_cc > 0 && m_state == State::prime) set_state(State::stream);
  if (m_next_cc >= m_cols && m_state == State::stream) set_state(State::drain);
  start_units({cc_col, fu_col, mu_col, if_col}, true);
}

// The interface unit's job in the paper schedule: a load, or a store with the load of `load`
// (-1: none) into the same slot, through both of its ports.
void ControlUnit::start_interface(int column, bool store, int load) {
  m_if_store = store;
  m_if_load = load;
  m_run[kInterfaceUnit] = column;
  if (store) ++m_next_store;
  if (load >= 0) m_u.interface->set_swap(m_first + load);
  else m_u.interface->set_direction(store);
  BlockRam* slot = slot_of(column);
  m_u.interface->start(m_first + column, load >= 0 ? RamSet{slot, slot} : RamSet{slot});
}

// What each idle unit is waiting for, booked from the moment it started waiting.
void ControlUnit::account_waits() {
  const char* const* causes = fsm_names().cause;
  auto loaded = [&](int c) { return c >= m_cols || m_loaded[static_cast<size_t>(c)]; };
  const char* cause[kUnits] = {nullptr, nullptr, nullptr, nullptr};
  if (m_run[kContactCheckUnit] < 0)
    cause[kContactCheckUnit] = causes[m_next_cc < m_cols ? kInterface : kStepEnd];
  if (m_run[kForceUpdateUnit] < 0)
    cause[kForceUpdateUnit] = causes[m_next_fu < m_cols ? kContactCheck : kStepEnd];
  if (m_run[kMovementUpdateUnit] < 0)
    cause[kMovementUpdateUnit] = causes[m_next_mu < m_cols ? kForceUpdate : kStepEnd];
  if (m_run[kInterfaceUnit] < 0) {
    if (m_next_store >= m_cols) cause[kInterfaceUnit] = causes[kStepEnd];
    else if (m_next_load < m_cols) cause[kInterfaceUnit] = causes[kSlot];
    else cause[kInterfaceUnit] = causes[m_mu[static_cast<size_t>(m_next_store)] && !loaded(m_next_store + 1)
                                  ? kInterface : kMovementUpdate];
  }
  if (m_schedule == Schedule::paper) {
    // A unit that has finished its column waits for the period's end; the interface unit's
    // next job always follows a movement update.
    for (int u = 0; u < kUnits; ++u)
      if (m_run[u] < 0 && m_period && m_period_col[u] >= 0) cause[u] = causes[kPeriod];
    if (m_run[kInterfaceUnit] < 0 && (m_store_after_mu >= 0 || !m_period || m_period_col[kInterfaceUnit] < 0))
      cause[kInterfaceUnit] = causes[m_next_store >= m_cols ? kStepEnd : kMovementUpdate];
  }
  const sc_core::sc_time now = sim_now();
  for (int u = 0; u < kUnits; ++u) {
    if (cause[u] == m_wait_cause[u]) continue;  // literals: pointer identity is enough
    if (m_wait_cause[u]) book_starve(u, m_wait_cause[u], now - m_wait_since[u]);
    if (cause[u] == causes[kSlot]) ++m_slot_waits;
    m_wait_cause[u] = cause[u];
    m_wait_since[u] = now;
  }
}

// m_starve[unit].add(cause, t), through pointers to the map's nodes (stable while no entry is
// erased) instead of two string-keyed lookups per change of cause.
void ControlUnit::book_starve(int unit, const char* cause, const sc_core::sc_time& t) {
  StarveCache& c = m_starve_cache[unit];
  if (!c.ledger) c.ledger = &m_starve[fsm_names().unit[unit]];  // the unit's entry exists from its first wait
  if (t <= sc_core::SC_ZERO_TIME) return;
  for (int i = 0; i < c.n; ++i)
    if (c.cause[i] == cause) {
      *c.slot[i] += t;
      return;
    }
  sc_core::sc_time& slot = c.ledger->by_cause[cause];
  if (c.n < StarveCache::kCauses) {
    c.cause[c.n] = cause;
    c.slot[c.n++] = &slot;
  }
  slot += t;
}

void ControlUnit::checkpoint(Archive& ar) {
  FpgaUnit::checkpoint(ar);
  const char* const* causes = fsm_names().cause;
  for (int u = 0; u < kUnits; ++u) {
    if (!ar.is_loading() && m_run[u] >= 0)
      throw std::logic_error(std::string(name()) + ": checkpoint while a unit is running");
    int cause = -1;
    if (!ar.is_loading() && m_wait_cause[u])
      for (int i = 0; i <= kPeriod; ++i)
        if (m_wait_cause[u] == causes[i]) cause = i;
    ar & cause & m_wait_since[u];
    if (ar.is_loading()) {
      if (cause < -1 || cause > kPeriod)
        throw ArchiveError("the checkpoint is corrupted (wait cause " + std::to_string(cause) + ")");
      m_wait_cause[u] = cause < 0 ? nullptr : causes[cause];
    }
  }
  ar & m_steps_done & m_step_time_min & m_step_time_max & m_starve & m_slot_waits & m_store_step & m_done_time & m_done_flag;
  ar & m_period_ends;
  if (ar.is_loading()) {
    s_step.write(static_cast<int>(m_steps_done));
    for (StarveCache& c : m_starve_cache) c = StarveCache{};  // m_starve was replaced
  }
}

}  // namespace demvp::sc
