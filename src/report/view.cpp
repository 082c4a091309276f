#include "evoprog/report/view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "colours.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {

// The files compiled in by cmake/embed.cmake (src/CMakeLists.txt).
namespace detail {
extern const unsigned char kViewThreeJs[];
extern const std::size_t kViewThreeJs_size;
extern const unsigned char kViewOrbitJs[];
extern const std::size_t kViewOrbitJs_size;
extern const unsigned char kViewTemplate[];
extern const std::size_t kViewTemplate_size;
}  // namespace detail

namespace {

using json = nlohmann::json;
using detail::Rgb;

constexpr Rgb kSea = detail::hex(0x8fb8de);
constexpr Rgb kUnsafe = detail::hex(0xff1a1a);
constexpr Rgb kCrossing = detail::hex(0xffe600);

std::string css(Rgb c) {
  const auto to8 = [](double v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  return fmt::format("#{:02x}{:02x}{:02x}", to8(c.r), to8(c.g), to8(c.b));
}

// Numbers in the page: world units to a thousandth, so that the file stays small.
double r3(double v) { return std::isfinite(v) ? std::round(v * 1000.0) / 1000.0 : 0.0; }

std::string base64(const unsigned char* p, std::size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t a = p[i], b = i + 1 < n ? p[i + 1] : 0u, c = i + 2 < n ? p[i + 2] : 0u;
    const std::uint32_t v = (a << 16) | (b << 8) | c;
    out += kAlphabet[(v >> 18) & 63u];
    out += kAlphabet[(v >> 12) & 63u];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63u] : '=';
    out += i + 2 < n ? kAlphabet[v & 63u] : '=';
  }
  return out;
}

// Little-endian uint16 array as base64 (JS: new Uint16Array(bytes.buffer)).
std::string uint16_base64(const std::vector<std::uint16_t>& v) {
  std::vector<unsigned char> bytes(v.size() * 2);
  for (std::size_t i = 0; i < v.size(); ++i) {
    bytes[2 * i] = static_cast<unsigned char>(v[i] & 0xffu);
    bytes[2 * i + 1] = static_cast<unsigned char>(v[i] >> 8);
  }
  return base64(bytes.data(), bytes.size());
}

std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The grid indices of one axis: first, first + stride, ..., last (always kept).
std::vector<int> sample_axis(int first, int last, int stride) {
  std::vector<int> v;
  for (int i = first; i < last; i += stride) v.push_back(i);
  v.push_back(last);
  return v;
}

// Grid index range of the terrain inside [lo, hi] along one axis, rounded outwards.
std::pair<int, int> index_range(double lo, double hi, double origin, double spacing, int count) {
  int a = static_cast<int>(std::floor((lo - origin) / spacing));
  int b = static_cast<int>(std::ceil((hi - origin) / spacing));
  a = std::clamp(a, 0, count - 1);
  b = std::clamp(b, 0, count - 1);
  if (b - a < 1) return {0, count - 1};  // the bounds miss the grid: show all of it
  return {a, b};
}

struct MeshGrid {
  ViewMesh mesh;
  std::vector<int> cols, rows;  // sampled grid indices
};

MeshGrid mesh_grid(const Scenario& s, long max_triangles) {
  if (!s.terrain) throw InputError(fmt::format("view: scenario '{}' has no terrain", s.name));
  if (max_triangles < 2) throw InputError(fmt::format("view: max_triangles {} is below 2", max_triangles));
  const Terrain& t = *s.terrain;
  const auto [i0, i1] = index_range(s.bounds.x0, s.bounds.x1, t.x0(), t.spacing(), t.cols());
  const auto [j0, j1] = index_range(s.bounds.y0, s.bounds.y1, t.y0(), t.spacing(), t.rows());
  const long nx = i1 - i0, ny = j1 - j0;
  const auto tris = [&](long k) { return 2 * ((nx + k - 1) / k) * ((ny + k - 1) / k); };
  long k = std::max(1L, static_cast<long>(std::floor(
                            std::sqrt(2.0 * static_cast<double>(nx * ny) / static_cast<double>(max_triangles)))));
  while (k > 1 && tris(k - 1) <= max_triangles) --k;
  while (tris(k) > max_triangles) ++k;
  MeshGrid g;
  g.mesh.stride = static_cast<int>(k);
  g.cols = sample_axis(i0, i1, g.mesh.stride);
  g.rows = sample_axis(j0, j1, g.mesh.stride);
  g.mesh.columns = static_cast<int>(g.cols.size());
  g.mesh.rows = static_cast<int>(g.rows.size());
  g.mesh.triangles = 2L * (g.mesh.columns - 1) * (g.mesh.rows - 1);
  return g;
}

// Where the open segment p-q runs through the open rectangle's interior: the
// midpoint parameter of the inside part, or -1 (the test of the cost model's h1
// segments, docs/model.md).
double crossing_mid(double px, double py, double qx, double qy, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double d[2] = {qx - px, qy - py}, o[2] = {px, py}, lo[2] = {r.x0, r.y0}, hi[2] = {r.x1, r.y1};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (!(lo[k] < o[k] && o[k] < hi[k])) return -1;
    } else {
      double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 >= t1) return -1;
    }
  }
  return 0.5 * (t0 + t1);
}

struct Local {
  double cx, cy;
};

json path_json(const Scenario& s, const ViewPath& vp, std::size_t index, const Local& o,
               const std::vector<RadarMask>& masks, double& top) {
  const Terrain& t = *s.terrain;
  const Path3& w = vp.waypoints;
  const std::size_t m = w.size();
  json p;
  p["label"] = vp.label.empty() ? fmt::format("path {}", index + 1) : vp.label;
  p["colour"] = css(detail::kPalette[index % detail::kPalette.size()]);
  std::vector<double> xs, ys, zs, ground, clearance, required;
  std::vector<std::string> threat(m);
  // 3-D length of the segment from waypoint k to k + 1.
  const auto segment = [&w](std::size_t k) {
    const double dx = w.x[k + 1] - w.x[k], dy = w.y[k + 1] - w.y[k], dz = w.z[k + 1] - w.z[k];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  double length = 0;
  for (std::size_t k = 0; k + 1 < m; ++k) length += segment(k);
  // The required clearance is the cost model's funnel (docs/model.md, "Take-off
  // and landing") for this path's own start and goal.
  double to_len = 0, ld_len = 0;
  if (m >= 2) {
    auto sp = std::make_shared<const Scenario>(s);
    auto mission = std::make_shared<const Mission>(sp, Vec2{w.x[0], w.y[0]}, Vec2{w.x[m - 1], w.y[m - 1]});
    const PaperCost cost(mission);
    to_len = cost.takeoff_length(length);
    ld_len = cost.landing_length(length);
  }
  const double H = s.safe_height, tiny = 1e-12 * std::max(1.0, s.extent());
  json marks = json::array();
  int unsafe = 0, inside = 0, crossings = 0, seen = 0, in_missile = 0;
  double along = 0, min_clear = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    const double g = t.height(w.x[k], w.y[k]);
    const double c = w.z[k] - g;
    const double req = std::max(
        0.0, std::min(H, std::min(along * H / std::max(to_len, tiny), (length - along) * H / std::max(ld_len, tiny))));
    xs.push_back(r3(w.x[k] - o.cx));
    ys.push_back(r3(w.y[k] - o.cy));
    zs.push_back(r3(w.z[k]));
    ground.push_back(r3(g));
    clearance.push_back(r3(c));
    required.push_back(r3(req));
    top = std::max(top, w.z[k]);
    min_clear = std::min(min_clear, c);
    if (c < req - 1e-9 * std::max(1.0, H)) {
      ++unsafe;
      marks.push_back(
          {{"kind", "unsafe"}, {"i", k}, {"x", xs.back()}, {"y", ys.back()}, {"z", zs.back()}, {"g", r3(g)}});
    }
    std::string th;
    const auto add = [&](const std::string& what) { th += (th.empty() ? "" : ", ") + what; };
    for (std::size_t r = 0; r < s.radars.size(); ++r) {
      const Site& site = s.radars[r];
      const double az = t.height(site.center.x, site.center.y) + H;  // the antenna on its mast
      const double dx = w.x[k] - site.center.x, dy = w.y[k] - site.center.y, dz = w.z[k] - az;
      if (dx * dx + dy * dy + dz * dz > site.radius * site.radius) continue;
      const bool visible = w.z[k] >= masks[r].min_visible(w.x[k], w.y[k]);
      if (visible && k > 0) ++seen;
      add(fmt::format("radar {} ({})", r + 1, visible ? "in sight" : "hidden by the terrain"));
    }
    bool missile = false;
    for (std::size_t r = 0; r < s.missiles.size(); ++r) {
      const Site& site = s.missiles[r];
      const double dx = w.x[k] - site.center.x, dy = w.y[k] - site.center.y,
                   dz = w.z[k] - t.height(site.center.x, site.center.y);
      if (dx * dx + dy * dy + dz * dz > site.radius * site.radius) continue;
      missile = true;
      add(fmt::format("missile site {}", r + 1));
    }
    if (missile && k > 0) ++in_missile;
    bool in_zone = false;
    for (std::size_t r = 0; r < s.no_fly_zones.size(); ++r) {
      const Rect& z = s.no_fly_zones[r];
      if (z.contains_open(w.x[k], w.y[k])) in_zone = true, add(fmt::format("no-fly zone {}", r + 1));
      if (k == 0) continue;
      const double tm = crossing_mid(w.x[k - 1], w.y[k - 1], w.x[k], w.y[k], z);
      if (tm < 0) continue;
      ++crossings;
      const double mx = w.x[k - 1] + tm * (w.x[k] - w.x[k - 1]), my = w.y[k - 1] + tm * (w.y[k] - w.y[k - 1]);
      const double mz = w.z[k - 1] + tm * (w.z[k] - w.z[k - 1]);
      marks.push_back({{"kind", "nofly"},
                       {"i", k},
                       {"x", r3(mx - o.cx)},
                       {"y", r3(my - o.cy)},
                       {"z", r3(mz)},
                       {"g", r3(t.height(mx, my))},
                       {"zone", r + 1}});
    }
    if (in_zone) ++inside;
    threat[k] = std::move(th);
    if (k + 1 < m) along += segment(k);
  }
  p["x"] = xs;
  p["y"] = ys;
  p["z"] = zs;
  p["ground"] = ground;
  p["clearance"] = clearance;
  p["required"] = required;
  p["threat"] = threat;
  p["marks"] = marks;
  json sum;
  sum["length"] = r3(length);
  sum["waypoints"] = m;
  sum["unsafe"] = unsafe;
  sum["nofly_waypoints"] = inside;
  sum["nofly_segments"] = crossings;
  sum["radar_seen"] = seen;
  sum["missile"] = in_missile;
  sum["min_clearance"] = r3(std::isfinite(min_clear) ? min_clear : 0.0);
  if (vp.eval) {
    sum["fitness"] = vp.eval->fitness;
    sum["success"] = vp.eval->success;
    sum["f"] = vp.eval->f.as_array();
    sum["g"] = vp.eval->g.as_array();
  }
  p["summary"] = sum;
  return p;
}

json scenario_json(const Scenario& s, const std::vector<ViewPath>& paths, const ViewOptions& opt, ViewMesh& mesh_out) {
  const Terrain& t = *s.terrain;
  const MeshGrid grid = mesh_grid(s, opt.max_triangles);
  mesh_out = grid.mesh;
  const Local o{0.5 * (s.bounds.x0 + s.bounds.x1), 0.5 * (s.bounds.y0 + s.bounds.y1)};
  json d;
  d["name"] = s.name;
  d["title"] = opt.title.empty() ? s.name : opt.title;
  d["origin"] = {o.cx, o.cy};
  d["bounds"] = {r3(s.bounds.x0 - o.cx), r3(s.bounds.x1 - o.cx), r3(s.bounds.y0 - o.cy), r3(s.bounds.y1 - o.cy)};
  d["extent"] = s.extent();
  d["safe_height"] = s.safe_height;

  // Terrain: the sampled grid. On a DEM (terrain from a file) heights <= 0 are
  // sea (its no-data cells are its lowest height, scenario/dem.hpp), drawn flat
  // at 0 in the sea colour; generated terrain has no sea.
  const bool dem = s.terrain_source.kind == TerrainSource::Kind::File;
  std::vector<double> xs, ys, hs;
  for (int i : grid.cols) xs.push_back(r3(t.x0() + i * t.spacing() - o.cx));
  for (int j : grid.rows) ys.push_back(r3(t.y0() + j * t.spacing() - o.cy));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  bool sea = false;
  hs.reserve(grid.cols.size() * grid.rows.size());
  for (int j : grid.rows)
    for (int i : grid.cols) {
      const double h = t.at(i, j);
      hs.push_back(h);
      lo = std::min(lo, h), hi = std::max(hi, h);
      sea = sea || (dem && h <= 0);
    }
  // The maps' ramp spans the terrain's lowest to highest height; with sea the
  // land's ramp starts at 0.
  const double ramp_lo = sea ? 0.0 : t.min_height(), ramp_hi = std::max(t.max_height(), ramp_lo + 1e-9);
  json terr;
  terr["stride"] = grid.mesh.stride;
  terr["full"] = {t.cols(), t.rows()};
  terr["spacing"] = t.spacing();
  terr["triangles"] = grid.mesh.triangles;
  terr["xs"] = xs;
  terr["ys"] = ys;
  // The mesh's heights as 16-bit steps (the page draws them; every number of
  // a path comes from the full Terrain above): height = q_lo + q * q_step.
  // With sea, q = 0 is the sea and nothing else; land starts at step 1.
  {
    const double qlo = sea ? 0.0 : lo, span = std::max(hi - qlo, 1e-12);
    const double step = span / 65535.0;
    std::vector<std::uint16_t> q(hs.size());
    for (std::size_t k = 0; k < hs.size(); ++k) {
      const double h = hs[k];
      if (sea && h <= 0) {
        q[k] = 0;
        continue;
      }
      const long v = std::lround((h - qlo) / step);
      q[k] = static_cast<std::uint16_t>(std::clamp(v, sea ? 1L : 0L, 65535L));
    }
    terr["heights_u16"] = uint16_base64(q);
    terr["q_lo"] = qlo;
    terr["q_step"] = step;
  }
  terr["min"] = sea ? std::max(0.0, lo) : lo;
  terr["max"] = hi;
  terr["sea"] = sea;
  terr["ramp_lo"] = ramp_lo;
  terr["ramp_hi"] = ramp_hi;
  d["terrain"] = terr;

  json ramp = json::array();
  for (const auto& st : detail::kRamp) ramp.push_back({st.t, css(st.c)});
  d["colours"] = {{"ramp", ramp},
                  {"sea", css(kSea)},
                  {"radar", css(detail::kRadar)},
                  {"missile", css(detail::kMissile)},
                  {"nofly", css(detail::kNoFly)},
                  {"start", css(detail::kStart)},
                  {"goal", css(detail::kGoal)},
                  {"unsafe", css(kUnsafe)},
                  {"crossing", css(kCrossing)}};

  // Threats as the cost model sees them (docs/model.md): a radar's range is a
  // sphere about its antenna, H_safe above the ground at the site; a missile
  // site's range is a sphere about the site on the ground.
  double top = hi;
  std::vector<RadarMask> masks;
  json radars = json::array(), missiles = json::array(), zones = json::array();
  for (const Site& r : s.radars) {
    const double g = t.height(r.center.x, r.center.y);
    masks.emplace_back(t, r.center, r.radius, g + s.safe_height);
    radars.push_back({{"x", r3(r.center.x - o.cx)},
                      {"y", r3(r.center.y - o.cy)},
                      {"z", r3(g + s.safe_height)},
                      {"g", r3(g)},
                      {"r", r.radius}});
    top = std::max(top, g + s.safe_height + r.radius);
  }
  for (const Site& r : s.missiles) {
    const double g = t.height(r.center.x, r.center.y);
    missiles.push_back({{"x", r3(r.center.x - o.cx)}, {"y", r3(r.center.y - o.cy)}, {"z", r3(g)}, {"r", r.radius}});
    top = std::max(top, g + r.radius);
  }
  json ps = json::array();
  for (std::size_t i = 0; i < paths.size(); ++i) ps.push_back(path_json(s, paths[i], i, o, masks, top));
  for (const Rect& z : s.no_fly_zones)
    zones.push_back({r3(z.x0 - o.cx), r3(z.x1 - o.cx), r3(z.y0 - o.cy), r3(z.y1 - o.cy)});
  d["radars"] = radars;
  d["missiles"] = missiles;
  d["nofly"] = zones;
  d["paths"] = ps;
  const Vec3 a = s.start3(), b = s.goal3();
  d["start"] = {r3(a.x - o.cx), r3(a.y - o.cy), r3(a.z)};
  d["goal"] = {r3(b.x - o.cx), r3(b.y - o.cy), r3(b.z)};
  // The sky of the no-fly boxes: above everything else in the view.
  const double floor = sea ? 0.0 : lo;
  d["sky"] = r3(top + 0.1 * std::max(top - floor, 0.05 * s.extent()));
  d["floor"] = r3(floor);

  // Vertical exaggeration: relief of a fifth of the extent reads well; a real
  // DEM is flat at map scale (its relief a few percent of its width).
  double ex = opt.exaggeration;
  if (!(ex > 0)) {
    const double relief = std::max(hi - floor, 1e-9);
    ex = std::clamp(0.2 * s.extent() / relief, 1.0, 20.0);
    ex = std::round(ex * 2.0) / 2.0;
  }
  d["exaggeration"] = ex;
  return d;
}

void replace_once(std::string& s, std::string_view key, std::string_view value) {
  const auto pos = s.find(key);
  if (pos == std::string::npos) throw Error(fmt::format("view template: the slot {} is missing", key));
  s.replace(pos, key.size(), value);
}

}  // namespace

ViewMesh view_mesh(const Scenario& s, long max_triangles) { return mesh_grid(s, max_triangles).mesh; }

std::string render_view(const Scenario& s, const std::vector<ViewPath>& paths, const ViewOptions& opt) {
  ViewMesh mesh;
  const json d = scenario_json(s, paths, opt, mesh);
  // Every "/" as "\/" and "<" as "\u003c" (the same characters in a JSON
  // string; JSON has neither outside strings): the data can neither hold a tag
  // nor end its script element nor hold a URL ("//"), whatever the labels say.
  const std::string raw = d.dump();
  std::string data;
  data.reserve(raw.size() + raw.size() / 32);
  for (char c : raw) {
    if (c == '<') {
      data += "\\u003c";
      continue;
    }
    if (c == '/') data += '\\';
    data += c;
  }
  std::string page(reinterpret_cast<const char*>(detail::kViewTemplate), detail::kViewTemplate_size);
  // The template has @TITLE@, then /*@THREE@*/, then /*@DATA@*/; replaced in
  // this order each first match is the template's own.
  const std::string three =
      std::string(reinterpret_cast<const char*>(detail::kViewThreeJs), detail::kViewThreeJs_size) + "\n" +
      std::string(reinterpret_cast<const char*>(detail::kViewOrbitJs), detail::kViewOrbitJs_size);
  replace_once(page, "/*@THREE@*/", three);
  replace_once(page, "/*@DATA@*/", "const DATA = " + data + ";");
  replace_once(page, "@TITLE@", html_escape(opt.title.empty() ? s.name : opt.title));
  return page;
}

void write_view(const Scenario& s, const std::vector<ViewPath>& paths, const ViewOptions& opt,
                const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".html") throw InputError(fmt::format("{}: unknown view format '{}' (use .html)", path, ext));
  write_file_atomic(path, render_view(s, paths, opt));
}

}  // namespace evoprog
