#include "evoprog/bench/charts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../report/canvas.hpp"
#include "../report/draw.hpp"
#include "evoprog/bench/stats.hpp"
#include "evoprog/registry/planners.hpp"

namespace evoprog::bench {
namespace {

using namespace detail::draw;

constexpr Rgb kPalette[] = {rgb(0x1f77b4), rgb(0xff7f0e), rgb(0x2ca02c), rgb(0xd62728), rgb(0x9467bd),
                            rgb(0x8c564b), rgb(0xe377c2), rgb(0x7f7f7f), rgb(0xbcbd22), rgb(0x17becf),
                            rgb(0x393b79), rgb(0xad494a), rgb(0x637939), rgb(0x7b4173)};
constexpr Rgb kEp = rgb(0x000000);

/// A planner's colour: EP black, the others by their place in the registry, so
/// that a planner keeps its colour in every figure.
Rgb colour_of(const std::string& name) {
  if (name == "EP") return kEp;
  const auto& list = named_planners();
  std::size_t i = 0;
  while (i < list.size() && list[i].name != name) ++i;
  return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

void heading(cairo_t* cr, const ChartText& t, double w) {
  colour(cr, kWhite);
  cairo_paint(cr);
  text(cr, t.title, w / 2, 14, 16, 0.5, 0, true);
  if (!t.subtitle.empty()) text(cr, t.subtitle, w / 2, 36, 12, 0.5, 0, false, kFrame);
}

void axis_y(cairo_t* cr, const PlotFrame& f, const std::string& label, bool log_scale = false) {
  const double step = nice_step(f.y1 - f.y0, 6);
  cairo_set_line_width(cr, 1);
  for (double v = std::ceil(f.y0 / step) * step; v <= f.y1 + 1e-9 * step; v += step) {
    colour(cr, kGrid);
    cairo_move_to(cr, f.left, f.Y(v));
    cairo_line_to(cr, f.left + f.w, f.Y(v));
    cairo_stroke(cr);
    text(cr, tick_label(v, step), f.left - 6, f.Y(v), 11, 1, 0.5);
  }
  (void)log_scale;
  colour(cr, kFrame);
  cairo_rectangle(cr, f.left, f.top, f.w, f.h);
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_translate(cr, f.left - 52, f.top + f.h / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, label, 0, 0, 12, 0.5, 0.5);
  cairo_restore(cr);
}

void category_labels(cairo_t* cr, const PlotFrame& f, const std::vector<std::string>& labels) {
  const double slot = f.w / static_cast<double>(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double x = f.left + slot * (static_cast<double>(i) + 0.5);
    cairo_save(cr);
    cairo_translate(cr, x, f.top + f.h + 8);
    cairo_rotate(cr, labels.size() > 8 ? M_PI / 6 : 0);
    text(cr, labels[i], 0, 0, 11, labels.size() > 8 ? 0 : 0.5, 0, labels[i] == "EP", colour_of(labels[i]));
    cairo_restore(cr);
  }
}

}  // namespace

void render_box_plot(const std::vector<BoxSeries>& series, const ChartText& t, const std::string& path) {
  const int W = 900, H = 520;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : series)
    for (double v : s.values) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) hi = lo + 1;
  const double pad = 0.05 * (hi - lo);
  PlotFrame f{80, 60, W - 110.0, H - 150.0, 0, 1, lo - pad, hi + pad};
  detail::render_to_file(path, "chart", W, H, [&](cairo_t* cr) {
    heading(cr, t, W);
    axis_y(cr, f, t.axis);
    std::vector<std::string> labels;
    const double slot = f.w / std::max<double>(1, static_cast<double>(series.size()));
    for (std::size_t i = 0; i < series.size(); ++i) {
      const auto& s = series[i];
      labels.push_back(s.label);
      if (s.values.empty()) continue;
      const stats::Quartiles q = stats::quartiles(s.values);
      const double iqr = q.q3 - q.q1;
      double wlo = q.q3, whi = q.q1;
      for (double v : s.values) {
        if (v >= q.q1 - 1.5 * iqr) wlo = std::min(wlo, v);
        if (v <= q.q3 + 1.5 * iqr) whi = std::max(whi, v);
      }
      const double cx = f.left + slot * (static_cast<double>(i) + 0.5), bw = std::min(40.0, slot * 0.5);
      const Rgb c = colour_of(s.label);
      cairo_set_line_width(cr, 1.5);
      colour(cr, c);
      cairo_move_to(cr, cx, f.Y(wlo));
      cairo_line_to(cr, cx, f.Y(q.q1));
      cairo_move_to(cr, cx, f.Y(q.q3));
      cairo_line_to(cr, cx, f.Y(whi));
      cairo_move_to(cr, cx - bw / 4, f.Y(wlo));
      cairo_line_to(cr, cx + bw / 4, f.Y(wlo));
      cairo_move_to(cr, cx - bw / 4, f.Y(whi));
      cairo_line_to(cr, cx + bw / 4, f.Y(whi));
      cairo_stroke(cr);
      cairo_rectangle(cr, cx - bw / 2, f.Y(q.q3), bw, f.Y(q.q1) - f.Y(q.q3));
      colour(cr, c, 0.25);
      cairo_fill_preserve(cr);
      colour(cr, c);
      cairo_stroke(cr);
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, cx - bw / 2, f.Y(q.median));
      cairo_line_to(cr, cx + bw / 2, f.Y(q.median));
      cairo_stroke(cr);
      for (double v : s.values)
        if (v < wlo || v > whi) {
          cairo_new_path(cr);
          cairo_arc(cr, cx, f.Y(v), 2.5, 0, 2 * M_PI);
          cairo_set_line_width(cr, 1);
          cairo_stroke(cr);
        }
    }
    category_labels(cr, f, labels);
  });
}

void render_intervals(const std::vector<IntervalPoint>& points, const ChartText& t, const std::string& path) {
  const int W = 900, H = 480;
  PlotFrame f{80, 60, W - 110.0, H - 140.0, 0, 1, 0, 100};
  detail::render_to_file(path, "chart", W, H, [&](cairo_t* cr) {
    heading(cr, t, W);
    axis_y(cr, f, t.axis + " %");
    std::vector<std::string> labels;
    const double slot = f.w / std::max<double>(1, static_cast<double>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& p = points[i];
      labels.push_back(p.label);
      const double cx = f.left + slot * (static_cast<double>(i) + 0.5);
      const Rgb c = colour_of(p.label);
      colour(cr, c);
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, cx, f.Y(100 * p.lo));
      cairo_line_to(cr, cx, f.Y(100 * p.hi));
      cairo_move_to(cr, cx - 8, f.Y(100 * p.lo));
      cairo_line_to(cr, cx + 8, f.Y(100 * p.lo));
      cairo_move_to(cr, cx - 8, f.Y(100 * p.hi));
      cairo_line_to(cr, cx + 8, f.Y(100 * p.hi));
      cairo_stroke(cr);
      cairo_new_path(cr);
      cairo_arc(cr, cx, f.Y(100 * p.p), 5, 0, 2 * M_PI);
      cairo_fill(cr);
      text(cr, fmt::format("{:.0f}", 100 * p.p), cx + 10, f.Y(100 * p.p), 11, 0, 0.5, false, c);
    }
    category_labels(cr, f, labels);
  });
}

void render_curves(const std::vector<Curve>& top, const std::vector<Curve>& bottom, const ChartText& t,
                   const std::string& top_axis, const std::string& bottom_axis, const std::string& path) {
  const int W = 1000, H = 760;
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo;
  const auto yrange = [&](const std::vector<Curve>& cs, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& c : cs)
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        xlo = std::min(xlo, c.x[i]), xhi = std::max(xhi, c.x[i]);
        lo = std::min(lo, c.y[i]), hi = std::max(hi, c.y[i]);
      }
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-9) hi = lo + 1;
  };
  double tlo, thi, blo, bhi;
  yrange(top, tlo, thi);
  yrange(bottom, blo, bhi);
  if (!std::isfinite(xlo) || xlo <= 0) xlo = 1, xhi = 10;
  if (xhi <= xlo) xhi = xlo * 10;
  const double lx0 = std::log10(xlo) - 0.05, lx1 = std::log10(xhi) + 0.05;
  PlotFrame ft{80, 60, W - 260.0, 280, lx0, lx1, 0, 100};
  PlotFrame fb{80, 400, W - 260.0, 280, lx0, lx1, blo - 0.05 * (bhi - blo), bhi + 0.05 * (bhi - blo)};
  detail::render_to_file(path, "chart", W, H, [&](cairo_t* cr) {
    heading(cr, t, W);
    std::vector<double> xs;
    for (const auto& c : top) xs.insert(xs.end(), c.x.begin(), c.x.end());
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    for (const PlotFrame* f : {&ft, &fb}) {
      axis_y(cr, *f, f == &ft ? top_axis : bottom_axis);
      for (double x : xs) {
        colour(cr, kGrid);
        cairo_move_to(cr, f->X(std::log10(x)), f->top);
        cairo_line_to(cr, f->X(std::log10(x)), f->top + f->h);
        cairo_stroke(cr);
        text(cr, fmt::format("{:g}", x), f->X(std::log10(x)), f->top + f->h + 6, 11, 0.5, 0);
      }
    }
    text(cr, t.axis, fb.left + fb.w / 2, fb.top + fb.h + 26, 12, 0.5, 0);
    const auto draw = [&](const PlotFrame& f, const std::vector<Curve>& cs) {
      for (const auto& c : cs) {
        if (c.x.empty()) continue;
        colour(cr, colour_of(c.label));
        cairo_set_line_width(cr, c.label == "EP" ? 3.2 : 1.8);
        cairo_new_path(cr);
        for (std::size_t i = 0; i < c.x.size(); ++i) {
          const double X = f.X(std::log10(c.x[i])), Y = f.Y(c.y[i]);
          if (i == 0)
            cairo_move_to(cr, X, Y);
          else
            cairo_line_to(cr, X, Y);
        }
        cairo_stroke(cr);
        for (std::size_t i = 0; i < c.x.size(); ++i) {
          cairo_new_path(cr);
          cairo_arc(cr, f.X(std::log10(c.x[i])), f.Y(c.y[i]), 3, 0, 2 * M_PI);
          cairo_fill(cr);
        }
      }
    };
    draw(ft, top);
    draw(fb, bottom);
    // Legend on the right.
    double y = 80;
    for (const auto& c : top) {
      colour(cr, colour_of(c.label));
      cairo_set_line_width(cr, c.label == "EP" ? 3.2 : 1.8);
      cairo_move_to(cr, W - 160, y);
      cairo_line_to(cr, W - 130, y);
      cairo_stroke(cr);
      text(cr, c.label, W - 122, y, 12, 0, 0.5, c.label == "EP");
      y += 20;
    }
  });
}

}  // namespace evoprog::bench
