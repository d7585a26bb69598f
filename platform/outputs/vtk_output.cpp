#include "outputs/vtk_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "io/output_set.hpp"
#include "top/bulk_measures.hpp"
#include "top/report.hpp"

namespace demvp {

namespace {

// A legacy-VTK poly data file, written in order: points, then vertices or lines, then the data
// arrays of one section (POINT_DATA or CELL_DATA).
class PolyText {
 public:
  PolyText(const std::string& title, const std::vector<double>& x, const std::vector<double>& y) {
    m_o.precision(9);
    m_o << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\nPOINTS "
        << x.size() << " double\n";
    for (size_t i = 0; i < x.size(); ++i) m_o << x[i] << ' ' << y[i] << " 0\n";
  }
  void vertices(size_t n) {
    m_o << "VERTICES " << n << ' ' << 2 * n << "\n";
    for (size_t i = 0; i < n; ++i) m_o << "1 " << i << "\n";
  }
  void lines(const std::vector<VtkOutput::Line>& l) {
    m_o << "LINES " << l.size() << ' ' << 3 * l.size() << "\n";
    for (const VtkOutput::Line& c : l) m_o << "2 " << c.a << ' ' << c.b << "\n";
  }
  void section(const char* kind, size_t n) { m_o << kind << ' ' << n << "\n"; }
  void vectors(const char* name, const std::vector<double>& vx, const std::vector<double>& vy) {
    m_o << "VECTORS " << name << " double\n";
    for (size_t i = 0; i < vx.size(); ++i) m_o << vx[i] << ' ' << vy[i] << " 0\n";
  }
  template <class T>
  void scalars(const char* name, const std::vector<T>& v) {
    m_o << "SCALARS " << name << (std::is_integral_v<T> ? " int" : " double")
        << " 1\nLOOKUP_TABLE default\n";
    for (const T& x : v) m_o << x << "\n";
  }
  std::string str() const { return m_o.str(); }

 private:
  std::ostringstream m_o;
};

std::vector<double> magnitude(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> m(x.size());
  for (size_t i = 0; i < x.size(); ++i) m[i] = std::hypot(x[i], y[i]);
  return m;
}

// The contacts file: the particles file's points, one line per contact, its forces per line.
std::string contacts_text(const std::string& title, const std::vector<double>& x,
                          const std::vector<double>& y, const std::vector<uint32_t>& id,
                          const std::vector<VtkOutput::Line>& lines) {
  PolyText t(title, x, y);
  t.lines(lines);
  t.section("CELL_DATA", lines.size());
  std::vector<double> fn, fs, ov;
  std::vector<int64_t> ia, ib;
  for (const VtkOutput::Line& l : lines) {
    fn.push_back(l.normal_force);
    fs.push_back(l.shear_force);
    ov.push_back(l.overlap);
    ia.push_back(id[l.a]);
    ib.push_back(id[l.b]);
  }
  t.scalars("normal_force", fn);
  t.scalars("shear_force", fs);
  t.scalars("overlap", ov);
  t.scalars("id_a", ia);
  t.scalars("id_b", ib);
  return t.str();
}

std::string step_name(const char* prefix, int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%08lld.vtk", prefix, static_cast<long long>(step));
  return name;
}

}  // namespace

const std::vector<std::string>& VtkOutput::names() {
  static const std::vector<std::string> list{"particles.pvd",        "contacts.pvd",    "reference_particles.pvd",
                                              "reference_contacts.pvd", "step_#.vtk",      "contacts_#.vtk",
                                              "reference_step_#.vtk",   "reference_contacts_#.vtk"};
  return list;
}

bool VtkOutput::writes(const std::string& name) { return io::names_match(names(), name); }

VtkOutput::VtkOutput(std::string dir, int64_t every) : m_dir(std::move(dir)), m_every(every) {
  if (m_every < 1) throw std::invalid_argument("--vtk-every must be at least 1");
}

void VtkOutput::write(const std::string& name, const std::string& text, double time, Collection& c) {
  std::string err;
  if (!write_file_atomic(m_dir + "/" + name, text, err)) throw std::runtime_error(err);
  c.emplace_back(time, name);
}

// The engine's records after `step` steps, and the contacts its slots hold: every non-empty slot
// is a contact the force update unit found touching in the step just done, with the normal and
// shear force it stored then (a contact is held by both discs; the lower id's slot is written, or
// the other's if only it holds the contact, after a slot overflow). The lines join the centres
// as they are now, after the step's movement, and the overlap is measured between them, so a
// contact that opened in that movement shows an overlap <= 0.
void VtkOutput::maybe_write(const hw::EngineView& e, int64_t step) {
  if (step % m_every != 0) return;
  const hw::Constants& k = e.constants();
  const double d = k.diameter_m, dt = k.dt, m = e.physics().mass;
  const double lp = k.fmt.pos.lsb(), lv = k.fmt.vel.lsb();
  const double to_force = lv * d / (dt * dt) * m;  // vel raw per step to N
  std::vector<double> x, y, vx, vy, w, fx, fy;
  std::vector<int> col, contacts, type;
  std::vector<uint32_t> id;
  std::vector<int64_t> xg, yg;  // pos raw, for the overlaps
  std::vector<const hw::Record*> rec;
  uint32_t max_id = 0;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c)) {
      int n = 0;
      for (const hw::Slot& s : r.slots) n += s.state != hw::SlotState::empty;
      xg.push_back(e.boundary(c) + r.x);
      yg.push_back(r.y);
      x.push_back(static_cast<double>(xg.back()) * lp * d);
      y.push_back(static_cast<double>(r.y) * lp * d + e.physics().height / 2);
      vx.push_back(r.vx * lv * d / dt);
      vy.push_back(r.vy * lv * d / dt);
      w.push_back(r.w * lv / dt);
      fx.push_back(r.fx * to_force);
      fy.push_back(r.fy * to_force);
      col.push_back(c);
      contacts.push_back(n);
      type.push_back(static_cast<int>(r.type));
      id.push_back(r.id);
      rec.push_back(&r);
      max_id = std::max(max_id, r.id);
    }
  const double time = static_cast<double>(step) * dt;
  PolyText t("demvp step " + std::to_string(step), x, y);
  t.vertices(x.size());
  t.section("POINT_DATA", x.size());
  t.vectors("velocity", vx, vy);
  t.vectors("force", fx, fy);
  t.scalars("speed", magnitude(vx, vy));
  t.scalars("angular_velocity", w);
  t.scalars("radius", std::vector<double>(x.size(), d / 2));
  t.scalars("column", col);
  t.scalars("contacts", contacts);
  t.scalars("type", type);
  t.scalars("id", id);
  write(step_name("step", step), t.str(), time, m_particles);

  std::vector<int64_t> index(x.empty() ? 0 : size_t{max_id} + 1, -1);
  for (size_t i = 0; i < id.size(); ++i) index[id[i]] = static_cast<int64_t>(i);
  struct Held { uint32_t lo, hi; bool from_hi; uint32_t i, j; int32_t fn, fs; };
  std::vector<Held> held;
  const std::vector<std::array<int64_t, hw::kMaxSlots>> nb = slot_neighbours(e);
  const bool paper = e.config().fpga.record_layout == RecordLayout::paper;
  for (size_t i = 0; i < rec.size(); ++i)
    for (size_t q = 0; q < hw::kMaxSlots; ++q) {
      const hw::Slot& s = rec[i]->slots[q];
      const int64_t jn = nb[i][q];
      if (s.state == hw::SlotState::empty || jn < 0 || jn > max_id || index[static_cast<size_t>(jn)] < 0) continue;
      const uint32_t a = id[i], b = static_cast<uint32_t>(jn);
      const size_t j = static_cast<size_t>(index[b]);
      int32_t fn = s.fn;
      if (paper) {
        // The paper record does not carry a contact's normal force (docs/record-layout.md): the
        // force update unit's normal force at the pair's present positions and velocities.
        hw::ContactIn in;
        in.dx = xg[j] - xg[i];
        in.dy = yg[j] - yg[i];
        in.dvx = rec[j]->vx - rec[i]->vx;
        in.dvy = rec[j]->vy - rec[i]->vy;
        in.wi = rec[i]->w;
        in.wj = rec[j]->w;
        in.fs_old = s.fs;
        hw::SatCounts sat;
        fn = static_cast<int32_t>(hw::force_contact(k, in, sat).fn);
      }
      held.push_back({std::min(a, b), std::max(a, b), a > b, static_cast<uint32_t>(i),
                      static_cast<uint32_t>(j), fn, s.fs});
    }
  std::sort(held.begin(), held.end(), [](const Held& p, const Held& q) {
    return p.lo != q.lo ? p.lo < q.lo : p.hi != q.hi ? p.hi < q.hi : p.from_hi < q.from_hi;
  });
  std::vector<Line> lines;
  for (size_t n = 0; n < held.size(); ++n) {
    const Held& h = held[n];
    if (n > 0 && held[n - 1].lo == h.lo && held[n - 1].hi == h.hi) continue;
    const double dist = std::hypot(static_cast<double>(xg[h.j] - xg[h.i]),
                                   static_cast<double>(yg[h.j] - yg[h.i])) * lp * d;
    const uint32_t a = h.from_hi ? h.j : h.i, b = h.from_hi ? h.i : h.j;  // a: the lower id
    lines.push_back({a, b, h.fn * to_force, h.fs * to_force, d - dist});
  }
  write(step_name("contacts", step),
        contacts_text("demvp contacts step " + std::to_string(step), x, y, id, lines), time,
        m_contacts);
}

// The reference's state and its touching contacts at the same time (forces as its next step
// will apply them at these positions).
void VtkOutput::maybe_write_reference(const ReferenceSim& ref, int64_t step) {
  if (step % m_every != 0) return;
  const Snapshot s = ref.snapshot();
  const double d = ref.physics().diameter;
  PolyText t("demvp reference step " + std::to_string(step), s.x, s.y);
  t.vertices(s.size());
  t.section("POINT_DATA", s.size());
  t.vectors("velocity", s.vx, s.vy);
  t.scalars("speed", magnitude(s.vx, s.vy));
  t.scalars("angular_velocity", s.omega);
  t.scalars("radius", std::vector<double>(s.size(), d / 2));
  t.scalars("id", s.id);
  const double time = static_cast<double>(step) * ref.physics().dt;
  write(step_name("reference_step", step), t.str(), time, m_ref_particles);

  const uint32_t max_id = s.id.empty() ? 0 : *std::max_element(s.id.begin(), s.id.end());
  std::vector<int64_t> index(s.id.empty() ? 0 : size_t{max_id} + 1, -1);
  for (size_t i = 0; i < s.size(); ++i) index[s.id[i]] = static_cast<int64_t>(i);
  std::vector<Line> lines;
  for (const ReferenceContact& c : ref.contacts())
    lines.push_back({static_cast<uint32_t>(index[c.id_a]), static_cast<uint32_t>(index[c.id_b]),
                     c.normal_force, c.shear_force, c.overlap});
  write(step_name("reference_contacts", step),
        contacts_text("demvp reference contacts step " + std::to_string(step), s.x, s.y, s.id,
                      lines),
        time, m_ref_contacts);
}

void VtkOutput::finish() {
  auto pvd = [&](const Collection& c, const char* name) {
    std::ostringstream o;
    o.precision(12);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, f] : c) o << "  <DataSet timestep=\"" << t << "\" file=\"" << f << "\"/>\n";
    o << "</Collection>\n</VTKFile>\n";
    std::string err;
    if (!write_file_atomic(m_dir + "/" + name, o.str(), err)) throw std::runtime_error(err);
  };
  pvd(m_particles, "particles.pvd");
  pvd(m_contacts, "contacts.pvd");
  if (!m_ref_particles.empty()) {
    pvd(m_ref_particles, "reference_particles.pvd");
    pvd(m_ref_contacts, "reference_contacts.pvd");
  }
}

}  // namespace demvp
