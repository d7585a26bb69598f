#include "outputs/png_output.hpp"

#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "io/numbers.hpp"
#include "io/output_set.hpp"
#include "top/report.hpp"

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

}  // namespace

double default_speed_max(const Snapshot& initial, const Physics& phys) {
  double v = 0;
  for (size_t i = 0; i < initial.size(); ++i) v = std::max(v, std::hypot(initial.vx[i], initial.vy[i]));
  if (v > 0 && std::isfinite(v)) return v;
  if (phys.gravity > 0) return std::sqrt(2 * phys.gravity * phys.height);
  return 1.0;
}

namespace {

// Cairo objects released on every path out of render_png.
struct Cairo {
  cairo_surface_t* surface;
  cairo_t* cr;
  Cairo(int w, int h)
      : surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h)), cr(cairo_create(surface)) {}
  ~Cairo() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  Cairo(const Cairo&) = delete;
  Cairo& operator=(const Cairo&) = delete;
};

void colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

void fill(cairo_t* cr, double x0, double y0, double x1, double y1, Rgb c) {  // [x0, x1) x [y0, y1)
  colour(cr, c);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_fill(cr);
}

void frame(cairo_t* cr, int x0, int y0, int x1, int y1, Rgb c) {  // the 1-pixel outline
  fill(cr, x0, y0, x1, y0 + 1, c);
  fill(cr, x0, y1 - 1, x1, y1, c);
  fill(cr, x0, y0, x0 + 1, y1, c);
  fill(cr, x1 - 1, y0, x1, y1, c);
}

void font(cairo_t* cr, double px) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, px);
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);  // no colour fringes
  cairo_set_font_options(cr, o);
  cairo_font_options_destroy(o);
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// Text whose line box (ascent + descent of the font) starts at y.
void text(cairo_t* cr, double x, double y, const std::string& s, Rgb c) {
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  colour(cr, c);
  cairo_move_to(cr, x, y + f.ascent);
  cairo_show_text(cr, s.c_str());
}

// Cairo and fontconfig keep their font caches for the life of the process; released at exit so
// that LeakSanitizer (the sanitize preset) finds nothing left.
void release_font_caches() {
  cairo_debug_reset_static_data();
  FcFini();
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int n) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), n);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

namespace {

const std::string kSpeedLabel = "speed (m/s)", kColumnLabel = "column boundary", kBoardLabel = "board boundary";

// The image's layout in pixels: the domain's size, the text's, the panels' row and the legend's.
struct Layout {
  double scale = 0;           // px per m
  int wd = 0, hd = 0;         // the domain
  int fs = 1;                 // legend scale
  double font_px = 0;
  std::string vmax;           // the colour bar's top label
  int th = 0, header_w = 0, speed_w = 0, col_w = 0, vmax_w = 0;  // text height and widths
  int pad = 0, gap = 0;
  bool titles = false;        // a title above each panel (more than one)
  int top = 0;                // first row inside the frame
  int n = 0;                  // panels
  int bar_w = 0, bar_h = 0;   // the colour bar
  int width = 0, height = 0, legend_y = 0;
};

// The layout, with the text's size measured with the font on a scratch surface.
Layout layout_of(const std::vector<PngPanel>& panels, const Physics& phys, const PngStyle& style,
                 const std::string& header) {
  Layout l;
  l.scale = style.size_px / std::max(phys.width, phys.height);
  l.wd = std::max(1, static_cast<int>(std::lround(phys.width * l.scale)));
  l.hd = std::max(1, static_cast<int>(std::lround(phys.height * l.scale)));
  l.fs = style.size_px >= 512 ? 2 : 1;
  l.font_px = 7.0 * l.fs + 4;
  l.vmax = io::format_number(style.speed_max, "%.3g");
  {
    Cairo m(1, 1);
    font(m.cr, l.font_px);
    cairo_font_extents_t f;
    cairo_font_extents(m.cr, &f);
    l.th = static_cast<int>(std::ceil(f.ascent + f.descent));
    l.header_w = static_cast<int>(std::ceil(text_width(m.cr, header)));
    l.speed_w = static_cast<int>(std::ceil(text_width(m.cr, kSpeedLabel)));
    l.col_w = static_cast<int>(std::ceil(std::max(text_width(m.cr, kColumnLabel), text_width(m.cr, kBoardLabel))));
    l.vmax_w = static_cast<int>(std::ceil(text_width(m.cr, l.vmax)));
  }
  l.pad = 6 * l.fs + 4;
  l.gap = 4 * l.fs;
  l.titles = panels.size() > 1;
  l.n = static_cast<int>(panels.size());
  l.bar_w = 128 * l.fs;
  l.bar_h = 8 * l.fs;
  const int fs = l.fs, pad = l.pad, gap = l.gap, n = l.n;
  l.top = pad + l.th + gap + (l.titles ? l.th + gap : 0) + 1;
  const int legend_w = l.bar_w + gap * 2 + l.speed_w + pad + 3 * fs + gap + l.col_w;
  l.width = std::max({pad + n * (l.wd + 2) + (n - 1) * pad + pad, pad + legend_w + pad, pad + l.header_w + pad});
  l.legend_y = l.top + l.hd + 1 + pad;
  l.height = l.legend_y + l.bar_h + l.gap + l.th + pad;
  return l;
}

// The discs of a state coloured by speed, the domain's left edge at x0 (clipped by the caller).
void draw_discs(cairo_t* cr, const Layout& l, int x0, const Snapshot& s, const Physics& phys, const PngStyle& style) {
  const double r = phys.radius * l.scale;
  for (size_t i = 0; i < s.size(); ++i) {
    const double cx = s.x[i] * l.scale, cy = (phys.height - s.y[i]) * l.scale;  // y up
    if (!std::isfinite(cx) || !std::isfinite(cy) || std::abs(cx) > 1e7 || std::abs(cy) > 1e7) continue;
    colour(cr, viridis(std::hypot(s.vx[i], s.vy[i]) / style.speed_max));
    if (r < 0.71) {  // under a pixel: its nearest pixel
      cairo_rectangle(cr, x0 + std::floor(cx), l.top + std::floor(cy), 1, 1);
    } else {  // anti-aliased
      cairo_new_sub_path(cr);
      cairo_arc(cr, x0 + cx, l.top + cy, r, 0, 2 * M_PI);
    }
    cairo_fill(cr);
  }
}

// Panel p: its title, its discs inside the domain, the column and board boundaries, the walls.
void draw_panel(cairo_t* cr, const Layout& l, int p, const PngPanel& panel, const Physics& phys,
                const PngStyle& style) {
  const int x0 = l.pad + 1 + p * (l.wd + 2 + l.pad), top = l.top, wd = l.wd, hd = l.hd;
  if (l.titles) text(cr, x0 - 1, l.pad + l.th + l.gap, panel.title, kInk);
  cairo_save(cr);
  cairo_rectangle(cr, x0, top, wd, hd);  // the domain
  cairo_clip(cr);
  if (panel.state) draw_discs(cr, l, x0, *panel.state, phys, style);
  cairo_restore(cr);
  auto vline = [&](double xm, int half, Rgb col) {
    const int x = std::clamp(static_cast<int>(std::floor(xm * l.scale)), 0, wd - 1);
    fill(cr, std::max(x0, x0 + x - half), top, std::min(x0 + wd, x0 + x + half + 1), top + hd, col);
  };
  for (double b : panel.boundaries_m) vline(b, 0, kColumn);
  for (double b : panel.board_boundaries_m) vline(b, 1, kBoard);
  frame(cr, x0 - 1, top - 1, x0 + wd + 1, top + hd + 1, kInk);  // the walls
}

// Legend: the colour bar from 0 to speed_max (viridis' stops), then a boundary sample (and a
// board boundary's, below it, when a panel has boards).
void draw_legend(cairo_t* cr, const Layout& l, const std::vector<PngPanel>& panels) {
  const int pad = l.pad, gap = l.gap, fs = l.fs, th = l.th, bar_w = l.bar_w, bar_h = l.bar_h, legend_y = l.legend_y;
  cairo_pattern_t* bar = cairo_pattern_create_linear(pad, 0, pad + bar_w, 0);
  for (int k = 0; k <= 8; ++k) {
    const Rgb v = viridis(k / 8.0);
    cairo_pattern_add_color_stop_rgb(bar, k / 8.0, v.r / 255.0, v.g / 255.0, v.b / 255.0);
  }
  cairo_set_source(cr, bar);
  cairo_rectangle(cr, pad, legend_y, bar_w, bar_h);
  cairo_fill(cr);
  cairo_pattern_destroy(bar);
  frame(cr, pad - 1, legend_y - 1, pad + bar_w + 1, legend_y + bar_h + 1, kInk);
  text(cr, pad, legend_y + bar_h + gap, "0", kInk);
  text(cr, pad + bar_w - l.vmax_w, legend_y + bar_h + gap, l.vmax, kInk);
  int x = pad + bar_w + 2 * gap;
  text(cr, x, legend_y, kSpeedLabel, kInk);
  x += l.speed_w + pad;
  fill(cr, x, legend_y - fs, x + fs, legend_y + th + fs, kColumn);
  text(cr, x + fs + gap, legend_y, kColumnLabel, kInk);
  bool boards = false;
  for (const PngPanel& p : panels) boards = boards || !p.board_boundaries_m.empty();
  if (boards) {  // below the column sample
    const int y = legend_y + bar_h + gap;
    fill(cr, x - fs, y - fs, x + 2 * fs, y + th + fs, kBoard);
    text(cr, x + fs + gap, y, kBoardLabel, kInk);
  }
}

// The surface's PNG bytes; throws when Cairo failed drawing or encoding.
std::string encode_png(const Cairo& c) {
  cairo_surface_flush(c.surface);
  std::string png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(c.surface, append, &png);
  if (st != CAIRO_STATUS_SUCCESS || cairo_status(c.cr) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot draw the PNG image: ") +
                             cairo_status_to_string(st != CAIRO_STATUS_SUCCESS ? st : cairo_status(c.cr)));
  return png;
}

}  // namespace

std::string render_png(const std::vector<PngPanel>& panels, const Physics& phys,
                       const PngStyle& style, const std::string& header) {
  const Layout l = layout_of(panels, phys, style, header);
  static const int registered = std::atexit(release_font_caches);
  (void)registered;
  Cairo c(l.width, l.height);
  fill(c.cr, 0, 0, l.width, l.height, kBackground);
  font(c.cr, l.font_px);
  text(c.cr, l.pad, l.pad, header, kInk);
  for (int p = 0; p < l.n; ++p) draw_panel(c.cr, l, p, panels[static_cast<size_t>(p)], phys, style);
  draw_legend(c.cr, l, panels);
  return encode_png(c);
}

const std::vector<std::string>& PngOutput::names() {
  static const std::vector<std::string> list{"step_#.png"};
  return list;
}

bool PngOutput::writes(const std::string& name) { return io::names_match(names(), name); }

PngOutput::PngOutput(std::string dir, int64_t every, PngStyle style)
    : m_dir(std::move(dir)), m_every(every), m_style(style) {
  if (m_every < 1) throw std::invalid_argument("--png-every must be at least 1");
}

void PngOutput::maybe_write(const hw::EngineView& e, int64_t step, const Snapshot* reference) {
  if (!due(step)) return;
  const Snapshot hw = e.snapshot();
  const double raw_m = e.constants().fmt.pos.lsb() * e.constants().diameter_m;  // pos raw -> m
  PngPanel h{"hardware (16-bit)", &hw, {}, {}};
  for (int k = 1; k < e.columns(); ++k)
    (e.board_of(k - 1) != e.board_of(k) ? h.board_boundaries_m : h.boundaries_m)
        .push_back(static_cast<double>(e.boundary(k)) * raw_m);
  std::vector<PngPanel> panels{h};
  if (reference) panels.push_back({"reference (float)", reference, {}, {}});
  char header[160];
  std::snprintf(header, sizeof header, "step %lld   t = %.6g s   %zu discs   %d columns",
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
