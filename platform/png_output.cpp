#include "png_output.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "png_encode.hpp"
#include "report.hpp"

namespace demvp {

namespace {

struct Rgb {
  uint8_t r, g, b;
};
constexpr Rgb kBackground{255, 255, 255}, kInk{0, 0, 0}, kColumn{230, 30, 30},
    kBoard{120, 0, 0};

// matplotlib's viridis at 0, 1/8, ..., 1 (perceptually uniform, readable in grey), linear between.
Rgb viridis(double t) {
  static const Rgb stops[9] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},
                               {49, 104, 142}, {38, 130, 142}, {31, 158, 137},
                               {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * 8;
  const int i = std::min(7, static_cast<int>(t));
  const double f = t - i;
  auto mix = [f](uint8_t a, uint8_t b) {
    return static_cast<uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g),
          mix(stops[i].b, stops[i + 1].b)};
}

// A 5x7 bitmap font: digits, capitals and the few signs the labels use.
struct Glyph {
  char c;
  const char* rows[7];
};
const Glyph kFont[] = {
    {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
    {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
    {'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."}},
    {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
    {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
    {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
    {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
    {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
    {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
    {'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."}},
    {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
    {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
    {'=', {".....", ".....", "#####", ".....", "#####", ".....", "....."}},
    {'/', {".....", "....#", "...#.", "..#..", ".#...", "#....", "....."}},
    {':', {".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."}},
    {'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."}},
    {')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."}},
    {',', {".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."}},
    {'A', {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
    {'B', {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."}},
    {'C', {".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."}},
    {'D', {"###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###.."}},
    {'E', {"#####", "#....", "#....", "####.", "#....", "#....", "#####"}},
    {'F', {"#####", "#....", "#....", "####.", "#....", "#....", "#...."}},
    {'G', {".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"}},
    {'H', {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
    {'I', {".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    {'J', {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
    {'K', {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"}},
    {'L', {"#....", "#....", "#....", "#....", "#....", "#....", "#####"}},
    {'M', {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"}},
    {'N', {"#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"}},
    {'O', {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
    {'P', {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."}},
    {'Q', {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"}},
    {'R', {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"}},
    {'S', {".####", "#....", "#....", ".###.", "....#", "....#", "####."}},
    {'T', {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
    {'U', {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
    {'V', {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
    {'W', {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."}},
    {'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
    {'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
    {'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
};

class Canvas {
 public:
  Canvas(int w, int h) : m_w(w), m_h(h), m_px(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 255) {}
  int width() const { return m_w; }
  int height() const { return m_h; }
  const std::vector<uint8_t>& pixels() const { return m_px; }
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= m_w || y >= m_h) return;
    uint8_t* p = &m_px[(static_cast<size_t>(y) * static_cast<size_t>(m_w) + static_cast<size_t>(x)) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  void fill(int x0, int y0, int x1, int y1, Rgb c) {  // [x0, x1) x [y0, y1)
    for (int y = std::max(0, y0); y < std::min(m_h, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(m_w, x1); ++x) set(x, y, c);
  }
  void frame(int x0, int y0, int x1, int y1, Rgb c) {  // the 1-pixel outline of [x0, x1) x [y0, y1)
    fill(x0, y0, x1, y0 + 1, c);
    fill(x0, y1 - 1, x1, y1, c);
    fill(x0, y0, x0 + 1, y1, c);
    fill(x1 - 1, y0, x1, y1, c);
  }
  static int text_width(const std::string& s, int scale) { return static_cast<int>(s.size()) * 6 * scale; }
  void text(int x, int y, const std::string& s, int scale, Rgb c) {
    for (char ch : s) {
      const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      for (const Glyph& g : kFont)
        if (g.c == u)
          for (int r = 0; r < 7; ++r)
            for (int k = 0; k < 5; ++k)
              if (g.rows[r][k] == '#') fill(x + k * scale, y + r * scale, x + (k + 1) * scale, y + (r + 1) * scale, c);
      x += 6 * scale;
    }
  }

 private:
  int m_w, m_h;
  std::vector<uint8_t> m_px;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

double default_speed_max(const Snapshot& initial, const Physics& phys) {
  double v = 0;
  for (size_t i = 0; i < initial.size(); ++i) v = std::max(v, std::hypot(initial.vx[i], initial.vy[i]));
  if (v > 0 && std::isfinite(v)) return v;
  if (phys.gravity > 0) return std::sqrt(2 * phys.gravity * phys.height);
  return 1.0;
}

std::string render_png(const std::vector<PngPanel>& panels, const Physics& phys,
                       const PngStyle& style, const std::string& header) {
  const double scale = style.size_px / std::max(phys.width, phys.height);  // px per m
  const int wd = std::max(1, static_cast<int>(std::lround(phys.width * scale)));
  const int hd = std::max(1, static_cast<int>(std::lround(phys.height * scale)));
  const int fs = style.size_px >= 512 ? 2 : 1;  // font scale
  const int pad = 6 * fs + 4, gap = 4 * fs, th = 7 * fs;
  const bool titles = panels.size() > 1;
  const int top = pad + th + gap + (titles ? th + gap : 0) + 1;  // first row inside the frame
  const int n = static_cast<int>(panels.size());
  const int bar_w = 128 * fs, bar_h = 8 * fs;
  const std::string speed_label = "SPEED (M/S)", col_label = "COLUMN BOUNDARY",
                    board_label = "BOARD BOUNDARY";
  const int legend_w = bar_w + gap * 2 + Canvas::text_width(speed_label, fs) + pad + 3 * fs + gap +
                       Canvas::text_width(col_label, fs);
  const int width = std::max({pad + n * (wd + 2) + (n - 1) * pad + pad, pad + legend_w + pad,
                              pad + Canvas::text_width(header, fs) + pad});
  const int legend_y = top + hd + 1 + pad;
  const int height = legend_y + bar_h + gap + th + pad;
  Canvas c(width, height);

  c.text(pad, pad, header, fs, kInk);
  for (int p = 0; p < n; ++p) {
    const PngPanel& panel = panels[static_cast<size_t>(p)];
    const int x0 = pad + 1 + p * (wd + 2 + pad);
    if (titles) c.text(x0 - 1, pad + th + gap, panel.title, fs, kInk);
    const double r = phys.radius * scale;
    if (panel.state) {
      const Snapshot& s = *panel.state;
      for (size_t i = 0; i < s.size(); ++i) {
        const Rgb col = viridis(std::hypot(s.vx[i], s.vy[i]) / style.speed_max);
        const double cx = s.x[i] * scale, cy = (phys.height - s.y[i]) * scale;  // y up
        if (!std::isfinite(cx) || !std::isfinite(cy)) continue;
        auto put = [&](int x, int y) {
          if (x >= 0 && y >= 0 && x < wd && y < hd) c.set(x0 + x, top + y, col);
        };
        if (r < 0.71) {  // under a pixel: its nearest pixel
          put(static_cast<int>(std::floor(cx)), static_cast<int>(std::floor(cy)));
          continue;
        }
        const int xa = static_cast<int>(std::floor(cx - r)), xb = static_cast<int>(std::ceil(cx + r));
        const int ya = static_cast<int>(std::floor(cy - r)), yb = static_cast<int>(std::ceil(cy + r));
        for (int y = std::max(ya, 0); y <= std::min(yb, hd - 1); ++y)
          for (int x = std::max(xa, 0); x <= std::min(xb, wd - 1); ++x) {
            const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
            if (dx * dx + dy * dy <= r * r) put(x, y);
          }
      }
    }
    auto vline = [&](double xm, int half, Rgb col) {
      const int x = std::clamp(static_cast<int>(std::floor(xm * scale)), 0, wd - 1);
      c.fill(std::max(x0, x0 + x - half), top, std::min(x0 + wd, x0 + x + half + 1), top + hd, col);
    };
    for (double b : panel.boundaries_m) vline(b, 0, kColumn);
    for (double b : panel.board_boundaries_m) vline(b, 1, kBoard);
    c.frame(x0 - 1, top - 1, x0 + wd + 1, top + hd + 1, kInk);  // the walls
  }

  // Legend: the colour bar from 0 to speed_max, then a boundary sample.
  for (int x = 0; x < bar_w; ++x) c.fill(pad + x, legend_y, pad + x + 1, legend_y + bar_h, viridis((x + 0.5) / bar_w));
  c.frame(pad - 1, legend_y - 1, pad + bar_w + 1, legend_y + bar_h + 1, kInk);
  c.text(pad, legend_y + bar_h + gap, "0", fs, kInk);
  const std::string vmax = fmt("%.3g", style.speed_max);
  c.text(pad + bar_w - Canvas::text_width(vmax, fs) + fs, legend_y + bar_h + gap, vmax, fs, kInk);
  int x = pad + bar_w + 2 * gap;
  c.text(x, legend_y, speed_label, fs, kInk);
  x += Canvas::text_width(speed_label, fs) + pad;
  c.fill(x, legend_y - fs, x + fs, legend_y + th + fs, kColumn);
  c.text(x + fs + gap, legend_y, col_label, fs, kInk);
  bool boards = false;
  for (const PngPanel& p : panels) boards = boards || !p.board_boundaries_m.empty();
  if (boards) {  // below the column sample
    const int y = legend_y + bar_h + gap;
    c.fill(x - fs, y - fs, x + 2 * fs, y + th + fs, kBoard);
    c.text(x + fs + gap, y, board_label, fs, kInk);
  }
  return encode_png(c.width(), c.height(), c.pixels());
}

PngOutput::PngOutput(std::string dir, int64_t every, PngStyle style)
    : m_dir(std::move(dir)), m_every(every), m_style(style) {
  if (m_every < 1) throw std::invalid_argument("--png-every must be at least 1");
}

void PngOutput::maybe_write(const hw::ColumnEngine& e, int64_t step, const Snapshot* reference) {
  if (!due(step)) return;
  const Snapshot hw = e.snapshot();
  const double raw_m = e.constants().fmt.pos.lsb() * e.constants().diameter_m;  // pos raw -> m
  PngPanel h{"HARDWARE (16-BIT)", &hw, {}, {}};
  for (int k = 1; k < e.columns(); ++k)
    (e.board_of(k - 1) != e.board_of(k) ? h.board_boundaries_m : h.boundaries_m)
        .push_back(static_cast<double>(e.boundary(k)) * raw_m);
  std::vector<PngPanel> panels{h};
  if (reference) panels.push_back({"REFERENCE (FLOAT)", reference, {}, {}});
  char header[160];
  std::snprintf(header, sizeof header, "STEP %lld  T = %.6g S  %zu DISCS  %d COLUMNS",
                static_cast<long long>(step), static_cast<double>(step) * e.constants().dt, hw.size(),
                e.columns());
  const std::string png = render_png(panels, e.physics(), m_style, header);
  char name[64];
  std::snprintf(name, sizeof name, "step_%08lld.png", static_cast<long long>(step));
  std::string err;
  if (!write_file_atomic(m_dir + "/" + name, png, err)) throw std::runtime_error(err);
  ++m_files;
}

}  // namespace demvp
