#include "evoprog/report/map.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "canvas.hpp"
#include "colours.hpp"
#include "evoprog/core/error.hpp"

namespace evoprog {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinWidth = 300;
constexpr int kMaxWidth = 16000;

// ---------------------------------------------------------------- colours

using detail::hex;
using detail::kPalette;
using detail::kRamp;
using detail::mix;
using detail::ramp;
using detail::Rgb;

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

constexpr Rgb kInk = hex(0x222222);
constexpr Rgb kFrame = hex(0x444444);
using detail::kRadar;
constexpr Rgb kRadarDark = hex(0xa85400);
using detail::kMissile;
constexpr Rgb kMissileFill = hex(0x707070);
using detail::kNoFly;
constexpr Rgb kNoFlyFill = hex(0xffc4bc);
using detail::kStart;
constexpr Rgb kStartDark = hex(0x0b4d0b);
using detail::kGoal;
constexpr Rgb kGoalDark = hex(0x6e0000);
constexpr Rgb kGround = hex(0x9a7b5a);
constexpr Rgb kGroundEdge = hex(0x5b4126);
constexpr Rgb kSafe = hex(0x3b2a1a);
constexpr Rgb kWhite = hex(0xffffff);

struct PathStyle {
  Rgb colour;
  bool dashed;
};

PathStyle path_style(std::size_t i) { return {kPalette[i % kPalette.size()], (i / kPalette.size()) % 2 == 1}; }

// ---------------------------------------------------------------- cairo RAII

using detail::ContextPtr;
using detail::SurfacePtr;

// ---------------------------------------------------------------- text

// Font sizes and lengths scaled to the output width (u = 1 at 1000 px).
struct Style {
  double u = 1;
  double font = 12;
  double title_font = 16;
  double pad = 12;
  double tick = 5;
  double gap = 4;
};

void set_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// Same metrics on every surface, so that the layout measured beforehand holds.
void set_font_options(cairo_t* cr) {
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, fo);
  cairo_font_options_destroy(fo);
}

double text_width(cairo_t* cr, const std::string& s, double size, bool bold = false) {
  set_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// Draws `s` with its anchor (ax: 0 left .. 1 right; ay: 0 cap top .. 1 baseline) at (x, y).
void draw_text(cairo_t* cr, const std::string& s, double x, double y, double size, bool bold, double ax, double ay,
               Rgb c, double halo = 0) {
  const double w = text_width(cr, s, size, bold);
  const double bx = x - ax * w;
  const double by = y + 0.73 * size * (1 - ay);
  cairo_new_path(cr);
  cairo_move_to(cr, bx, by);
  if (halo > 0) {
    cairo_text_path(cr, s.c_str());
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, halo);
    set_colour(cr, kWhite, 0.9);
    cairo_stroke_preserve(cr);
    set_colour(cr, c);
    cairo_fill(cr);
  } else {
    set_colour(cr, c);
    cairo_show_text(cr, s.c_str());
  }
}

// Text that must fit `max_w`: shortened with "..." when it does not.
std::string fit_text(cairo_t* cr, std::string s, double size, double max_w, bool bold = false) {
  if (text_width(cr, s, size, bold) <= max_w) return s;
  while (!s.empty() && text_width(cr, s + "...", size, bold) > max_w) {
    s.pop_back();
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0u) == 0x80u) s.pop_back();  // UTF-8 tail
    if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0x80u)) s.pop_back();
  }
  return s + "...";
}

// ---------------------------------------------------------------- ticks

// A tick spacing m * 10^e with m in {1, 2, 5}.
struct Step {
  int m = 1;
  int e = 0;
  double value() const { return m * std::pow(10.0, e); }
};

// The smallest nice step >= raw.
Step nice_ceil(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return {1, 0};
  int e = static_cast<int>(std::floor(std::log10(raw)));
  const double f = raw / std::pow(10.0, e);
  if (f <= 1 + 1e-9) return {1, e};
  if (f <= 2 + 1e-9) return {2, e};
  if (f <= 5 + 1e-9) return {5, e};
  return {1, e + 1};
}

Step next_step(Step s) {
  if (s.m == 1) return {2, s.e};
  if (s.m == 2) return {5, s.e};
  return {1, s.e + 1};
}

Step prev_step(Step s) {
  if (s.m == 5) return {2, s.e};
  if (s.m == 2) return {1, s.e};
  return {5, s.e - 1};
}

std::string format_number(double v, Step s) {
  if (std::abs(v) < 1e-9 * s.value()) v = 0;
  return fmt::format("{:.{}f}", v, std::max(0, -s.e));
}

struct Ticks {
  Step step;
  std::vector<double> values;
  std::vector<std::string> labels;
};

Ticks make_ticks(double lo, double hi, Step s) {
  Ticks t;
  t.step = s;
  const double v = s.value();
  const double k0 = std::ceil(lo / v - 1e-9), k1 = std::floor(hi / v + 1e-9);
  if (!(k1 - k0 < 2000)) return t;
  for (double k = k0; k <= k1; k += 1) {
    t.values.push_back(k * v);
    t.labels.push_back(format_number(k * v, s));
  }
  return t;
}

double max_label_width(cairo_t* cr, const Ticks& t, double size) {
  double w = 0;
  for (const auto& l : t.labels) w = std::max(w, text_width(cr, l, size));
  return w;
}

// Nice-number ticks on [lo, hi] drawn over `px` device units, spaced at least
// `min_px` and far enough apart that their labels do not touch.
Ticks choose_ticks(cairo_t* cr, double lo, double hi, double px, bool horizontal, const Style& st, double min_px) {
  const double range = hi - lo > 0 ? hi - lo : 1.0;
  px = std::max(px, 1.0);
  Step s = nice_ceil(range * min_px / px);
  Ticks t = make_ticks(lo, hi, s);
  for (int it = 0; it < 60; ++it) {
    const double need = horizontal ? max_label_width(cr, t, st.font) + 2.5 * st.font : 2.2 * st.font;
    if (s.value() / range * px >= need) break;
    s = next_step(s);
    t = make_ticks(lo, hi, s);
  }
  // Fewer than two ticks do not show the scale: take smaller steps as long as
  // the labels still do not touch.
  for (int it = 0; it < 60 && t.values.size() < 2; ++it) {
    const Step p = prev_step(s);
    Ticks tp = make_ticks(lo, hi, p);
    const double need = horizontal ? max_label_width(cr, tp, st.font) + 0.8 * st.font : 1.3 * st.font;
    if (p.value() / range * px < need) break;
    s = p;
    t = std::move(tp);
  }
  return t;
}

// A nice step giving about `n` levels in [lo, hi].
Step step_for_count(double lo, double hi, double n) {
  Step best = nice_ceil((hi - lo) / n);
  double best_err = std::numeric_limits<double>::infinity();
  for (Step s = nice_ceil((hi - lo) / (3 * n)); s.value() <= (hi - lo); s = next_step(s)) {
    const double count = std::floor(hi / s.value()) - std::ceil(lo / s.value()) + 1;
    const double err = std::abs(count - n);
    if (err < best_err) best_err = err, best = s;
  }
  return best;
}

// ---------------------------------------------------------------- geometry

// A plot area and the data window mapped onto it (y up).
struct View {
  double left = 0, top = 0, w = 1, h = 1;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double X(double x) const { return left + (x - x0) / (x1 - x0) * w; }
  double Y(double y) const { return top + (y1 - y) / (y1 - y0) * h; }
  double right() const { return left + w; }
  double bottom() const { return top + h; }
};

void clip_to(cairo_t* cr, const View& v) {
  cairo_new_path(cr);
  cairo_rectangle(cr, v.left, v.top, v.w, v.h);
  cairo_clip(cr);
}

void star_path(cairo_t* cr, double x, double y, double r) {
  cairo_new_path(cr);
  for (int k = 0; k < 10; ++k) {
    const double a = -kPi / 2 + k * kPi / 5;
    const double rr = k % 2 == 0 ? r : 0.45 * r;
    if (k == 0)
      cairo_move_to(cr, x + rr * std::cos(a), y + rr * std::sin(a));
    else
      cairo_line_to(cr, x + rr * std::cos(a), y + rr * std::sin(a));
  }
  cairo_close_path(cr);
}

void triangle_path(cairo_t* cr, double x, double y, double r) {
  cairo_new_path(cr);
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + 0.9 * r, y + 0.62 * r);
  cairo_line_to(cr, x - 0.9 * r, y + 0.62 * r);
  cairo_close_path(cr);
}

void draw_start_marker(cairo_t* cr, double x, double y, double r, double u) {
  triangle_path(cr, x, y, r);
  set_colour(cr, kStart);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.2 * u);
  set_colour(cr, kStartDark);
  cairo_stroke(cr);
}

void draw_goal_marker(cairo_t* cr, double x, double y, double r, double u) {
  star_path(cr, x, y, r);
  set_colour(cr, kGoal);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.2 * u);
  set_colour(cr, kGoalDark);
  cairo_stroke(cr);
}

void draw_site(cairo_t* cr, double x, double y, double r, Rgb edge, Rgb fill, double fill_alpha, Rgb centre, double u) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * kPi);
  set_colour(cr, fill, fill_alpha);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.6 * u);
  set_colour(cr, edge);
  cairo_stroke(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 2.4 * u, 0, 2 * kPi);
  set_colour(cr, centre);
  cairo_fill(cr);
}

void draw_no_fly(cairo_t* cr, double x0, double y0, double x1, double y1, double u) {
  const double left = std::min(x0, x1), top = std::min(y0, y1);
  const double w = std::abs(x1 - x0), h = std::abs(y1 - y0);
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_rectangle(cr, left, top, w, h);
  set_colour(cr, kNoFlyFill, 0.45);
  cairo_fill_preserve(cr);
  cairo_clip(cr);
  const double sp = 8 * u;
  cairo_new_path(cr);
  for (double d = -h; d < w + sp; d += sp) {
    cairo_move_to(cr, left + d, top + h);
    cairo_line_to(cr, left + d + h, top);
  }
  cairo_set_line_width(cr, 0.75 * u);
  set_colour(cr, kNoFly, 0.45);
  cairo_stroke(cr);
  cairo_restore(cr);
  cairo_new_path(cr);
  cairo_rectangle(cr, left, top, w, h);
  cairo_set_line_width(cr, 1.6 * u);
  set_colour(cr, kNoFly);
  cairo_stroke(cr);
}

void set_path_dash(cairo_t* cr, bool dashed, double u) {
  if (dashed) {
    const double d[] = {8 * u, 4 * u};
    cairo_set_dash(cr, d, 2, 0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

// A polyline with a light casing under it, so that it reads on any relief.
void stroke_with_casing(cairo_t* cr, PathStyle ps, double width, double u) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  set_path_dash(cr, false, u);
  cairo_set_line_width(cr, width + 2.2 * u);
  set_colour(cr, kWhite, ps.colour.r + ps.colour.g + ps.colour.b > 2.0 ? 0.0 : 0.55);
  cairo_stroke_preserve(cr);
  set_path_dash(cr, ps.dashed, u);
  cairo_set_line_width(cr, width);
  set_colour(cr, ps.colour);
  cairo_stroke(cr);
  set_path_dash(cr, false, u);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

// ---------------------------------------------------------------- terrain

double ground(const Scenario& s, double x, double y) { return s.terrain ? s.terrain->height(x, y) : 0.0; }

// Shaded relief of the mission space as an image of rw x rh pixels: ramp colour
// by height, times a hillshade lit from the north-west at 45 degrees. The
// vertical exaggeration is set from the terrain's own slopes so that the relief
// reads at any scale.
SurfacePtr relief_image(const Scenario& s, const Rect& b, int rw, int rh, double hmin, double hmax) {
  SurfacePtr img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, rw, rh));
  if (cairo_surface_status(img.get()) != CAIRO_STATUS_SUCCESS) return nullptr;
  const std::size_t n = static_cast<std::size_t>(rw) * static_cast<std::size_t>(rh);
  std::vector<double> hgt(n), gx(n), gy(n);
  const double px = (b.x1 - b.x0) / rw, py = (b.y1 - b.y0) / rh;
  const double spacing = s.terrain ? s.terrain->spacing() : px;
  // Central differences over at least one grid cell, so that the planar
  // triangles of the grid do not show as facets.
  const double dx = std::max(px, spacing), dy = std::max(py, spacing);
  const double tx0 = s.terrain ? s.terrain->x0() : b.x0, tx1 = s.terrain ? s.terrain->x_max() : b.x1;
  const double ty0 = s.terrain ? s.terrain->y0() : b.y0, ty1 = s.terrain ? s.terrain->y_max() : b.y1;
  for (int j = 0; j < rh; ++j) {
    const double y = b.y1 - (j + 0.5) * py;
    for (int i = 0; i < rw; ++i) {
      const double x = b.x0 + (i + 0.5) * px;
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(rw) + static_cast<std::size_t>(i);
      hgt[k] = ground(s, x, y);
      // One-sided at the grid's border: outside it the clamped triangle planes
      // would draw stripes.
      const double xa = std::max(x - dx, tx0), xb = std::min(x + dx, tx1);
      const double ya = std::max(y - dy, ty0), yb = std::min(y + dy, ty1);
      gx[k] = xb > xa ? (ground(s, xb, y) - ground(s, xa, y)) / (xb - xa) : 0.0;
      gy[k] = yb > ya ? (ground(s, x, yb) - ground(s, x, ya)) / (yb - ya) : 0.0;
    }
  }
  std::vector<double> slope(n);
  for (std::size_t k = 0; k < n; ++k) slope[k] = std::hypot(gx[k], gy[k]);
  double ref = 0;
  if (n > 0) {
    auto mid = slope.begin() + static_cast<long>(n * 9 / 10);
    std::nth_element(slope.begin(), mid, slope.end());
    ref = *mid;
    if (!(ref > 0)) ref = *std::max_element(slope.begin(), slope.end());
  }
  const bool shade = std::isfinite(ref) && ref > 0;
  const double z = shade ? 0.8 / ref : 1.0;
  const double lx = -0.5, ly = 0.5, lz = std::sqrt(0.5);  // light from the north-west, 45 degrees up
  const double range = hmax - hmin;

  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  for (int j = 0; j < rh; ++j) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(j) * stride);
    for (int i = 0; i < rw; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(rw) + static_cast<std::size_t>(i);
      Rgb c = std::isfinite(hgt[k]) ? ramp(range > 0 ? (hgt[k] - hmin) / range : 0.5) : hex(0xbbbbbb);
      if (shade && std::isfinite(gx[k]) && std::isfinite(gy[k])) {
        const double nx = -z * gx[k], ny = -z * gy[k];
        const double lit = std::max(0.0, (nx * lx + ny * ly + lz) / std::sqrt(nx * nx + ny * ny + 1));
        const double f = 0.42 + 0.82 * lit;  // 1.0 on flat ground
        c = f <= 1 ? Rgb{c.r * f, c.g * f, c.b * f} : mix(c, kWhite, std::min(0.6, (f - 1) * 1.5));
      }
      const auto to8 = [](double v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); };
      row[i] = 0xff000000u | (to8(c.r) << 16) | (to8(c.g) << 8) | to8(c.b);
    }
  }
  cairo_surface_mark_dirty(img.get());
  return img;
}

// Contour lines by marching squares on a sample grid of about 200 points along
// the longer side.
void draw_contours(cairo_t* cr, const Scenario& s, const View& v, const std::vector<double>& levels, double u) {
  if (levels.empty() || !s.terrain) return;
  const double rx = v.x1 - v.x0, ry = v.y1 - v.y0;
  const int nx = rx >= ry ? 200 : std::max(2, static_cast<int>(std::lround(200 * rx / ry)));
  const int ny = rx >= ry ? std::max(2, static_cast<int>(std::lround(200 * ry / rx))) : 200;
  std::vector<double> g(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  const auto at = [&](int i, int j) -> double& {
    return g[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
  };
  const auto gxw = [&](double i) { return v.x0 + i * rx / (nx - 1); };
  const auto gyw = [&](double j) { return v.y0 + j * ry / (ny - 1); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) at(i, j) = ground(s, gxw(i), gyw(j));

  cairo_new_path(cr);
  for (double lv : levels) {
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        const double a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        const int code = (a > lv ? 1 : 0) | (b > lv ? 2 : 0) | (c > lv ? 4 : 0) | (d > lv ? 8 : 0);
        if (code == 0 || code == 15) continue;
        // Crossing point on edge e: 0 bottom (a-b), 1 right (b-c), 2 top (c-d), 3 left (d-a).
        const auto pt = [&](int e, double& px, double& py) {
          const auto lerp = [&](double p, double q) { return (lv - p) / (q - p); };
          double fi = i, fj = j;
          if (e == 0) fi += lerp(a, b);
          if (e == 1) fi += 1, fj += lerp(b, c);
          if (e == 2) fi += lerp(d, c), fj += 1;
          if (e == 3) fj += lerp(a, d);
          px = v.X(gxw(fi));
          py = v.Y(gyw(fj));
        };
        const auto seg = [&](int e0, int e1) {
          double x0, y0, x1, y1;
          pt(e0, x0, y0);
          pt(e1, x1, y1);
          cairo_move_to(cr, x0, y0);
          cairo_line_to(cr, x1, y1);
        };
        const bool centre_above = (a + b + c + d) / 4 > lv;
        switch (code) {
          case 1:
          case 14:
            seg(3, 0);
            break;
          case 2:
          case 13:
            seg(0, 1);
            break;
          case 3:
          case 12:
            seg(3, 1);
            break;
          case 4:
          case 11:
            seg(1, 2);
            break;
          case 6:
          case 9:
            seg(0, 2);
            break;
          case 7:
          case 8:
            seg(3, 2);
            break;
          case 5:
            if (centre_above)
              seg(0, 1), seg(2, 3);
            else
              seg(3, 0), seg(1, 2);
            break;
          case 10:
            if (centre_above)
              seg(3, 0), seg(1, 2);
            else
              seg(0, 1), seg(2, 3);
            break;
          default:
            break;
        }
      }
    }
  }
  cairo_set_line_width(cr, 0.7 * u);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  set_colour(cr, hex(0x2a2016), 0.45);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

// ---------------------------------------------------------------- axes

void draw_axes(cairo_t* cr, const View& v, const Ticks& tx, const Ticks& ty, const Style& st, bool grid,
               const std::string& xtitle, const std::string& ytitle, double ytitle_x) {
  if (grid) {
    cairo_new_path(cr);
    for (double x : tx.values) cairo_move_to(cr, v.X(x), v.top), cairo_line_to(cr, v.X(x), v.bottom());
    for (double y : ty.values) cairo_move_to(cr, v.left, v.Y(y)), cairo_line_to(cr, v.right(), v.Y(y));
    cairo_set_line_width(cr, 0.6 * st.u);
    set_colour(cr, hex(0xdddddd));
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
  for (double x : tx.values) cairo_move_to(cr, v.X(x), v.bottom()), cairo_line_to(cr, v.X(x), v.bottom() + st.tick);
  for (double y : ty.values) cairo_move_to(cr, v.left, v.Y(y)), cairo_line_to(cr, v.left - st.tick, v.Y(y));
  cairo_rectangle(cr, v.left, v.top, v.w, v.h);
  cairo_set_line_width(cr, 1.0 * st.u);
  set_colour(cr, kFrame);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < tx.values.size(); ++k)
    draw_text(cr, tx.labels[k], v.X(tx.values[k]), v.bottom() + st.tick + st.gap, st.font, false, 0.5, 0, kInk);
  for (std::size_t k = 0; k < ty.values.size(); ++k)
    draw_text(cr, ty.labels[k], v.left - st.tick - st.gap, v.Y(ty.values[k]), st.font, false, 1, 0.5, kInk);
  draw_text(cr, xtitle, v.left + v.w / 2, v.bottom() + st.tick + 2 * st.gap + 1.5 * st.font, st.font, false, 0.5, 0,
            kInk);
  cairo_save(cr);
  cairo_translate(cr, ytitle_x, v.top + v.h / 2);
  cairo_rotate(cr, -kPi / 2);
  draw_text(cr, ytitle, 0, 0, st.font, false, 0.5, 0.5, kInk);
  cairo_restore(cr);
}

// ---------------------------------------------------------------- legend

enum class Swatch { Path, Radar, Missile, NoFly, Start, Goal, Ground, Safe, OtherGround };

struct LegendItem {
  Swatch kind;
  PathStyle style;
  std::string label;
};

struct Legend {
  std::vector<LegendItem> items;
  double swatch_w = 0, row_h = 0, inner = 0;
  double width(cairo_t* cr, const Style& st) const {
    double w = 0;
    for (const auto& it : items) w = std::max(w, text_width(cr, it.label, st.font));
    return 2 * inner + swatch_w + st.gap * 2 + w;
  }
  double height() const { return 2 * inner + row_h * static_cast<double>(items.size()); }
};

void draw_swatch(cairo_t* cr, const LegendItem& it, double x, double y, double w, double u) {
  const double cx = x + w / 2, r = 0.32 * w;
  switch (it.kind) {
    case Swatch::Path:
      cairo_new_path(cr);
      cairo_move_to(cr, x, y), cairo_line_to(cr, x + w, y);
      stroke_with_casing(cr, it.style, 2.0 * u, u);
      break;
    case Swatch::Radar:
      draw_site(cr, cx, y, r, kRadar, kRadar, 0.25, kRadarDark, u);
      break;
    case Swatch::Missile:
      draw_site(cr, cx, y, r, kMissile, kMissileFill, 0.24, kMissile, u);
      break;
    case Swatch::NoFly:
      draw_no_fly(cr, x + 0.1 * w, y - 0.3 * w, x + 0.9 * w, y + 0.3 * w, u);
      break;
    case Swatch::Start:
      draw_start_marker(cr, cx, y, 7 * u, u);
      break;
    case Swatch::Goal:
      draw_goal_marker(cr, cx, y, 8 * u, u);
      break;
    case Swatch::Ground:
      cairo_new_path(cr);
      cairo_rectangle(cr, x, y - 0.25 * w, w, 0.5 * w);
      set_colour(cr, kGround, 0.6);
      cairo_fill_preserve(cr);
      cairo_set_line_width(cr, 1.0 * u);
      set_colour(cr, kGroundEdge);
      cairo_stroke(cr);
      break;
    case Swatch::Safe:
    case Swatch::OtherGround: {
      const bool safe = it.kind == Swatch::Safe;
      const double d[] = {(safe ? 6 : 4) * u, 3 * u};
      cairo_new_path(cr);
      cairo_move_to(cr, x, y), cairo_line_to(cr, x + w, y);
      cairo_set_dash(cr, d, 2, 0);
      cairo_set_line_width(cr, (safe ? 1.3 : 1.0) * u);
      set_colour(cr, safe ? kSafe : it.style.colour);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      break;
    }
  }
}

void draw_legend(cairo_t* cr, const Legend& lg, double x, double y, double w, const Style& st) {
  if (lg.items.empty()) return;
  cairo_new_path(cr);
  cairo_rectangle(cr, x, y, w, lg.height());
  set_colour(cr, kWhite, 0.92);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 0.8 * st.u);
  set_colour(cr, hex(0x999999));
  cairo_stroke(cr);
  const double text_x = x + lg.inner + lg.swatch_w + 2 * st.gap;
  const double max_text = x + w - lg.inner - text_x;
  for (std::size_t k = 0; k < lg.items.size(); ++k) {
    const double cy = y + lg.inner + (static_cast<double>(k) + 0.5) * lg.row_h;
    draw_swatch(cr, lg.items[k], x + lg.inner, cy, lg.swatch_w, st.u);
    draw_text(cr, fit_text(cr, lg.items[k].label, st.font, max_text), text_x, cy, st.font, false, 0, 0.5, kInk);
  }
}

// ---------------------------------------------------------------- profile

// One path's altitude profile: flight height at the waypoints and the ground
// sampled along the segments, against the horizontal distance from the start.
struct Profile {
  std::vector<double> wd, wz;  // waypoints: distance, height
  std::vector<double> gd, gh;  // ground samples: distance, height
  double length = 0;
};

Profile make_profile(const Scenario& s, const Path3& raw) {
  Profile pr;
  Path3 p;  // the waypoints with a horizontal position
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (std::isfinite(raw.x[i]) && std::isfinite(raw.y[i])) p.push_back(raw[i]);
  const std::size_t n = p.size();
  if (n == 0) return pr;
  pr.wd.push_back(0);
  pr.wz.push_back(p.z[0]);
  for (std::size_t i = 1; i < n; ++i) {
    pr.length += std::hypot(p.x[i] - p.x[i - 1], p.y[i] - p.y[i - 1]);
    pr.wd.push_back(pr.length);
    pr.wz.push_back(p.z[i]);
  }
  const double step = pr.length > 0 ? pr.length / 400 : 1;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double seg = pr.wd[i + 1] - pr.wd[i];
    const int parts = std::max(1, static_cast<int>(std::ceil(seg / step - 1e-9)));
    for (int k = 0; k < parts; ++k) {
      const double t = static_cast<double>(k) / parts;
      pr.gd.push_back(pr.wd[i] + t * seg);
      pr.gh.push_back(ground(s, p.x[i] + t * (p.x[i + 1] - p.x[i]), p.y[i] + t * (p.y[i + 1] - p.y[i])));
    }
  }
  pr.gd.push_back(pr.length);
  pr.gh.push_back(ground(s, p.x[n - 1], p.y[n - 1]));
  return pr;
}

void polyline(cairo_t* cr, const View& v, const std::vector<double>& xs, const std::vector<double>& ys, double dy = 0) {
  cairo_new_path(cr);
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (!std::isfinite(xs[k]) || !std::isfinite(ys[k])) continue;
    cairo_line_to(cr, v.X(xs[k]), v.Y(ys[k] + dy));
  }
}

void draw_profile_data(cairo_t* cr, const std::vector<Profile>& prs, const View& v, double safe, const Style& st) {
  const double u = st.u;
  cairo_save(cr);
  clip_to(cr, v);
  // Ground of the first path, filled down to the axis.
  if (!prs.empty() && prs[0].gd.size() >= 2) {
    const Profile& p = prs[0];
    polyline(cr, v, p.gd, p.gh);
    cairo_line_to(cr, v.X(p.gd.back()), v.bottom() + 2);
    cairo_line_to(cr, v.X(p.gd.front()), v.bottom() + 2);
    cairo_close_path(cr);
    set_colour(cr, kGround, 0.6);
    cairo_fill(cr);
    polyline(cr, v, p.gd, p.gh);
    cairo_set_line_width(cr, 1.0 * u);
    set_colour(cr, kGroundEdge);
    cairo_stroke(cr);
    polyline(cr, v, p.gd, p.gh, safe);
    const double d[] = {6 * u, 3 * u};
    cairo_set_dash(cr, d, 2, 0);
    cairo_set_line_width(cr, 1.3 * u);
    set_colour(cr, kSafe);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (std::size_t i = 1; i < prs.size(); ++i) {
    if (prs[i].gd.size() < 2) continue;
    polyline(cr, v, prs[i].gd, prs[i].gh);
    const double d[] = {4 * u, 3 * u};
    cairo_set_dash(cr, d, 2, 0);
    cairo_set_line_width(cr, 1.0 * u);
    set_colour(cr, path_style(i).colour, 0.9);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (std::size_t i = 0; i < prs.size(); ++i) {
    if (prs[i].wd.empty()) continue;
    if (prs[i].wd.size() == 1) {
      cairo_new_path(cr);
      cairo_arc(cr, v.X(prs[i].wd[0]), v.Y(prs[i].wz[0]), 3 * u, 0, 2 * kPi);
      set_colour(cr, path_style(i).colour);
      cairo_fill(cr);
      continue;
    }
    polyline(cr, v, prs[i].wd, prs[i].wz);
    stroke_with_casing(cr, path_style(i), 2.0 * u, u);
  }
  cairo_restore(cr);
}

// ---------------------------------------------------------------- layout

struct Layout {
  int width = 0, height = 0;
  Style st;
  std::string title;
  bool path_ends = false;  ///< MapOptions::path_ends, with at least one path
  double title_y = 0;
  View map;
  Ticks map_tx, map_ty;
  double ytitle_x = 0;
  double column_x = 0, column_w = 0;
  Legend legend;
  double legend_y = 0;
  double cbar_y = 0, cbar_h = 0, cbar_w = 0;
  Ticks cbar_ticks;
  bool has_relief = false;
  double hmin = 0, hmax = 0;
  std::vector<double> contour_levels;
  Step contour_step;
  std::string cbar_head;
  bool profile = false;
  std::vector<Profile> profiles;
  View prof;
  Ticks prof_tx, prof_ty;
  double prof_header_y = 0;
  Legend prof_legend;
};

Layout make_layout(cairo_t* cr, const Scenario& s, const std::vector<MapPath>& paths, const MapOptions& opt) {
  Layout L;
  L.width = opt.width;
  Style& st = L.st;
  st.u = std::max(0.75, opt.width / 1000.0);
  st.font = std::max(9.0, 12.5 * st.u);
  st.title_font = 1.35 * st.font;
  st.pad = 12 * st.u;
  st.tick = 5 * st.u;
  st.gap = std::max(3.0, 4 * st.u);
  const double W = opt.width;

  L.title = opt.title.empty() ? s.name : opt.title;
  Rect b = s.bounds;
  if (!(b.x1 > b.x0)) b.x1 = b.x0 + 1;
  if (!(b.y1 > b.y0)) b.y1 = b.y0 + 1;
  const double rx = b.x1 - b.x0, ry = b.y1 - b.y0;

  // Relief and its colour bar.
  if (s.terrain) {
    L.hmin = s.terrain->min_height();
    L.hmax = s.terrain->max_height();
    L.has_relief = std::isfinite(L.hmin) && std::isfinite(L.hmax);
  }
  if (L.has_relief && L.hmax > L.hmin) {
    L.contour_step = step_for_count(L.hmin, L.hmax, 10);
    for (double lv : make_ticks(L.hmin, L.hmax, L.contour_step).values)
      if (lv > L.hmin && lv < L.hmax) L.contour_levels.push_back(lv);
  }
  L.cbar_head = L.contour_levels.empty()
                    ? std::string("height")
                    : fmt::format("height (contours every {})", format_number(L.contour_step.value(), L.contour_step));

  // Legends.
  Legend& lg = L.legend;
  lg.swatch_w = 26 * st.u;
  lg.row_h = 1.75 * st.font;
  lg.inner = 0.6 * st.font;
  for (std::size_t i = 0; i < paths.size(); ++i)
    lg.items.push_back(
        {Swatch::Path, path_style(i), paths[i].label.empty() ? fmt::format("path {}", i + 1) : paths[i].label});
  L.path_ends = opt.path_ends && !paths.empty();
  lg.items.push_back({Swatch::Start, {}, L.path_ends ? "start of path k (Sk)" : "start (S)"});
  lg.items.push_back({Swatch::Goal, {}, L.path_ends ? "goal of path k (Tk)" : "goal (T)"});
  if (!s.radars.empty()) lg.items.push_back({Swatch::Radar, {}, "radar"});
  if (!s.missiles.empty()) lg.items.push_back({Swatch::Missile, {}, "missile"});
  if (!s.no_fly_zones.empty()) lg.items.push_back({Swatch::NoFly, {}, "no-fly zone"});

  L.profile = opt.profile && !paths.empty();
  if (L.profile) {
    for (const auto& p : paths) L.profiles.push_back(make_profile(s, p.waypoints));
    Legend& pl = L.prof_legend;
    pl.swatch_w = lg.swatch_w, pl.row_h = lg.row_h, pl.inner = lg.inner;
    pl.items.push_back({Swatch::Ground, {}, paths.size() > 1 ? "ground (first path)" : "ground"});
    pl.items.push_back({Swatch::Safe, {}, fmt::format("ground + safe height {:g}", s.safe_height)});
    if (paths.size() > 1) pl.items.push_back({Swatch::OtherGround, path_style(1), "ground (other paths)"});
    pl.items.push_back({Swatch::Path, {kInk, false}, "flight height (path colour)"});
  }

  // Right column: legends and colour bar.
  const Step cbar_guess = nice_ceil((L.hmax - L.hmin) / 5);
  const double cbar_label_w = L.has_relief ? std::max(text_width(cr, format_number(L.hmax, cbar_guess), st.font),
                                                      text_width(cr, format_number(L.hmin, cbar_guess), st.font))
                                           : 0;
  L.cbar_w = 14 * st.u;
  double col = std::max(lg.width(cr, st), L.profile ? L.prof_legend.width(cr, st) : 0.0);
  if (L.has_relief)
    col = std::max({col, L.cbar_w + st.tick + st.gap + cbar_label_w, text_width(cr, L.cbar_head, st.font)});
  L.column_w = std::min(col, 0.3 * W);

  // Heights in the profile.
  double plo = std::numeric_limits<double>::infinity(), phi = -plo, dmax = 0;
  for (const auto& p : L.profiles) {
    for (double h : p.gh) plo = std::min(plo, h), phi = std::max(phi, h + s.safe_height);
    for (double z : p.wz)
      if (std::isfinite(z)) plo = std::min(plo, z), phi = std::max(phi, z);
    dmax = std::max(dmax, p.length);
  }
  if (!(phi > plo)) {
    const double c = std::isfinite(plo) ? plo : 0;
    plo = c - 1, phi = c + 1;
  }
  const double pr = phi - plo;
  plo -= 0.06 * pr, phi += 0.1 * pr;
  if (!(dmax > 0)) dmax = 1;

  // Horizontal layout: the y labels' width sets the left margin, which sets
  // the plot size, which sets the ticks; two rounds settle it.
  const double title_h = L.title.empty() ? st.pad : st.pad + 1.6 * st.title_font;
  L.title_y = st.pad + 0.8 * st.title_font;
  const double xband = st.tick + st.gap + st.font + 2 * st.gap + st.font + st.pad;
  double ylab_w = text_width(cr, format_number(b.y1, nice_ceil(ry / 8)), st.font);
  double xlab_w = text_width(cr, format_number(b.x1, nice_ceil(rx / 8)), st.font);
  double prof_h = 0;
  for (int round = 0; round < 3; ++round) {
    L.ytitle_x = st.pad + 0.5 * st.font;
    const double left = st.pad + 1.2 * st.font + st.gap + ylab_w + st.gap + st.tick;
    const double right_gap = std::max(2 * st.pad, 0.5 * xlab_w + st.pad);
    L.column_x = W - st.pad - L.column_w;
    const double full_w = std::max(50.0, L.column_x - right_gap - left);
    double pw = full_w, ph = pw * ry / rx;
    const double max_h = 1.6 * W;
    if (ph > max_h) ph = max_h, pw = ph * rx / ry;
    L.map = View{left, title_h, pw, ph, b.x0, b.x1, b.y0, b.y1};
    const Ticks tx = choose_ticks(cr, b.x0, b.x1, pw, true, st, 60 * st.u);
    const Ticks ty = choose_ticks(cr, b.y0, b.y1, ph, false, st, 45 * st.u);
    // The same step on both axes, as on a map, unless one axis would then show
    // fewer than two ticks.
    const Step common = tx.step.value() >= ty.step.value() ? tx.step : ty.step;
    L.map_tx = make_ticks(b.x0, b.x1, common);
    L.map_ty = make_ticks(b.y0, b.y1, common);
    if (L.map_tx.values.size() < 2 || L.map_ty.values.size() < 2) L.map_tx = tx, L.map_ty = ty;
    double need_w = max_label_width(cr, L.map_ty, st.font);
    xlab_w = max_label_width(cr, L.map_tx, st.font);
    if (L.profile) {
      prof_h = std::clamp(0.3 * full_w, 130 * st.u, 380 * st.u);
      L.prof = View{left, 0, full_w, prof_h, 0, dmax, plo, phi};
      L.prof_tx = choose_ticks(cr, 0, dmax, full_w, true, st, 60 * st.u);
      L.prof_ty = choose_ticks(cr, plo, phi, prof_h, false, st, 35 * st.u);
      need_w = std::max(need_w, max_label_width(cr, L.prof_ty, st.font));
      xlab_w = std::max(xlab_w, max_label_width(cr, L.prof_tx, st.font));
    }
    if (need_w <= ylab_w + 0.5) break;
    ylab_w = need_w;
  }

  // Vertical layout of the right column beside the map.
  L.legend_y = L.map.top;
  double col_bottom = L.legend_y + lg.height();
  if (L.has_relief) {
    L.cbar_h = std::clamp(0.45 * L.map.h, 130 * st.u, 260 * st.u);
    L.cbar_y = col_bottom + 2 * st.pad + 1.5 * st.font;
    L.cbar_ticks = choose_ticks(cr, L.hmin, std::max(L.hmax, L.hmin + 1e-9), L.cbar_h, false, st, 28 * st.u);
    col_bottom = L.cbar_y + L.cbar_h + st.font;
  }
  double y = std::max(L.map.bottom() + xband, col_bottom + st.pad);
  if (L.profile) {
    L.prof_header_y = y + st.pad;
    L.prof.top = L.prof_header_y + 1.3 * st.title_font + st.gap;
    y = std::max(L.prof.bottom() + xband, L.prof.top + L.prof_legend.height() + st.pad);
  }
  L.height = static_cast<int>(std::ceil(y));
  return L;
}

// ---------------------------------------------------------------- drawing

void draw_colour_bar(cairo_t* cr, const Layout& L) {
  const Style& st = L.st;
  const double x = L.column_x, y = L.cbar_y, w = L.cbar_w, h = L.cbar_h;
  draw_text(cr, fit_text(cr, L.cbar_head, st.font, L.column_w), x, y - st.gap - 0.4 * st.font, st.font, false, 0, 1,
            kInk);
  cairo_pattern_t* grad = cairo_pattern_create_linear(0, y + h, 0, y);
  for (const auto& stop : kRamp) cairo_pattern_add_color_stop_rgb(grad, stop.t, stop.c.r, stop.c.g, stop.c.b);
  cairo_new_path(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source(cr, grad);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(grad);
  cairo_set_line_width(cr, 0.8 * st.u);
  set_colour(cr, kFrame);
  cairo_stroke(cr);
  const double range = L.hmax - L.hmin;
  const auto ypos = [&](double hv) { return range > 0 ? y + h - (hv - L.hmin) / range * h : y + h / 2; };
  cairo_new_path(cr);
  for (double lv : L.contour_levels) cairo_move_to(cr, x, ypos(lv)), cairo_line_to(cr, x + w, ypos(lv));
  cairo_set_line_width(cr, 0.7 * st.u);
  set_colour(cr, hex(0x2a2016), 0.5);
  cairo_stroke(cr);
  cairo_new_path(cr);
  for (double t : L.cbar_ticks.values) cairo_move_to(cr, x + w, ypos(t)), cairo_line_to(cr, x + w + st.tick, ypos(t));
  set_colour(cr, kFrame);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < L.cbar_ticks.values.size(); ++k)
    draw_text(cr, L.cbar_ticks.labels[k], x + w + st.tick + st.gap, ypos(L.cbar_ticks.values[k]), st.font, false, 0,
              0.5, kInk);
}

// Distance from (px, py) to the segment (ax, ay)-(bx, by).
double segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

// Writes a start/goal label beside its marker, on the side farthest from the
// drawn paths and inside the plot.
void place_marker_label(cairo_t* cr, const std::string& t, double x, double y, const View& v,
                        const std::vector<MapPath>& paths, const Style& st) {
  const double size = 1.15 * st.font, off = 10 * st.u;
  const double w = text_width(cr, t, size, true), h = 0.73 * size;
  double best_score = -std::numeric_limits<double>::infinity(), bx = x + off, by = y - off;
  double best_ax = 0, best_ay = 1;
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4 - kPi / 4;  // up-right first
    const double dx = std::cos(a), dy = std::sin(a);
    const double ax = dx > 0.3 ? 0 : (dx < -0.3 ? 1 : 0.5), ay = dy > 0.3 ? 0 : (dy < -0.3 ? 1 : 0.5);
    const double lx = x + dx * off, ly = y + dy * off;
    const double cx = lx + (0.5 - ax) * w, cy = ly + (0.5 - ay) * h;
    const double left = cx - w / 2, top = cy - h / 2;
    double score = std::numeric_limits<double>::infinity();
    for (const auto& mp : paths) {
      const Path3& p = mp.waypoints;
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
        score = std::min(score, segment_distance(cx, cy, v.X(p.x[i]), v.Y(p.y[i]), v.X(p.x[i + 1]), v.Y(p.y[i + 1])));
    }
    if (!std::isfinite(score)) score = 1e9;
    score = std::min(score, 4 * off) - k * 1e-3;  // beyond 4 offsets every side is as good; keep the order
    const bool inside = left >= v.left && left + w <= v.right() && top >= v.top && top + h <= v.bottom();
    if (!inside) score -= 1e6;
    if (score > best_score) best_score = score, bx = lx, by = ly, best_ax = ax, best_ay = ay;
  }
  draw_text(cr, t, bx, by, size, true, best_ax, best_ay, kInk, 3 * st.u);
}

void draw_map(cairo_t* cr, const Layout& L, const Scenario& s, const std::vector<MapPath>& paths) {
  const Style& st = L.st;
  const double u = st.u;
  const View& v = L.map;
  set_font_options(cr);
  set_colour(cr, kWhite);
  cairo_paint(cr);

  if (!L.title.empty()) {
    // Centred over the map, moved sideways where it would leave the page.
    const std::string t = fit_text(cr, L.title, st.title_font, L.width - 2 * st.pad, true);
    const double tw = text_width(cr, t, st.title_font, true);
    const double tx = std::clamp(v.left + v.w / 2 - tw / 2, st.pad, L.width - st.pad - tw);
    draw_text(cr, t, tx, L.title_y, st.title_font, true, 0, 0.5, kInk);
  }

  cairo_save(cr);
  clip_to(cr, v);
  if (L.has_relief) {
    const int rw = std::max(1, static_cast<int>(std::ceil(v.w)));
    const int rh = std::max(1, static_cast<int>(std::ceil(v.h)));
    const Rect b{v.x0, v.x1, v.y0, v.y1};
    if (SurfacePtr img = relief_image(s, b, rw, rh, L.hmin, L.hmax)) {
      cairo_save(cr);
      cairo_translate(cr, v.left, v.top);
      cairo_scale(cr, v.w / rw, v.h / rh);
      cairo_set_source_surface(cr, img.get(), 0, 0);
      cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
      cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
      cairo_paint(cr);
      cairo_restore(cr);
    }
    draw_contours(cr, s, v, L.contour_levels, u);
  } else {
    set_colour(cr, hex(0xf4f4f0));
    cairo_paint(cr);
  }

  const double scale = v.w / (v.x1 - v.x0);
  for (const Rect& r : s.no_fly_zones) draw_no_fly(cr, v.X(r.x0), v.Y(r.y0), v.X(r.x1), v.Y(r.y1), u);
  for (const Site& m : s.missiles)
    draw_site(cr, v.X(m.center.x), v.Y(m.center.y), m.radius * scale, kMissile, kMissileFill, 0.24, kMissile, u);
  for (const Site& r : s.radars)
    draw_site(cr, v.X(r.center.x), v.Y(r.center.y), r.radius * scale, kRadar, kRadar, 0.22, kRadarDark, u);

  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Path3& p = paths[i].waypoints;
    if (p.size() == 1) {
      cairo_new_path(cr);
      cairo_arc(cr, v.X(p.x[0]), v.Y(p.y[0]), 3 * u, 0, 2 * kPi);
      set_colour(cr, path_style(i).colour);
      cairo_fill(cr);
      continue;
    }
    polyline(cr, v, p.x, p.y);
    stroke_with_casing(cr, path_style(i), 2.0 * u, u);
  }
  cairo_restore(cr);

  // Start and goal stay visible even at the border of the map: the
  // scenario's, or each path's own (MapOptions::path_ends), a little smaller.
  const auto mark_ends = [&](double x0, double y0, double x1, double y1, const std::string& tag, double r) {
    const double sx = v.X(x0), sy = v.Y(y0), gx = v.X(x1), gy = v.Y(y1);
    draw_start_marker(cr, sx, sy, r * u, u);
    draw_goal_marker(cr, gx, gy, (r + 1) * u, u);
    place_marker_label(cr, "S" + tag, sx, sy, v, paths, st);
    place_marker_label(cr, "T" + tag, gx, gy, v, paths, st);
  };
  if (L.path_ends) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const Path3& p = paths[i].waypoints;
      if (p.size() > 0) mark_ends(p.x.front(), p.y.front(), p.x.back(), p.y.back(), std::to_string(i + 1), 7);
    }
  } else {
    mark_ends(s.start.x, s.start.y, s.goal.x, s.goal.y, "", 8);
  }

  draw_axes(cr, v, L.map_tx, L.map_ty, st, false, "x", "y", L.ytitle_x);
  draw_legend(cr, L.legend, L.column_x, L.legend_y, L.column_w, st);
  if (L.has_relief) draw_colour_bar(cr, L);

  if (L.profile) {
    draw_text(cr, "Altitude profile", L.prof.left, L.prof_header_y, st.title_font, true, 0, 0, kInk);
    draw_axes(cr, L.prof, L.prof_tx, L.prof_ty, st, true, "distance along the path from its start (horizontal)",
              "height", L.ytitle_x);
    draw_profile_data(cr, L.profiles, L.prof, s.safe_height, st);
    cairo_new_path(cr);
    cairo_rectangle(cr, L.prof.left, L.prof.top, L.prof.w, L.prof.h);
    cairo_set_line_width(cr, 1.0 * u);
    set_colour(cr, kFrame);
    cairo_stroke(cr);
    draw_legend(cr, L.prof_legend, L.column_x, L.prof.top, L.column_w, st);
  }
}

}  // namespace

void render_map(const Scenario& s, const std::vector<MapPath>& paths, const MapOptions& opt, const std::string& path) {
  detail::drawing_format(path, "map");
  const Rect& b = s.bounds;
  if (!std::isfinite(b.x0) || !std::isfinite(b.x1) || !std::isfinite(b.y0) || !std::isfinite(b.y1))
    throw InputError(fmt::format("{}: cannot draw a map of non-finite bounds", path));
  if (opt.width < kMinWidth || opt.width > kMaxWidth)
    throw InputError(fmt::format("{}: map width {} out of range [{}, {}]", path, opt.width, kMinWidth, kMaxWidth));

  // Lay out with a scratch context, so that the SVG surface can be created at its final size.
  SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  ContextPtr mcr(cairo_create(scratch.get()));
  set_font_options(mcr.get());
  const Layout L = make_layout(mcr.get(), s, paths, opt);

  detail::render_to_file(path, "map", L.width, L.height, [&](cairo_t* cr) { draw_map(cr, L, s, paths); });
}

}  // namespace evoprog
