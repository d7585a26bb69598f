#include "top/report.hpp"

#include "top/sram_faults.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace demvp {

namespace {

// Seconds of a simulated time: its count of resolution steps divided by the steps in a second
// (both exact), so that the figure is the double nearest the decimal time (0.0067923608347 s,
// not sc_time::to_seconds()'s product 0.006792360834700001).
double secs(const sc_core::sc_time& t) {
  static const double per_second = std::round(1.0 / sc_core::sc_get_time_resolution().to_seconds());
  return static_cast<double>(t.value()) / per_second;
}

// A simulated time over n, in seconds, rounded once (the exact quotient's nearest double).
double secs_per(const sc_core::sc_time& t, int64_t n) {
  static const double per_second = std::round(1.0 / sc_core::sc_get_time_resolution().to_seconds());
  return static_cast<double>(t.value()) / (per_second * static_cast<double>(n));
}

Json stalls_json(const sc::StallLedger& own, const sc::StallLedger* starve) {
  Json j = Json::object();
  std::map<std::string, double> all;
  for (const auto& [c, t] : own.by_cause) all[c] += secs(t);
  if (starve)
    for (const auto& [c, t] : starve->by_cause) all["waiting_for_" + c] += secs(t);
  for (const auto& [c, t] : all) j[c] = t;
  return j;
}

Json energy_json(const MechanicalEnergy& m) {
  Json j = Json::object();
  j["kinetic_j"] = m.kinetic;
  j["rotational_j"] = m.rotational;
  j["potential_gravity_j"] = m.potential_gravity;
  j["total_j"] = m.total();
  return j;
}

}  // namespace

MechanicalEnergy mechanical_energy(const hw::EngineView& e) {
  // From the records (as ColumnEngine::snapshot converts them), without copying the state.
  const hw::Constants& k = e.constants();
  const Physics& p = e.physics();
  const double d = k.diameter_m, dt = k.dt, lp = k.fmt.pos.lsb(), lv = k.fmt.vel.lsb();
  MechanicalEnergy m;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c)) {
      const double vx = r.vx * lv * d / dt, vy = r.vy * lv * d / dt, w = r.w * lv / dt;
      m.kinetic += 0.5 * p.mass * (vx * vx + vy * vy);
      m.rotational += 0.5 * p.inertia * w * w;
      m.potential_gravity += p.mass * p.gravity * (static_cast<double>(r.y) * lp * d + p.height / 2);
    }
  return m;
}

namespace {

// The report's blocks, each appending its members in the order the report lists them.

// The configuration as an object: {"section": {"key": value}}, a value that reads whole as a
// number as a number, any other (max, auto, fit, the enumerations) as its text.
Json configuration_json(const std::string& text) {
  Json c = Json::object();
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    const size_t a = line.find_first_not_of(" \t");
    if (a == std::string::npos || line[a] == '#' || line[a] == ';') continue;
    if (line[a] == '[') {
      section = line.substr(a + 1, line.find(']') - a - 1);
      c[section] = Json::object();
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos || section.empty()) continue;
    auto trim = [](std::string t) {
      t.erase(0, t.find_first_not_of(" \t"));
      t.erase(t.find_last_not_of(" \t\r") + 1);
      return t;
    };
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    char* end = nullptr;
    const double d = std::strtod(value.c_str(), &end);
    const bool number = !value.empty() && *end == 0 && std::isfinite(d);
    const bool integral = number && value.find_first_not_of("-0123456789") == std::string::npos;
    if (integral) c[section][key] = static_cast<int64_t>(std::strtoll(value.c_str(), nullptr, 10));
    else if (number) c[section][key] = d;
    else c[section][key] = value;
  }
  return c;
}

// What ran: the counts, the configuration, the warnings and the phases' times.
void add_run(Json& r, PlatformTop& top, const RunInfo& info, int64_t steps) {
  const hw::EngineView& e = top.engine();
  const auto& ph = top.host().phases();
  const double compute = secs(ph.compute);
  r["complete"] = info.complete;
  r["software_on_host"] = info.software_on_host;
  r["particles"] = static_cast<int64_t>(e.particles());
  r["particles_at_start"] = static_cast<int64_t>(e.particles() + static_cast<int64_t>(e.stats().lost.size()));
  r["steps"] = steps;
  r["boards"] = top.boards();
  r["columns"] = e.columns();
  r["config"] = info.config_text;
  Json w = Json::array();
  for (const std::string& s : info.warnings) w.push_back(s);
  r["warnings"] = w;
  r["simulated_time_s"] = secs(ph.total);
  r["time_per_step_s"] = steps > 0 ? secs_per(ph.compute, steps) : 0.0;
  Json p = Json::object();
  p["download_s"] = secs(ph.download);
  p["compute_s"] = compute;
  p["readback_s"] = secs(ph.readback);
  r["phases"] = p;
  if (steps > 0) {
    sc::ControlUnit& cu = top.board(0).control();
    Json st = Json::object();
    st["min_s"] = secs(cu.step_time_min());
    st["max_s"] = secs(cu.step_time_max());
    r["fpga_step_time"] = st;
  }
}

// Board 0's units, one block each from the unit table (sc_models/modules/unit_table.hpp), in
// its order: clock, busy time, utilisation over the compute phase, jobs, stalls by cause (its
// own and, under waiting_for_<unit>, the FSM's view of what it waited for), and the unit's own
// figures.
void add_units(Json& r, sc::Board& b, double compute) {
  const auto& starve = b.control().starvation();
  Json units = Json::object();
  for (const sc::Board::Unit& bu : b.units()) {
    const sc::FpgaUnit& u = *bu.unit;
    const auto it = bu.spec->fsm_name.empty() ? starve.end() : starve.find(bu.spec->fsm_name);
    Json j = Json::object();
    j["clock_hz"] = u.clock_hz();
    j["busy_s"] = secs(u.busy_time());
    j["utilisation"] = compute > 0 ? secs(u.busy_time()) / compute : 0.0;
    j["jobs"] = u.jobs();
    j["stalls"] = stalls_json(u.stalls(), it == starve.end() ? nullptr : &it->second);
    if (bu.spec->figures)
      for (const sc::UnitFigure& f : bu.spec->figures(u)) j[f.name] = f.value;
    units[bu.name] = j;
  }
  r["units"] = units;
}

// The unit that binds. Paper schedule: the unit (or the movement + interface path) that ended
// the most column periods sets the pace; dataflow: the busiest unit (replica 0 for a row of
// several), in the unit table's order.
void add_binding(Json& r, sc::Board& b) {
  sc::ControlUnit& cu = b.control();
  std::string binding;
  double most = -1;
  for (const sc::Board::Unit& bu : b.units())
    if (bu.replica == 0 && bu.spec->binding_candidate && secs(bu.unit->busy_time()) > most) {
      most = secs(bu.unit->busy_time());
      binding = bu.spec->name;
    }
  if (cu.schedule() != Schedule::paper) {
    r["binding_unit"] = binding;
    return;
  }
  auto unit_of = [](const std::string& fsm_name) {
    for (const sc::UnitSpec& s : sc::unit_table())
      if (s.fsm_name == fsm_name) return s.name;
    return fsm_name;
  };
  Json pe = Json::object();
  uint64_t ends = 0;
  for (const auto& [who, n] : cu.period_ends()) {
    pe[who] = n;
    if (n > ends) {
      ends = n;
      const size_t plus = who.find('+');
      binding = plus == std::string::npos ? unit_of(who)
                                          : unit_of(who.substr(0, plus)) + "+" + unit_of(who.substr(plus + 1));
    }
  }
  r["column_periods"] = pe;
  r["binding_unit"] = binding;
}

// Board 0's block-RAM column slots and SRAM banks.
void add_memories(Json& r, sc::Board& b, double compute) {
  r["sram_record_bytes"] = static_cast<int64_t>(b.record().bytes());  // docs/record-layout.md
  Json bram = Json::array();
  for (int i = 0; i < sc::Board::kBramSlots; ++i) {
    Json j = Json::object();
    j["occupied_s"] = secs(b.bram(i).occupied_time());
    j["occupancy"] = compute > 0 ? secs(b.bram(i).occupied_time()) / compute : 0.0;
    j["port_wait_s"] = secs(b.bram(i).port_wait());
    j["port_conflicts"] = b.bram(i).conflicts();
    bram.push_back(j);
  }
  r["bram_slots"] = bram;
  r["bram_slot_waits"] = b.control().slot_waits();
  Json banks = Json::array();
  for (int i = 0; i < b.banks(); ++i) {
    Json j = Json::object();
    const auto& f = b.bank(i).stats(sc::Owner::fpga);
    const auto& h = b.bank(i).stats(sc::Owner::host);
    j["fpga_wait_s"] = secs(f.wait_time);
    j["host_wait_s"] = secs(h.wait_time);
    j["fpga_bytes"] = f.bytes_read + f.bytes_written;
    j["host_bytes"] = h.bytes_read + h.bytes_written;
    banks.push_back(j);
  }
  r["sram_banks"] = banks;
}

// Several boards: each board's compute and barrier time (section 6).
Json boards_json(PlatformTop& top) {
  const auto& bt = top.host().board_times();
  Json boards = Json::array();
  for (int i = 0; i < top.boards(); ++i) {
    Json j = Json::object();
    j["first_column"] = top.board(i).first_column();
    j["columns"] = top.board(i).columns();
    j["compute_s"] = secs(bt[static_cast<size_t>(i)].compute);
    j["barrier_wait_s"] = secs(bt[static_cast<size_t>(i)].barrier_wait);
    j["bytes_sent"] = bt[static_cast<size_t>(i)].bytes_sent;
    j["movement_update_busy_s"] = secs(top.board(i).movement_update().busy_time());
    double bank_wait = 0;
    for (int k = 0; k < top.board(i).banks(); ++k)
      bank_wait += secs(top.board(i).bank(k).stats(sc::Owner::fpga).wait_time);
    j["fpga_sram_wait_s"] = bank_wait;
    double starve = 0;
    for (const auto& [unit, led] : top.board(i).control().starvation())
      if (unit == "movement_update")
        for (const auto& [cause, t] : led.by_cause)
          if (cause != "step_end") starve += secs(t);
    j["movement_update_starved_s"] = starve;
    boards.push_back(j);
  }
  return boards;
}

// Several boards: the edge exchange (section 6.1, Eq. 6), its per-step rows and the resource that
// binds; one board: binding_resource only.
void add_exchange(Json& r, PlatformTop& top, int64_t steps, double compute) {
  if (top.boards() <= 1) {
    r["binding_resource"] = "board_compute";
    return;
  }
  r["boards_detail"] = boards_json(top);
  const auto& x = top.host().exchange();
  Json ex = Json::object();
  ex["bytes"] = x.bytes;
  ex["bytes_per_step"] = steps > 0 ? static_cast<double>(x.bytes) / static_cast<double>(steps) : 0.0;
  ex["transfers"] = x.transfers;
  ex["hidden_share"] = x.bytes > 0 ? static_cast<double>(x.hidden_bytes) / static_cast<double>(x.bytes) : 1.0;
  ex["exposed_s"] = secs(x.exposed);
  ex["bank_wait_s"] = secs(x.bank_wait);
  // Through host memory every column crosses the bus twice (read from its board, written into
  // the neighbour: Eq. 6's four column transfers per board): `bytes` counts each column once,
  // `bus_bytes` what the bus carried, `transfers` the DMA jobs. Board to board (peer) the two
  // byte counts are equal and the report keeps its earlier members only.
  const Config& c = top.config();
  if (c.platform.exchange == ExchangePath::host) {
    ex["path"] = "host";
    ex["columns"] = x.columns;
    ex["bus_bytes"] = x.bus_bytes;
    ex["bus_bytes_per_step"] =
        steps > 0 ? static_cast<double>(x.bus_bytes) / static_cast<double>(steps) : 0.0;
  }
  // Eq. 6 for the same column capacity, as an independent bound on what was moved.
  ex["eq6_bytes_per_step"] = static_cast<double>(top.record_bytes()) * c.fpga.bram_capacity * 4.0 * top.boards();
  // The share of the compute phase the bus spent moving edge columns (its bandwidth and
  // per-transaction overhead applied to what was moved): above 10 % the bus binds, through
  // exposed transfers and through SRAM banks the FPGAs wait for while the host holds them.
  const double bus_s = static_cast<double>(x.bus_bytes) / c.pci.bus_bandwidth +
                       static_cast<double>(x.transfers) * c.pci.transaction_overhead;
  ex["bus_share_of_compute"] = compute > 0 ? bus_s / compute : 0.0;
  r["exchange"] = ex;
  // Per step: the step's length, the slowest board, the longest barrier wait, the
  // bytes moved and the share hidden behind computation.
  Json rows = Json::array();
  for (const auto& row : top.host().step_rows()) {
    Json j = Json::object();
    j["time_s"] = secs(row.time);
    j["slowest_compute_s"] = secs(row.slowest_compute);
    j["barrier_wait_max_s"] = secs(row.barrier_wait_max);
    j["bytes"] = row.bytes;
    j["hidden_share"] = row.bytes ? static_cast<double>(row.hidden_bytes) / static_cast<double>(row.bytes) : 1.0;
    rows.push_back(j);
  }
  r["per_step"] = rows;
  r["binding_resource"] = compute > 0 && bus_s > 0.1 * compute ? "pci_bus" : "board_compute";
}

Json particle_list_json(const std::vector<hw::LostParticle>& list, size_t max) {
  Json out = Json::array();
  for (size_t i = 0; i < list.size() && i < max; ++i) {
    Json l = Json::object();
    l["id"] = static_cast<int64_t>(list[i].id);
    l["step"] = list[i].step;
    l["column"] = list[i].column;
    l["reason"] = list[i].reason;
    out.push_back(l);
  }
  return out;
}

// What went wrong in the physics (docs/robustness.md) and the engine's work counts.
void add_failures_and_work(Json& r, const hw::EngineView& e) {
  const hw::EngineStats& s = e.stats();
  r["lost_particles"] = static_cast<uint64_t>(s.lost.size());
  r["lost_list"] = particle_list_json(s.lost, 1000);
  r["lost_list_truncated"] = s.lost.size() > 1000;
  // Particles leaving the domain (kept and misplaced by the hardware, not lost), sorted by step
  // and id so that the list does not depend on the order the boards ran in.
  std::vector<hw::LostParticle> left = s.left_domain;
  std::stable_sort(left.begin(), left.end(), [](const hw::LostParticle& a, const hw::LostParticle& b) {
    return a.step != b.step ? a.step < b.step : a.id < b.id;
  });
  r["domain_exits"] = s.domain_exits;
  r["position_clamps"] = s.position_clamps;
  r["particles_outside_domain"] = e.outside_domain();
  r["domain_exit_list"] = particle_list_json(left, left.size());
  r["domain_exit_list_truncated"] = left.size() >= hw::EngineStats::kMaxListed;
  // Steps whose contact check found nothing although discs overlapped (an independent grid).
  Json missed = Json::array();
  for (const hw::MissedContactStep& m : s.missed_contacts) {
    Json j = Json::object();
    j["step"] = m.step;
    j["overlapping_pairs"] = m.pairs;
    j["first_pair"] = Json::array({static_cast<int64_t>(m.id_a), static_cast<int64_t>(m.id_b)});
    missed.push_back(j);
  }
  r["missed_contact_steps"] = s.missed_contact_steps;
  r["missed_contact_list"] = missed;
  r["slot_overflows"] = s.slot_overflows;
  r["slot_overflows_touching"] = s.slot_overflow_touching;
  // Only under fpga.slot_policy = nearest (under `first` nothing is displaced).
  if (e.config().fpga.slot_policy == SlotPolicy::nearest) {
    r["slot_replacements"] = s.slot_replacements;
    r["slot_replacements_touching"] = s.slot_replaced_touching;
  }
  // Only under fpga.slot_policy = sector: shear histories a sector gave to another neighbour
  // (dropped) or that no candidate took (orphaned), docs/record-layout.md.
  if (e.config().fpga.slot_policy == SlotPolicy::sector) {
    r["sector_histories_dropped"] = s.sector_history_dropped;
    r["sector_histories_orphaned"] = s.sector_history_orphaned;
  }
  r["reference_aliases"] = s.ref_aliases;
  // Records read from SRAM that no longer named a particle (a flipped bit: --inject-fault).
  r["sram_corrupt_ids"] = s.sram_bad_ids;
  r["sram_corrupt_refs"] = s.sram_bad_refs;
  Json sat = Json::object();
  sat["total"] = s.saturations.total();
  for (int i = 0; i < static_cast<int>(hw::Sat::count); ++i)
    sat[hw::sat_name(static_cast<hw::Sat>(i))] = s.saturations[static_cast<hw::Sat>(i)];
  r["saturations"] = sat;
  Json work = Json::object();
  work["pair_checks"] = s.pair_checks;
  work["candidates"] = s.candidates;
  work["contacts_evaluated"] = s.contacts_evaluated;
  work["touching"] = s.touching;
  work["wall_contacts"] = s.wall_contacts;
  work["reboxed"] = s.reboxed;
  work["boundary_moves"] = s.boundary_moves;
  work["boundary_clamps"] = s.boundary_clamps;
  work["max_column_population"] = s.max_column_population;
  r["work"] = work;
}

// The float reference on the host cost model, the mechanical energy, the wall time.
void add_software_and_energy(Json& r, PlatformTop& top, const RunInfo& info) {
  const double total = secs(top.host().phases().total);
  if (info.software_run) {
    r["software_time_s"] = info.software_time_s;
    r["speedup"] = total > 0 ? info.software_time_s / total : 0.0;
    Json sw = Json::object();
    sw["pair_checks"] = info.software_counts.pair_checks;
    sw["contacts"] = info.software_counts.contacts;
    sw["wall_contacts"] = info.software_counts.wall_contacts;
    sw["position_updates"] = info.software_counts.position_updates;
    sw["reboxes"] = info.software_counts.reboxes;
    r["software_work"] = sw;
  } else {
    r["software_time_s"] = Json();
    r["speedup"] = Json();
  }
  const hw::EngineView& e = top.engine();
  Json energy = Json::object();
  energy["start"] = energy_json(info.energy_at_start);
  energy["end"] = energy_json(mechanical_energy(e));
  r["energy"] = energy;
  // A closed system (walls and gravity conserve energy) with damping can only lose mechanical
  // energy; the end figure leaves the contact springs out, so it is at most the true end energy.
  // More than 1 % above the start means the integration added energy (an unstable dashpot, a
  // datapath rounding bias): counted, since nothing in the hardware would show it.
  const Config& c = top.config();
  const double e0 = info.energy_at_start.total(), e1 = mechanical_energy(e).total();
  const bool damped = c.physics.local_damping > 0 || c.physics.gamma_n > 0;
  r["energy_finite"] = std::isfinite(e0) && std::isfinite(e1);
  r["energy_gain"] = damped && std::isfinite(e0) && std::isfinite(e1) && e1 > e0 * 1.01 + 1e-300;
  if (info.reference_nonfinite >= 0) r["reference_nonfinite"] = info.reference_nonfinite;
  else r["reference_nonfinite"] = Json();
  r["wall_time_s"] = info.wall_time_s;
}

}  // namespace

Json make_report(PlatformTop& top, const RunInfo& info) {
  const double compute = secs(top.host().phases().compute);
  // --software-on-host: the steps are the host's (the boards did none).
  const ReferenceSim* host_run = info.software_on_host && top.software() ? top.software()->reference() : nullptr;
  const int64_t steps = host_run ? host_run->steps_done() : top.board(0).control().steps_done();
  Json r = Json::object();
  if (!info.run.is_null()) r["run"] = info.run;
  add_run(r, top, info, steps);
  add_units(r, top.board(0), compute);
  add_binding(r, top.board(0));
  add_memories(r, top.board(0), compute);
  add_exchange(r, top, steps, compute);
  Json pci = Json::object();
  pci["bytes"] = top.bus().total_bytes();
  pci["busy_s"] = secs(top.bus().busy_time());
  pci["utilisation"] = top.bus().utilisation(top.host().phases().total);
  r["pci"] = pci;
  add_failures_and_work(r, top.engine());
  add_software_and_energy(r, top, info);
  // Every warning the summary prints: the generator's, then the failures that change the physics.
  for (const std::string& f : physics_failures(r)) r["warnings"].push_back(f);
  if (!top.fault_injector().faults().empty()) {  // --inject-fault: each fault, where it landed and what it changed
    Json faults = Json::array();
    for (const FaultInjector::Fault& f : top.fault_injector().faults()) faults.push_back(fault_json(top, f));
    r["faults"] = faults;
  }
  // Last, so that a reader looking for a report member by name meets the report's own first.
  r["configuration"] = configuration_json(info.config_text);
  return r;
}

std::vector<std::string> physics_failures(const Json& r) {
  std::vector<std::string> out;
  auto count = [&](const char* key, const char* what) {
    const int64_t n = integer(r, key);
    if (n > 0) out.push_back(std::to_string(n) + " " + what);
  };
  count("lost_particles", "lost particles");
  count("slot_overflows_touching", "true contacts refused for want of a contact slot");
  if (!field(r, "slot_replacements_touching").is_null())
    count("slot_replacements_touching", "true contacts displaced from their slot by a nearer candidate");
  const int64_t sat = integer(r, "saturations", "total");
  if (sat > 0) out.push_back(std::to_string(sat) + " fixed-point saturations");
  count("reference_aliases", "reference aliases");
  count("sram_corrupt_ids", "SRAM records whose particle identity was corrupted");
  count("sram_corrupt_refs", "SRAM contact references that were corrupted");
  count("domain_exits", "domain exits");
  count("position_clamps", "position clamps");
  count("missed_contact_steps", "steps with overlaps but no contacts found");
  if (!field(r, "reference_nonfinite").is_null())
    count("reference_nonfinite", "particles with a non-finite float-reference state (its speedup is meaningless)");
  if (!num(r, "energy_finite")) out.push_back("a non-finite mechanical energy");
  if (num(r, "energy_gain"))
    out.push_back("mechanical energy grew in a damped closed system (start " +
                  std::to_string(num(r, "energy", "start", "total_j")) + " J, end " +
                  std::to_string(num(r, "energy", "end", "total_j")) + " J)");
  return out;
}

namespace {
// A duration in the unit that reads best: s from 1 s, ms from 1 ms, us below.
std::string dur(double t) {
  char b[48];
  const double a = t < 0 ? -t : t;
  if (a == 0) std::snprintf(b, sizeof b, "0 s");
  else if (a >= 1) std::snprintf(b, sizeof b, "%.6g s", t);
  else if (a >= 1e-3) std::snprintf(b, sizeof b, "%.6g ms", t * 1e3);
  else std::snprintf(b, sizeof b, "%.4g us", t * 1e6);
  return b;
}
}  // namespace

namespace {

// The printed summary, written block by block (as make_report builds the report).
class Summary {
 public:
  explicit Summary(const Json& r) : r(r) {}
  template <class... V>
  void line(const char* fmt, V... v) {
    std::snprintf(buf, sizeof buf, fmt, v...);
    o << buf;
  }
  static std::string d(const Json& j) { return dur(num(j)); }
  static long long ll(const Json& j) { return static_cast<long long>(integer(j)); }
  void warnings() {
    for (const Json& w : elements(field(r, "warnings"))) o << "warning: " << text(w) << "\n";
  }
  const Json& r;
  std::ostringstream o;

 private:
  char buf[512];
};

// --software-on-host: no board ran; the host's float reference, timed by its cost model.
void summary_host(Summary& s) {
  const Json& r = s.r;
  s.line("demvp host software: %lld particles, %lld steps on the host CPU (float reference, host cost model; "
         "no board)%s\n",
         s.ll(field(r, "particles_at_start")), s.ll(field(r, "steps")), num(r, "complete") ? "" : "  [INCOMPLETE]");
  s.warnings();
  const int64_t steps = integer(r, "steps");
  s.line("simulated host time: %s (%s per step)\n", s.d(field(r, "software_time_s")).c_str(),
         dur(steps > 0 ? num(r, "software_time_s") / static_cast<double>(steps) : 0).c_str());
  const Json& w = field(r, "software_work");
  s.line("host work: %lld pair checks, %lld contacts, %lld wall contacts, %lld position updates, %lld reboxes\n",
         s.ll(field(w, "pair_checks")), s.ll(field(w, "contacts")), s.ll(field(w, "wall_contacts")),
         s.ll(field(w, "position_updates")), s.ll(field(w, "reboxes")));
  s.line("wall time: %s\n", dur(num(r, "wall_time_s")).c_str());
}

// What ran, the warnings, the times and the binding unit.
void summary_run(Summary& s) {
  const Json& r = s.r;
  const int64_t n = integer(r, "particles"), n0 = integer(r, "particles_at_start");
  const std::string of_start = n == n0 ? "" : " (of " + std::to_string(n0) + " at start)";
  s.line("demvp platform: %lld particles%s, %lld steps, %lld board(s), %lld columns%s\n",
         static_cast<long long>(n), of_start.c_str(), s.ll(field(r, "steps")), s.ll(field(r, "boards")),
         s.ll(field(r, "columns")), num(r, "complete") ? "" : "  [INCOMPLETE]");
  s.warnings();
  const Json& ph = field(r, "phases");
  s.line("simulated hardware time: %s (download %s, compute %s, read-back %s)\n",
         s.d(field(r, "simulated_time_s")).c_str(), s.d(field(ph, "download_s")).c_str(),
         s.d(field(ph, "compute_s")).c_str(), s.d(field(ph, "readback_s")).c_str());
  s.line("time per step: %s; binding unit: %s\n", s.d(field(r, "time_per_step_s")).c_str(),
         text(r, "binding_unit").c_str());
}

// Board 0's units, memories and the PCI bus.
void summary_units(Summary& s) {
  const Json& r = s.r;
  s.o << "units (busy, utilisation, stalls):\n";
  for (const auto& [name, u] : members(field(r, "units")).items()) {
    s.line("  %-24s %12s %6.1f %%", name.c_str(), s.d(field(u, "busy_s")).c_str(), 100 * num(u, "utilisation"));
    for (const auto& [cause, t] : members(field(u, "stalls")).items())
      s.line("  %s %s", cause.c_str(), dur(num(t)).c_str());
    s.o << "\n";
  }
  s.o << "block RAM slots (occupancy, port waits):";
  for (const Json& b : elements(field(r, "bram_slots")))
    s.line(" %.0f%%/%s", 100 * num(b, "occupancy"), s.d(field(b, "port_wait_s")).c_str());
  s.line("; slot waits %lld\n", s.ll(field(r, "bram_slot_waits")));
  s.o << "SRAM bank waits (fpga/host):";
  for (const Json& b : elements(field(r, "sram_banks")))
    s.line(" %s/%s", s.d(field(b, "fpga_wait_s")).c_str(), s.d(field(b, "host_wait_s")).c_str());
  s.o << "\n";
  const Json& pci = field(r, "pci");
  s.line("PCI: %lld bytes, utilisation %.2f %%; binding resource: %s\n", s.ll(field(pci, "bytes")),
         100 * num(pci, "utilisation"), text(r, "binding_resource").c_str());
  s.o << "(binding unit: on board 0, the unit or path that ended the most column periods (paper schedule)\n"
         " or the busiest unit (dataflow); binding resource: board_compute when the boards' own work sets\n"
         " the step, pci_bus when edge exchanges take over 10 % of it)\n";
}

// Several boards: the edge exchange and each board's times.
void summary_exchange(Summary& s) {
  const Json& r = s.r;
  if (field(r, "exchange").is_null()) return;
  const Json& x = field(r, "exchange");
  if (field(x, "path").is_null())
    s.line("edge exchange: %.6g bytes/step (Eq. 6 bound %.6g), %.1f %% hidden behind computation, "
           "%s exposed\n", num(x, "bytes_per_step"), num(x, "eq6_bytes_per_step"),
           100 * num(x, "hidden_share"), s.d(field(x, "exposed_s")).c_str());
  else
    s.line("edge exchange through host memory: %.6g column bytes/step, %.6g bus bytes/step (Eq. 6 bound "
           "%.6g), %.1f %% hidden behind computation, %s exposed\n", num(x, "bytes_per_step"),
           num(x, "bus_bytes_per_step"), num(x, "eq6_bytes_per_step"),
           100 * num(x, "hidden_share"), s.d(field(x, "exposed_s")).c_str());
  int board = 0;
  for (const Json& b : elements(field(r, "boards_detail")))
    s.line("  board %d: columns %lld from %lld, compute %s, barrier wait %s, SRAM bank wait %s, "
           "movement unit starved %s\n",
           board++, s.ll(field(b, "columns")), s.ll(field(b, "first_column")), s.d(field(b, "compute_s")).c_str(),
           s.d(field(b, "barrier_wait_s")).c_str(), s.d(field(b, "fpga_sram_wait_s")).c_str(),
           s.d(field(b, "movement_update_starved_s")).c_str());
}

// At most ten particles of a list, then "...".
void summary_particles(Summary& s, const char* list, const char* what) {
  int shown = 0;
  for (const Json& l : elements(field(s.r, list))) {
    if (shown++ == 10) {
      s.o << "    ...\n";
      break;
    }
    s.line("    %s %lld at step %lld, column %lld: %s\n", what, s.ll(field(l, "id")), s.ll(field(l, "step")),
           s.ll(field(l, "column")), text(l, "reason").c_str());
  }
}

// What went wrong in the physics (docs/robustness.md).
void summary_failures(Summary& s) {
  const Json& r = s.r;
  s.line("lost particles: %lld; contact-slot overflows: %lld (%lld true contacts); fixed-point saturations: %lld\n",
         s.ll(field(r, "lost_particles")), s.ll(field(r, "slot_overflows")), s.ll(field(r, "slot_overflows_touching")),
         s.ll(field(r, "saturations", "total")));
  if (!field(r, "slot_replacements").is_null())
    s.line("contacts displaced by nearer candidates (fpga.slot_policy = nearest): %lld (%lld true contacts)\n",
           s.ll(field(r, "slot_replacements")), s.ll(field(r, "slot_replacements_touching")));
  if (!field(r, "sector_histories_dropped").is_null())
    s.line("shear histories (fpga.slot_policy = sector): %lld given to another neighbour and dropped, %lld left "
           "in a sector no candidate took\n",
           s.ll(field(r, "sector_histories_dropped")), s.ll(field(r, "sector_histories_orphaned")));
  summary_particles(s, "lost_list", "lost particle");
  s.line("domain exits: %lld; position clamps: %lld; outside the domain now: %lld; steps with overlaps "
         "but no contacts found: %lld\n",
         s.ll(field(r, "domain_exits")), s.ll(field(r, "position_clamps")),
         s.ll(field(r, "particles_outside_domain")), s.ll(field(r, "missed_contact_steps")));
  summary_particles(s, "domain_exit_list", "particle");
  auto pair_id = [](const Json& m, size_t k) {
    const Json& p = elements(field(m, "first_pair"));
    return static_cast<long long>(k < p.size() ? integer(p[k]) : 0);
  };
  for (const Json& m : elements(field(r, "missed_contact_list")))
    s.line("    step %lld: %lld overlapping pairs, no contact found (first: %lld-%lld)\n", s.ll(field(m, "step")),
           s.ll(field(m, "overlapping_pairs")), pair_id(m, 0), pair_id(m, 1));
}

}  // namespace

std::string summary_text(const Json& r) {
  Summary s(r);
  if (!field(r, "software_on_host").is_null() && num(r, "software_on_host")) {
    summary_host(s);
    return s.o.str();
  }
  summary_run(s);
  summary_units(s);
  summary_exchange(s);
  summary_failures(s);
  for (const Json& f : elements(field(r, "faults"))) {
    const Json& read = field(f, "read_before_overwritten");
    s.o << "fault: " << text(f, "effect")
        << (read.is_null() ? "" : num(f, "read_before_overwritten") ? "; read by the hardware" : "; overwritten before it was read")
        << "\n";
  }
  if (!field(r, "software_time_s").is_null())
    s.line("software reference on the host cost model: %s; speedup %.3g\n", s.d(field(r, "software_time_s")).c_str(),
           num(r, "speedup"));
  s.line("wall time: %s\n", dur(num(r, "wall_time_s")).c_str());
  return s.o.str();
}

}  // namespace demvp
