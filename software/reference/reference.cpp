// The 32-bit float software reference: Cundall-Strack discs exactly as docs/physics.md, on a
// uniform cell grid with reboxing. Design notes and measurements are in docs/reference.md.
//
// Storage: structure of arrays, one slot per particle, the slots sorted by cell with the cells
// numbered column-major (cell = cx * ncy + cy, y fastest). Each cell is a contiguous slot range
// [start[c], start[c + 1]); so are a cell together with the cell above it, and the three cells of
// the next column that neighbour a cell. The half-shell pair search of one particle therefore
// scans two contiguous slot ranges. A particle that crosses into another cell is reboxed: its
// record is moved to the new cell by a chain of swaps along the cell boundaries in between
// (one swap for a move in y, ncy swaps for a move in x), which keeps the slots sorted without
// ever re-sorting.
//
// x is stored relative to the origin of the particle's cell column (so float precision does not
// degrade along wide domains; the domains of this project grow in x with N), y is absolute.
#include "reference/reference.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace demvp {

namespace {

using Vec2 = Eigen::Vector2f;

// Cell edge in diameters chosen by measurement (docs/reference.md, "Cell size").
constexpr double kAutoCellDiameters = 1.0;

inline float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

// Cundall local damping of one component: F - alpha |F| sign(v).
inline float local_damp(float f, float v, float alpha) {
  const float s = static_cast<float>((v > 0.0f) - (v < 0.0f));
  return f - alpha * std::fabs(f) * s;
}

// floor(t) as an int clamped to [0, n - 1]; NaN maps to 0.
inline int cell_coord(float t, int n) {
  if (!(t >= 0.0f)) return 0;
  if (t >= static_cast<float>(n)) return n - 1;
  return std::min(static_cast<int>(t), n - 1);
}

struct EnergyAcc {
  double normal = 0, shear = 0, wall = 0;
};

}  // namespace

struct ReferenceSim::Impl {
  Physics p{};
  ReferenceCounts counts;
  int64_t steps = 0;

  // Constants in float, as the datapath of the 32-bit software would hold them.
  float R = 0, D = 0, D2 = 0, kn = 0, kt = 0, gn = 0, gt = 0, mu = 0, dt = 0, dt_m = 0, dt_I = 0;
  float mg = 0, alpha = 0, ktdt = 0, H = 0, Hm = 0;

  // Grid.
  double s = 0;  // cell edge (exactly the float sf), m
  float sf = 0, inv_sf = 0;
  int ncx = 1, ncy = 1;
  std::vector<uint32_t> start;  // ncells + 1

  // Per column: wall positions in the column's local x, and which walls the column can touch.
  std::vector<float> col_xr;   // W - R - origin (reflect plane / spring contact threshold)
  std::vector<float> col_xw;   // W - origin (spring wall)
  std::vector<uint8_t> col_right;

  // Particles, by slot.
  uint32_t N = 0;
  std::vector<float> x, y, vx, vy, w, th, fx, fy, mz;
  std::vector<uint32_t> pid;      // dense index (rank of the id), slot -> pid
  std::vector<uint8_t> fixed;
  std::vector<float> free_f;      // 1 - fixed, as a factor
  uint32_t n_fixed = 0;
  std::vector<int32_t> row_i;         // the cell row cy of the slot's cell
  std::vector<uint32_t> slot_of;  // pid -> slot
  std::vector<uint32_t> ids;      // pid -> original id

  // Contact history: per slot, the contacts it owns (it has the smaller pid), up to K of them:
  // partner pid and stored shear force. "old" is the previous step's, "new" is being written.
  uint32_t K = 8;
  std::vector<uint32_t> hp_old, hp_new, hn_old, hn_new;
  std::vector<float> hf_old, hf_new;

  // Rebox work list, preallocated.
  std::vector<uint32_t> mv_pid, mv_from, mv_to;

  void init(const Config& cfg, const Assembly& a, double cell_size);
  void set_constants(double Hd);                                  // the floats, from p
  void lay_out_grid(double W, double Hd, double cell_size);       // cell size, cells, columns' walls
  std::vector<uint32_t> id_order(const Assembly& a) const;        // pid -> index in a (by id)
  void sort_into_cells(const Assembly& a, const std::vector<uint32_t>& order);  // the slots
  void allocate_history();                                        // contacts and rebox lists
  template <bool kCommit>
  void force_pass(float* FX, float* FY, float* MZ, EnergyAcc* e,
                  std::vector<ReferenceContact>* out = nullptr);
  struct PassOut;
  template <bool kCommit>
  void column_forces(PassOut& o, int cx);
  template <bool kCommit>
  void pair_force(PassOut& o, uint32_t i, uint32_t j, float dx, float dy, float d2, float& fxi,
                  float& fyi, float& mi);
  template <bool kCommit>
  void wall_force(PassOut& o, float h, float vn, float& fcomp, float sign);
  float old_shear(uint32_t own, uint32_t other) const;
  void keep_shear(uint32_t own, uint32_t other, float fs);
  void grow_history();
  template <bool kDamp, bool kReflect>
  void update_and_rebox();
  template <bool kDamp>
  void leapfrog_column(uint32_t b, uint32_t e);
  uint32_t reflect_column(int cx, uint32_t b, uint32_t e);
  void rebox_column(int cx, uint32_t b, uint32_t e);
  void rebox_candidate(uint32_t i, int cx, int cy);
  void move_particle(uint32_t from_cell, uint32_t to_cell, uint32_t slot);
  void swap_slots(uint32_t a, uint32_t b);
  int column_of_slot(uint32_t slot) const {
    const auto it = std::upper_bound(start.begin(), start.end(), slot);
    return static_cast<int>((it - start.begin()) - 1) / ncy;
  }
};

void ReferenceSim::Impl::init(const Config& cfg, const Assembly& a, double cell_size) {
  const double W = a.domain.width, Hd = a.domain.height;
  if (!(W > 0) || !(Hd > 0)) throw std::invalid_argument("ReferenceSim: domain must be positive");
  p = resolve_physics(cfg, W, Hd);
  if (!(p.radius > 0) || !(p.mass > 0) || !(p.dt > 0) || !std::isfinite(p.dt))
    throw std::invalid_argument("ReferenceSim: radius, mass and dt must be positive");
  set_constants(Hd);
  N = static_cast<uint32_t>(a.particles.size());
  lay_out_grid(W, Hd, cell_size);
  sort_into_cells(a, id_order(a));
  allocate_history();
}

// The constants in float, from the resolved physics; Hd is the domain's height.
void ReferenceSim::Impl::set_constants(double Hd) {
  R = static_cast<float>(p.radius);
  D = static_cast<float>(p.diameter);
  D2 = D * D;
  kn = static_cast<float>(p.kn);
  kt = static_cast<float>(p.kt);
  gn = static_cast<float>(p.gamma_n);
  gt = static_cast<float>(p.gamma_t);
  mu = static_cast<float>(p.friction);
  dt = static_cast<float>(p.dt);
  dt_m = static_cast<float>(p.dt / p.mass);
  dt_I = static_cast<float>(p.dt / p.inertia);
  mg = static_cast<float>(p.mass * p.gravity);
  alpha = static_cast<float>(p.local_damping);
  ktdt = static_cast<float>(p.kt * p.dt);
  H = static_cast<float>(Hd);
  Hm = static_cast<float>(Hd - p.radius);
}

// The grid of the W x Hd domain for N particles, and each column's wall positions.
void ReferenceSim::Impl::lay_out_grid(double W, double Hd, double cell_size) {
  // Cell size: at least one diameter; enlarged if the grid would have far more cells than
  // particles (sparse or huge domains), since empty cells still cost a visit.
  double sc = cell_size > 0 ? cell_size : kAutoCellDiameters * p.diameter;
  sc = std::max(sc, p.diameter);
  const double max_cells = std::max<double>(4.0 * N, 1024.0);
  while (std::ceil(W / sc) * std::ceil(Hd / sc) > max_cells) sc *= 1.25;
  sf = static_cast<float>(sc);
  s = sf;
  inv_sf = 1.0f / sf;
  ncx = std::max(1, static_cast<int>(std::ceil(W / s)));
  ncy = std::max(1, static_cast<int>(std::ceil(Hd / s)));

  col_xr.resize(ncx);
  col_xw.resize(ncx);
  col_right.resize(ncx);
  for (int cx = 0; cx < ncx; ++cx) {
    const double origin = cx * s;
    col_xr[cx] = static_cast<float>(W - p.radius - origin);
    col_xw[cx] = static_cast<float>(W - origin);
    col_right[cx] = (cx == ncx - 1 || origin + s > W - p.radius) ? 1 : 0;
  }
}

// Dense particle index by id order; throws on a duplicate id.
std::vector<uint32_t> ReferenceSim::Impl::id_order(const Assembly& a) const {
  std::vector<uint32_t> order(N);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t i, uint32_t j) {
    return a.particles[i].id < a.particles[j].id;
  });
  for (uint32_t k = 1; k < N; ++k)
    if (a.particles[order[k]].id == a.particles[order[k - 1]].id)
      throw std::invalid_argument("ReferenceSim: duplicate particle id " +
                                  std::to_string(a.particles[order[k]].id));
  return order;
}

// Cell of every particle, then a stable counting sort (pid order within a cell) into the slots;
// throws on a non-finite position or velocity.
void ReferenceSim::Impl::sort_into_cells(const Assembly& a, const std::vector<uint32_t>& order) {
  const uint32_t ncells = static_cast<uint32_t>(ncx) * static_cast<uint32_t>(ncy);
  std::vector<uint32_t> cell_of(N);
  std::vector<int> cx_of(N);
  start.assign(ncells + 1, 0);
  for (uint32_t q = 0; q < N; ++q) {
    const ParticleInit& pi = a.particles[order[q]];
    if (!std::isfinite(pi.x) || !std::isfinite(pi.y) || !std::isfinite(pi.vx) ||
        !std::isfinite(pi.vy) || !std::isfinite(pi.omega))
      throw std::invalid_argument("ReferenceSim: particle " + std::to_string(pi.id) +
                                  " has a non-finite position or velocity");
    const double fx_cell = std::floor(pi.x / s);  // in double, so that 0 <= local x < s
    const int cx = fx_cell < 0 ? 0 : (fx_cell >= ncx ? ncx - 1 : static_cast<int>(fx_cell));
    const int cy = cell_coord(static_cast<float>(pi.y) * inv_sf, ncy);
    cx_of[q] = cx;
    cell_of[q] = static_cast<uint32_t>(cx) * ncy + cy;
    ++start[cell_of[q] + 1];
  }
  for (uint32_t c = 0; c < ncells; ++c) start[c + 1] += start[c];

  for (auto* v : {&x, &y, &vx, &vy, &w, &th, &fx, &fy, &mz}) v->assign(N, 0.0f);
  pid.assign(N, 0);
  fixed.assign(N, 0);
  free_f.assign(N, 1.0f);
  row_i.assign(N, 0);
  slot_of.assign(N, 0);
  ids.assign(N, 0);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t q = 0; q < N; ++q) {
    const ParticleInit& pi = a.particles[order[q]];
    const uint32_t sl = fill[cell_of[q]]++;
    pid[sl] = q;
    slot_of[q] = sl;
    ids[q] = pi.id;
    fixed[sl] = pi.fixed ? 1 : 0;
    free_f[sl] = pi.fixed ? 0.0f : 1.0f;
    row_i[sl] = static_cast<int32_t>(cell_of[q] % static_cast<uint32_t>(ncy));
    n_fixed += pi.fixed ? 1 : 0;
    x[sl] = static_cast<float>(pi.x - cx_of[q] * s);
    y[sl] = static_cast<float>(pi.y);
    // A fixed particle never moves, so it has no velocity (its dashpot sees it at rest).
    vx[sl] = pi.fixed ? 0.0f : static_cast<float>(pi.vx);
    vy[sl] = pi.fixed ? 0.0f : static_cast<float>(pi.vy);
    w[sl] = pi.fixed ? 0.0f : static_cast<float>(pi.omega);
    fy[sl] = -mg;
  }
}

// The contact history (K per particle, both steps) and the rebox work lists.
void ReferenceSim::Impl::allocate_history() {
  hp_old.assign(static_cast<size_t>(N) * K, 0);
  hp_new.assign(static_cast<size_t>(N) * K, 0);
  hf_old.assign(static_cast<size_t>(N) * K, 0.0f);
  hf_new.assign(static_cast<size_t>(N) * K, 0.0f);
  hn_old.assign(N, 0);
  hn_new.assign(N, 0);
  mv_pid.reserve(N);
  mv_from.reserve(N);
  mv_to.reserve(N);
}

// Doubles the per-particle contact capacity (rare: only with more than K owned contacts).
void ReferenceSim::Impl::grow_history() {
  const uint32_t K2 = 2 * K;
  auto restride_u = [&](std::vector<uint32_t>& v, const std::vector<uint32_t>& n) {
    std::vector<uint32_t> r(static_cast<size_t>(N) * K2, 0);
    for (uint32_t i = 0; i < N; ++i)
      std::copy_n(v.begin() + static_cast<size_t>(i) * K, std::min(n[i], K),
                  r.begin() + static_cast<size_t>(i) * K2);
    v.swap(r);
  };
  auto restride_f = [&](std::vector<float>& v, const std::vector<uint32_t>& n) {
    std::vector<float> r(static_cast<size_t>(N) * K2, 0.0f);
    for (uint32_t i = 0; i < N; ++i)
      std::copy_n(v.begin() + static_cast<size_t>(i) * K, std::min(n[i], K),
                  r.begin() + static_cast<size_t>(i) * K2);
    v.swap(r);
  };
  restride_u(hp_old, hn_old);
  restride_f(hf_old, hn_old);
  restride_u(hp_new, hn_new);
  restride_f(hf_new, hn_new);
  K = K2;
}

// What one force pass writes and counts: the force arrays it accumulates into, the energies
// and contacts of a look-ahead, and the pass's counts.
struct ReferenceSim::Impl::PassOut {
  float* FX;
  float* FY;
  float* MZ;
  EnergyAcc* e;
  std::vector<ReferenceContact>* out;
  uint64_t n_checks = 0, n_contacts = 0, n_wall = 0;
};

// The stored shear force of the unordered pair owned by slot `own` (0 if the pair is new).
inline float ReferenceSim::Impl::old_shear(uint32_t own, uint32_t other) const {
  const size_t base = static_cast<size_t>(own) * K;
  const uint32_t* hp = hp_old.data() + base;
  const uint32_t nh = hn_old[own];
  for (uint32_t k = 0; k < nh; ++k)
    if (hp[k] == other) return hf_old[base + k];
  return 0.0f;
}

// Appends the pair's shear force to the new history of slot `own`.
inline void ReferenceSim::Impl::keep_shear(uint32_t own, uint32_t other, float fs) {
  uint32_t k = hn_new[own];
  if (k == K) grow_history();
  const size_t at = static_cast<size_t>(own) * K + k;
  hp_new[at] = other;
  hf_new[at] = fs;
  hn_new[own] = k + 1;
}

// One candidate pair (i, j), branch vector (dx, dy) from i to j, d2 = |(dx, dy)|^2 < (2R)^2:
// the contact force on i is added to (fxi, fyi, mi), its reaction to j's entries of o.
template <bool kCommit>
inline void ReferenceSim::Impl::pair_force(PassOut& o, uint32_t i, uint32_t j, float dx, float dy,
                                           float d2, float& fxi, float& fyi, float& mi) {
  const float d = std::sqrt(d2);
  const float delta = D - d;  // Eq. 1
  if (!(delta > 0.0f)) return;
  ++o.n_contacts;
  Vec2 n(1.0f, 0.0f);  // coincident centres (never in practice): push apart along x
  if (d > 0.0f) n = Vec2(dx, dy) / d;
  const Vec2 t(-n.y(), n.x());
  const Vec2 dv(vx[j] - vx[i], vy[j] - vy[i]);
  const float vn = dv.dot(n);
  const float vt = dv.dot(t) - R * (w[i] + w[j]);
  float Fn = kn * delta - gn * vn;
  if (Fn < 0.0f) Fn = 0.0f;
  const float lim = mu * Fn;
  // History of the unordered pair, owned by the slot with the smaller pid.
  const uint32_t pi = pid[i], pj = pid[j];
  const uint32_t own = pi < pj ? i : j;
  const uint32_t other = pi < pj ? pj : pi;
  float fs = old_shear(own, other);
  fs = clampf(fs + ktdt * vt, -lim, lim);
  const float Ft = clampf(fs + gt * vt, -lim, lim);
  if constexpr (kCommit) {
    keep_shear(own, other, fs);
  } else {
    o.e->normal += 0.5 * static_cast<double>(kn) * static_cast<double>(delta) * delta;
    if (kt > 0.0f) o.e->shear += static_cast<double>(fs) * fs / (2.0 * static_cast<double>(kt));
    if (o.out) {
      const uint32_t a = ids[pi], b = ids[pj];
      o.out->push_back({std::min(a, b), std::max(a, b), Fn, fs, delta});
    }
  }
  const Vec2 f = -Fn * n + Ft * t;  // on i
  fxi += f.x();
  fyi += f.y();
  o.FX[j] -= f.x();
  o.FY[j] -= f.y();
  const float m = R * Ft;
  mi += m;
  o.MZ[j] += m;
}

// A spring wall at distance h from a disc, vn its approach speed: the normal force, signed, is
// added to the force component fcomp.
template <bool kCommit>
inline void ReferenceSim::Impl::wall_force(PassOut& o, float h, float vn, float& fcomp, float sign) {
  const float delta = R - h;
  if (!(delta > 0.0f)) return;
  ++o.n_wall;
  float Fn = kn * delta - gn * vn;
  if (Fn < 0.0f) Fn = 0.0f;
  fcomp += sign * Fn;
  if constexpr (!kCommit) o.e->wall += 0.5 * static_cast<double>(kn) * static_cast<double>(delta) * delta;
}

// The forces of the particles of cell column cx: each particle against the slots after it in
// its cell and the cell above (one slot range), against the three neighbouring cells of the next
// column (one slot range, x offset by the cell edge), and against the spring walls.
template <bool kCommit>
void ReferenceSim::Impl::column_forces(PassOut& o, int cx) {
  const float* __restrict X = x.data();
  const float* __restrict Y = y.data();
  const float* VX = vx.data();
  const float* VY = vy.data();
  const uint32_t* ST = start.data();
  const bool spring_walls = p.walls == WallKind::spring;
  const bool has_next = cx + 1 < ncx;
  const bool left = cx == 0, right = col_right[cx] != 0;
  const float xw = col_xw[cx];
  for (int cy = 0; cy < ncy; ++cy) {
    const uint32_t c = static_cast<uint32_t>(cx) * ncy + cy;
    const uint32_t a_end = ST[c + (cy + 1 < ncy ? 2 : 1)];
    uint32_t b_beg = 0, b_end = 0;
    if (has_next) {
      b_beg = ST[c + ncy - (cy > 0 ? 1 : 0)];
      b_end = ST[c + ncy + 1 + (cy + 1 < ncy ? 1 : 0)];
    }
    const uint32_t c_end = ST[c + 1];
    for (uint32_t i = ST[c]; i < c_end; ++i) {
      const float xi = X[i], yi = Y[i];
      float fxi = 0.0f, fyi = 0.0f, mi = 0.0f;
      // Same cell (slots after i) and the cell above: one slot range.
      for (uint32_t j = i + 1; j < a_end; ++j) {
        const float dx = X[j] - xi, dy = Y[j] - yi;
        const float d2 = dx * dx + dy * dy;
        if (d2 < D2) pair_force<kCommit>(o, i, j, dx, dy, d2, fxi, fyi, mi);
      }
      // The three neighbouring cells of the next column: one slot range, x offset by s.
      const float xib = xi - sf;
      for (uint32_t j = b_beg; j < b_end; ++j) {
        const float dx = X[j] - xib, dy = Y[j] - yi;
        const float d2 = dx * dx + dy * dy;
        if (d2 < D2) pair_force<kCommit>(o, i, j, dx, dy, d2, fxi, fyi, mi);
      }
      o.n_checks += (a_end - i - 1) + (b_end - b_beg);
      if (spring_walls && !fixed[i]) {
        if (yi < R) wall_force<kCommit>(o, yi, VY[i], fyi, 1.0f);
        if (yi > Hm) wall_force<kCommit>(o, H - yi, -VY[i], fyi, -1.0f);
        if (left && xi < R) wall_force<kCommit>(o, xi, VX[i], fxi, 1.0f);
        if (right) {
          const float h = xw - xi;
          if (h < R) wall_force<kCommit>(o, h, -VX[i], fxi, -1.0f);
        }
      }
      o.FX[i] += fxi;
      o.FY[i] += fyi;
      o.MZ[i] += mi;
    }
  }
}

// Forces at the current positions x(t), with the velocities of the previous half step.
// kCommit: the step's pass (writes the new contact history and the counts). Otherwise a
// look-ahead for energy(): same forces, nothing stored, energies accumulated into *e.
// out (look-ahead only): the touching contacts are appended to it.
template <bool kCommit>
void ReferenceSim::Impl::force_pass(float* FX, float* FY, float* MZ, EnergyAcc* e,
                                    std::vector<ReferenceContact>* out) {
  PassOut o{FX, FY, MZ, e, out};
  if (kCommit) std::fill(hn_new.begin(), hn_new.end(), 0u);
  for (int cx = 0; cx < ncx; ++cx) column_forces<kCommit>(o, cx);
  if (kCommit) {
    counts.pair_checks += o.n_checks;
    counts.contacts += o.n_contacts;
    counts.wall_contacts += o.n_wall;
    hp_old.swap(hp_new);
    hf_old.swap(hf_new);
    hn_old.swap(hn_new);
  }
}

// Exchanges two particle records between slots of the same cell (row_i belongs to the slot).
void ReferenceSim::Impl::swap_slots(uint32_t a, uint32_t b) {
  if (a == b) return;
  std::swap(x[a], x[b]);
  std::swap(y[a], y[b]);
  std::swap(vx[a], vx[b]);
  std::swap(vy[a], vy[b]);
  std::swap(w[a], w[b]);
  std::swap(th[a], th[b]);
  std::swap(fixed[a], fixed[b]);
  std::swap(free_f[a], free_f[b]);
  std::swap(pid[a], pid[b]);
  slot_of[pid[a]] = a;
  slot_of[pid[b]] = b;
  // Forces are (0, -mg, 0) in every slot between steps: nothing to swap.
  const uint32_t n = std::max(hn_old[a], hn_old[b]);
  const size_t ba = static_cast<size_t>(a) * K, bb = static_cast<size_t>(b) * K;
  for (uint32_t k = 0; k < n; ++k) {
    std::swap(hp_old[ba + k], hp_old[bb + k]);
    std::swap(hf_old[ba + k], hf_old[bb + k]);
  }
  std::swap(hn_old[a], hn_old[b]);
}

// Reboxing: moves the record in `slot` (in cell from_cell) to cell to_cell, one cell boundary
// at a time; every other particle stays in its cell (its slot may change within the cell).
void ReferenceSim::Impl::move_particle(uint32_t from, uint32_t to, uint32_t slot) {
  if (to > from) {
    for (uint32_t k = from; k < to; ++k) {
      const uint32_t last = start[k + 1] - 1;
      swap_slots(slot, last);
      slot = last;
      --start[k + 1];  // slot is now the first of cell k + 1
      row_i[slot] = static_cast<int32_t>((k + 1) % static_cast<uint32_t>(ncy));
    }
  } else {
    for (uint32_t k = from; k > to; --k) {
      const uint32_t first = start[k];
      swap_slots(slot, first);
      slot = first;
      ++start[k];  // slot is now the last of cell k - 1
      row_i[slot] = static_cast<int32_t>((k - 1) % static_cast<uint32_t>(ncy));
    }
  }
}

// The leapfrog update of the slots [b, e) of one column: Cundall damping (kDamp), velocities,
// positions and angles, then the force sums reset to gravity alone.
template <bool kDamp>
[[gnu::always_inline]] inline void ReferenceSim::Impl::leapfrog_column(uint32_t b, uint32_t e) {
  const float a = alpha, dtm = dt_m, dti = dt_I, h = dt, g = -mg;
  const Eigen::Index n = static_cast<Eigen::Index>(e - b);
  using Arr = Eigen::Map<Eigen::ArrayXf>;
  Arr Fx(fx.data() + b, n), Fy(fy.data() + b, n), Mz(mz.data() + b, n);
  Arr Vx(vx.data() + b, n), Vy(vy.data() + b, n), Wz(w.data() + b, n), Th(th.data() + b, n);
  Arr Px(x.data() + b, n), Py(y.data() + b, n);
  const Eigen::Map<const Eigen::ArrayXf> Fr(free_f.data() + b, n);
  if constexpr (kDamp) {  // Cundall: F - alpha |F| sign(v), v of the previous half step
    Fx -= a * Fx.abs() * Vx.sign();
    Fy -= a * Fy.abs() * Vy.sign();
    Mz -= a * Mz.abs() * Wz.sign();
  }
  Vx += Fx * dtm * Fr;  // v(t + dt/2); Fr = 0 keeps a fixed particle at v = 0
  Vy += Fy * dtm * Fr;
  Wz += Mz * dti * Fr;
  Px += Vx * h;  // x(t + dt)
  Py += Vy * h;
  Th += Wz * h;
  Fx.setZero();
  Fy.setConstant(g);
  Mz.setZero();
}

// Walls of kind `reflect` for the slots [b, e) of column cx: specular, about the plane at R (the
// bottom and top, and the side walls when the column touches one); a fixed particle never moves.
// Returns the reflections.
[[gnu::always_inline]] inline uint32_t ReferenceSim::Impl::reflect_column(int cx, uint32_t b, uint32_t e) {
  float* __restrict X = x.data();
  float* __restrict Y = y.data();
  float* __restrict VX = vx.data();
  float* __restrict VY = vy.data();
  const float* __restrict FREE = free_f.data();
  const float twoR = 2.0f * R, twoHm = 2.0f * Hm, Rf = R, Hmf = Hm;
  const float inf = std::numeric_limits<float>::infinity();
  const bool left = cx == 0, right = col_right[cx] != 0;
  const float xr = col_xr[cx], two_xr = 2.0f * xr;
  uint32_t n_refl = 0;
  for (uint32_t i = b; i < e; ++i) {
    const bool mv = FREE[i] != 0.0f;
    const float py = Y[i], vy = VY[i];
    const bool bot = mv && py < Rf, top = mv && py > Hmf;
    n_refl += static_cast<uint32_t>(bot) + static_cast<uint32_t>(top);
    Y[i] = bot ? twoR - py : (top ? twoHm - py : py);
    VY[i] = bot ? std::fabs(vy) : (top ? -std::fabs(vy) : vy);
  }
  if (left || right) {
    const float lim_l = left ? Rf : -inf, lim_r = right ? xr : inf;
    for (uint32_t i = b; i < e; ++i) {
      const bool mv = FREE[i] != 0.0f;
      const float px = X[i], vxi = VX[i];
      const bool lw = mv && px < lim_l, rw = mv && px > lim_r;
      n_refl += static_cast<uint32_t>(lw) + static_cast<uint32_t>(rw);
      X[i] = lw ? twoR - px : (rw ? two_xr - px : px);
      VX[i] = lw ? std::fabs(vxi) : (rw ? -std::fabs(vxi) : vxi);
    }
  }
  return n_refl;
}

// Rebox test of the slots [b, e) of column cx: has a particle left its cell? (The edge cells
// also hold what lies beyond.) Each one that has is queued by rebox_candidate.
[[gnu::always_inline]] inline void ReferenceSim::Impl::rebox_column(int cx, uint32_t b, uint32_t e) {
  const float* __restrict X = x.data();
  const float* __restrict Y = y.data();
  const int32_t* __restrict ROW = row_i.data();
  const float isf = inv_sf;
  const float ymax_row = static_cast<float>(ncy - 1);
  const float inf = std::numeric_limits<float>::infinity();
  const float xlo = cx == 0 ? -inf : 0.0f, xhi = cx == ncx - 1 ? inf : sf;
  int bad = 0;
  for (uint32_t i = b; i < e; ++i) {
    float t = Y[i] * isf;
    t = t > 0.0f ? t : 0.0f;  // NaN -> 0, as cell_coord
    t = t < ymax_row ? t : ymax_row;
    bad |= static_cast<int>(X[i] < xlo) | static_cast<int>(X[i] >= xhi) |
           static_cast<int>(static_cast<int>(t) != ROW[i]);
  }
  if (!bad) return;
  for (uint32_t i = b; i < e; ++i) {
    const int cy = ROW[i];
    const int ncyi = cell_coord(Y[i] * isf, ncy);
    if (X[i] < xlo || X[i] >= xhi || ncyi != cy) rebox_candidate(i, cx, cy);
  }
}

// Leapfrog update of every free particle, walls of kind `reflect`, then reboxing. The update of
// one column is a flat, branch-free loop over its slots (fixed particles have v = 0 and a zero
// velocity increment, so they stay exactly where they are); the rebox test follows per cell.
template <bool kDamp, bool kReflect>
void ReferenceSim::Impl::update_and_rebox() {
  uint32_t n_refl = 0;
  mv_pid.clear();
  mv_from.clear();
  mv_to.clear();
  for (int cx = 0; cx < ncx; ++cx) {
    const uint32_t b = start[static_cast<uint32_t>(cx) * ncy], e = start[static_cast<uint32_t>(cx + 1) * ncy];
    leapfrog_column<kDamp>(b, e);
    if constexpr (kReflect) n_refl += reflect_column(cx, b, e);
    rebox_column(cx, b, e);
  }
  counts.position_updates += N - n_fixed;
  counts.wall_contacts += n_refl;
  counts.reboxes += mv_pid.size();
  for (size_t k = 0; k < mv_pid.size(); ++k) move_particle(mv_from[k], mv_to[k], slot_of[mv_pid[k]]);
}

// Slot i of cell (cx, cy) has left its cell's range: find its new cell, bring its x into the new
// column's frame and queue the move (moves run after the sweep, in sweep order).
void ReferenceSim::Impl::rebox_candidate(uint32_t i, int cx, int cy) {
  float xl = x[i];
  int ncxi = cx;
  if (xl < 0.0f || xl >= sf) {
    if (xl == xl) ncxi = cell_coord(static_cast<float>(cx) + std::floor(xl * inv_sf), ncx);
    if (ncxi != cx) x[i] = xl - static_cast<float>(ncxi - cx) * sf;
  }
  const int ncyi = cell_coord(y[i] * inv_sf, ncy);
  if (ncxi == cx && ncyi == cy) return;
  mv_pid.push_back(pid[i]);
  mv_from.push_back(static_cast<uint32_t>(cx) * ncy + cy);
  mv_to.push_back(static_cast<uint32_t>(ncxi) * ncy + ncyi);
}

ReferenceSim::ReferenceSim(const Config& cfg, const Assembly& assembly)
    : ReferenceSim(cfg, assembly, 0.0) {}

ReferenceSim::ReferenceSim(const Config& cfg, const Assembly& assembly, double cell_size)
    : m_impl(new Impl) {
  m_impl->init(cfg, assembly, cell_size);
}

ReferenceSim::~ReferenceSim() = default;

void ReferenceSim::step() {
  Impl& s = *m_impl;
  s.force_pass<true>(s.fx.data(), s.fy.data(), s.mz.data(), nullptr);
  const bool damp = s.alpha != 0.0f, refl = s.p.walls == WallKind::reflect;
  if (damp && refl) s.update_and_rebox<true, true>();
  else if (damp) s.update_and_rebox<true, false>();
  else if (refl) s.update_and_rebox<false, true>();
  else s.update_and_rebox<false, false>();
  ++s.steps;
  ++s.counts.steps;
}

void ReferenceSim::run(int64_t steps) {
  for (int64_t k = 0; k < steps; ++k) step();
}

int64_t ReferenceSim::steps_done() const { return m_impl->steps; }
const Physics& ReferenceSim::physics() const { return m_impl->p; }
const ReferenceCounts& ReferenceSim::counts() const { return m_impl->counts; }
double ReferenceSim::cell_size() const { return m_impl->s; }
int ReferenceSim::cells_x() const { return m_impl->ncx; }
int ReferenceSim::cells_y() const { return m_impl->ncy; }

Snapshot ReferenceSim::snapshot() const {
  const Impl& s = *m_impl;
  Snapshot out;
  out.id.resize(s.N);
  for (auto* v : {&out.x, &out.y, &out.vx, &out.vy, &out.omega}) v->resize(s.N);
  for (uint32_t q = 0; q < s.N; ++q) {
    const uint32_t sl = s.slot_of[q];
    out.id[q] = s.ids[q];
    out.x[q] = s.column_of_slot(sl) * s.s + static_cast<double>(s.x[sl]);
    out.y[q] = s.y[sl];
    out.vx[q] = s.vx[sl];
    out.vy[q] = s.vy[sl];
    out.omega[q] = s.w[sl];
  }
  return out;
}

// Energies at the current time T = steps * dt. Potentials from x(T) and the shear springs as the
// next step will have them at T; kinetic as (m/2) v(T - dt/2) . v(T + dt/2), the look-ahead
// half-step velocity coming from the forces at T (the leapfrog's conserved quadratic form for a
// linear spring; docs/reference.md).
Energy ReferenceSim::energy() const {
  Impl& s = *m_impl;
  Energy out;
  std::vector<float> FX(s.N, 0.0f), FY(s.N, -s.mg), MZ(s.N, 0.0f);
  EnergyAcc acc;
  s.force_pass<false>(FX.data(), FY.data(), MZ.data(), &acc);
  out.normal_spring = acc.normal;
  out.shear_spring = acc.shear;
  out.wall_spring = acc.wall;
  const double m = s.p.mass, I = s.p.inertia;
  for (uint32_t i = 0; i < s.N; ++i) {
    out.potential_gravity += m * s.p.gravity * static_cast<double>(s.y[i]);
    if (s.fixed[i]) continue;
    const float vx0 = s.vx[i], vy0 = s.vy[i], w0 = s.w[i];
    const float vx1 = vx0 + local_damp(FX[i], vx0, s.alpha) * s.dt_m;
    const float vy1 = vy0 + local_damp(FY[i], vy0, s.alpha) * s.dt_m;
    const float w1 = w0 + local_damp(MZ[i], w0, s.alpha) * s.dt_I;
    out.kinetic += 0.5 * m * (static_cast<double>(vx0) * vx1 + static_cast<double>(vy0) * vy1);
    out.rotational += 0.5 * I * static_cast<double>(w0) * w1;
  }
  return out;
}

std::vector<ReferenceContact> ReferenceSim::contacts() const {
  Impl& s = *m_impl;
  std::vector<float> FX(s.N, 0.0f), FY(s.N, -s.mg), MZ(s.N, 0.0f);
  EnergyAcc acc;
  std::vector<ReferenceContact> out;
  s.force_pass<false>(FX.data(), FY.data(), MZ.data(), &acc, &out);
  std::sort(out.begin(), out.end(), [](const ReferenceContact& a, const ReferenceContact& b) {
    return a.id_a != b.id_a ? a.id_a < b.id_a : a.id_b < b.id_b;
  });
  return out;
}

}  // namespace demvp
