#include "outputs/state_dump.hpp"

#include <sstream>

namespace demvp {

std::string dump_state(const hw::EngineView& e) {
  std::ostringstream o;
  o << "step " << e.step() << "\ncolumns " << e.columns() << "\nboundaries";
  for (int k = 0; k <= e.columns(); ++k) o << ' ' << e.boundary(k);
  o << "\n";
  // Global x from the column that holds the record (waiting movers are already re-based).
  const Snapshot s = e.snapshot();
  o.precision(17);
  for (const hw::Record& r : e.records()) {
    o << r.id << ' ' << r.type << ' ' << r.y << ' ' << r.theta << ' ' << r.vx << ' ' << r.vy << ' '
      << r.w << ' ' << r.fx << ' ' << r.fy << ' ' << r.m;
    for (const hw::Slot& sl : r.slots)
      if (sl.state != hw::SlotState::empty) o << " s" << sl.id << ':' << static_cast<int>(sl.state) << ':' << sl.fn << ':' << sl.fs;
    o << "\n";
  }
  for (size_t i = 0; i < s.size(); ++i) o << "x " << s.id[i] << ' ' << s.x[i] << "\n";
  const hw::EngineStats& st = e.stats();
  o << "stats " << st.pair_checks << ' ' << st.candidates << ' ' << st.contacts_evaluated << ' '
    << st.touching << ' ' << st.reboxed << ' ' << st.boundary_moves << ' ' << st.slot_overflows << ' '
    << st.lost.size() << ' ' << st.saturations.total() << "\n";
  return o.str();
}

}  // namespace demvp
