#include "outputs/state_dump.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "engine/sram_record.hpp"

namespace demvp {

std::string dump_state(const hw::EngineView& e) {
  std::ostringstream o;
  o << "step " << e.step() << "\ncolumns " << e.columns() << "\nboundaries";
  for (int k = 0; k <= e.columns(); ++k) o << ' ' << e.boundary(k);
  o << "\n";
  // Global x from the column that holds the record (waiting movers are already re-based).
  const Snapshot s = e.snapshot();
  o.precision(17);
  // Each record as the machine holds it between steps: through the configuration's SRAM record
  // (docs/record-layout.md), so that a field the layout does not carry prints as it comes back.
  const Config& cfg = e.config();
  const hw::SramRecord layout(cfg.fpga.record_layout, e.constants().fmt, cfg.fpga.slots,
                              static_cast<uint64_t>(std::max<int64_t>(cfg.scenario.particles - 1, 0)));
  std::vector<uint8_t> bytes(layout.bytes());
  for (const hw::Record& held : e.records()) {
    hw::Record r;
    layout.pack(held, bytes.data());
    layout.unpack(bytes.data(), r);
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
