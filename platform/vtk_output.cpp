#include "vtk_output.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "report.hpp"

namespace demvp {

VtkOutput::VtkOutput(std::string dir, int64_t every) : m_dir(std::move(dir)), m_every(every) {
  if (m_every < 1) throw std::invalid_argument("--vtk-every must be at least 1");
}

void VtkOutput::maybe_write(const hw::ColumnEngine& e, int64_t step) {
  if (step % m_every != 0) return;
  const hw::Constants& k = e.constants();
  const double d = k.diameter_m, dt = k.dt, m = e.physics().mass;
  const double lp = k.fmt.pos.lsb(), lv = k.fmt.vel.lsb();
  struct P { double x, y, vx, vy, w, fx, fy; int col, contacts, type; };
  std::vector<P> ps;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c)) {
      int contacts = 0;
      for (const hw::Slot& s : r.slots) contacts += s.state != hw::SlotState::empty;
      ps.push_back({static_cast<double>(e.boundary(c) + r.x) * lp * d,
                    static_cast<double>(r.y) * lp * d + e.physics().height / 2, r.vx * lv * d / dt,
                    r.vy * lv * d / dt, r.w * lv / dt, r.fx * lv * d / (dt * dt) * m,
                    r.fy * lv * d / (dt * dt) * m, c, contacts, static_cast<int>(r.type)});
    }
  std::ostringstream o;
  o.precision(9);
  o << "# vtk DataFile Version 3.0\ndemvp step " << step << "\nASCII\nDATASET POLYDATA\nPOINTS "
    << ps.size() << " double\n";
  for (const P& p : ps) o << p.x << ' ' << p.y << " 0\n";
  o << "VERTICES " << ps.size() << ' ' << 2 * ps.size() << "\n";
  for (size_t i = 0; i < ps.size(); ++i) o << "1 " << i << "\n";
  o << "POINT_DATA " << ps.size() << "\nVECTORS velocity double\n";
  for (const P& p : ps) o << p.vx << ' ' << p.vy << " 0\n";
  o << "VECTORS force double\n";
  for (const P& p : ps) o << p.fx << ' ' << p.fy << " 0\n";
  o << "SCALARS angular_velocity double 1\nLOOKUP_TABLE default\n";
  for (const P& p : ps) o << p.w << "\n";
  o << "SCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < ps.size(); ++i) o << d / 2 << "\n";
  const std::pair<const char*, int P::*> ints[] = {
      {"column", &P::col}, {"contacts", &P::contacts}, {"type", &P::type}};
  for (const auto& [field, member] : ints) {
    o << "SCALARS " << field << " int 1\nLOOKUP_TABLE default\n";
    for (const P& p : ps) o << p.*member << "\n";
  }
  char name[64];
  std::snprintf(name, sizeof name, "step_%08lld.vtk", static_cast<long long>(step));
  std::string err;
  if (!write_file_atomic(m_dir + "/" + name, o.str(), err)) throw std::runtime_error(err);
  m_entries.emplace_back(static_cast<double>(step) * dt, name);
}

void VtkOutput::finish() {
  std::ostringstream o;
  o.precision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, f] : m_entries) o << "  <DataSet timestep=\"" << t << "\" file=\"" << f << "\"/>\n";
  o << "</Collection>\n</VTKFile>\n";
  std::string err;
  if (!write_file_atomic(m_dir + "/particles.pvd", o.str(), err)) throw std::runtime_error(err);
}

}  // namespace demvp
