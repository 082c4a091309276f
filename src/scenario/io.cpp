// Scenario format 1: reading, validation and writing
// (../shared/spec/scenario-format.md).
#include "evoprog/scenario/io.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "evoprog/core/error.hpp"
#include "evoprog/scenario/dem.hpp"
#include "evoprog/scenario/perlin.hpp"

namespace evoprog {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// Validation context: names the file and builds field paths for messages.
struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", file, field, what));
  }
};

std::string show(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

const json& member(const Ctx& c, const json& obj, const std::string& path, const char* key) {
  auto it = obj.find(key);
  if (it == obj.end()) c.fail(path.empty() ? key : path + "." + key, "missing (required)");
  return *it;
}

double number(const Ctx& c, const json& v, const std::string& field) {
  if (!v.is_number()) c.fail(field, fmt::format("expected a number, got {}", show(v)));
  const double d = v.get<double>();
  if (!std::isfinite(d)) c.fail(field, fmt::format("{} is not a finite number", show(v)));
  return d;
}

double positive(const Ctx& c, const json& v, const std::string& field) {
  const double d = number(c, v, field);
  if (!(d > 0)) c.fail(field, fmt::format("{} must be positive", show(v)));
  return d;
}

int integer(const Ctx& c, const json& v, const std::string& field, long lo, long hi) {
  if (!v.is_number_integer() && !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()))
    c.fail(field, fmt::format("expected an integer, got {}", show(v)));
  // Compared as a double first: a huge value must not be converted to long.
  const double d = v.get<double>();
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)
                             : (d < static_cast<double>(lo) || d > static_cast<double>(hi)))
    c.fail(field, fmt::format("{} is outside [{}, {}]", show(v), lo, hi));
  const long x = v.is_number_integer() ? v.get<long>() : static_cast<long>(d);
  if (x < lo || x > hi) c.fail(field, fmt::format("{} is outside [{}, {}]", x, lo, hi));
  return static_cast<int>(x);
}

/// [min, max] with min < max.
std::pair<double, double> interval(const Ctx& c, const json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 2) c.fail(field, fmt::format("expected [min, max], got {}", show(v)));
  const double a = number(c, v[0], field + "[0]"), b = number(c, v[1], field + "[1]");
  if (!(a < b)) c.fail(field, fmt::format("min {} is not below max {}", show(v[0]), show(v[1])));
  return {a, b};
}

std::vector<double> point(const Ctx& c, const json& v, const std::string& field, bool allow_z) {
  if (!v.is_array() || v.size() < 2 || v.size() > (allow_z ? 3u : 2u))
    c.fail(field, fmt::format("expected [x, y]{}, got {}", allow_z ? " or [x, y, z]" : "", show(v)));
  std::vector<double> p;
  for (std::size_t i = 0; i < v.size(); ++i) p.push_back(number(c, v[i], fmt::format("{}[{}]", field, i)));
  return p;
}

Rect rect(const Ctx& c, const json& v, const std::string& field) {
  if (!v.is_object()) c.fail(field, fmt::format("expected {{\"x\": [min, max], \"y\": [min, max]}}, got {}", show(v)));
  auto [x0, x1] = interval(c, member(c, v, field, "x"), field + ".x");
  auto [y0, y1] = interval(c, member(c, v, field, "y"), field + ".y");
  return {x0, x1, y0, y1};
}

std::vector<Site> sites(const Ctx& c, const json& j, const char* key, const std::string& prefix = "") {
  std::vector<Site> out;
  auto it = j.find(key);
  if (it == j.end()) return out;
  if (!it->is_array()) c.fail(prefix + key, fmt::format("expected a list, got {}", show(*it)));
  if (it->size() > kMaxSites)
    c.fail(prefix + key, fmt::format("{} entries, at most {} are read", it->size(), kMaxSites));
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string f = fmt::format("{}{}[{}]", prefix, key, i);
    const json& s = (*it)[i];
    if (!s.is_object()) c.fail(f, fmt::format("expected {{\"center\": [x, y], \"radius\": r}}, got {}", show(s)));
    auto p = point(c, member(c, s, f, "center"), f + ".center", false);
    const double r = positive(c, member(c, s, f, "radius"), f + ".radius");
    out.push_back({{p[0], p[1]}, r});
  }
  return out;
}

void read_terrain(const Ctx& c, const json& t, const std::string& base_dir, Scenario& s) {
  if (!t.is_object()) c.fail("terrain", fmt::format("expected an object, got {}", show(t)));
  const json& kind = member(c, t, "terrain", "kind");
  if (!kind.is_string()) c.fail("terrain.kind", fmt::format("expected a string, got {}", show(kind)));
  const std::string k = kind.get<std::string>();
  TerrainSource& src = s.terrain_source;
  if (k == "perlin") {
    src.kind = TerrainSource::Kind::Perlin;
    const json& seed = member(c, t, "terrain", "seed");
    if (!seed.is_number_integer() || (seed.is_number_integer() && !seed.is_number_unsigned() && seed.get<long>() < 0))
      c.fail("terrain.seed", fmt::format("expected a non-negative integer, got {}", show(seed)));
    src.seed = seed.get<std::uint64_t>();
    const json& layers = member(c, t, "terrain", "layers");
    if (!layers.is_array() || layers.empty())
      c.fail("terrain.layers", fmt::format("expected a non-empty list of {{period, amplitude}}, got {}", show(layers)));
    if (layers.size() > kMaxPerlinLayers)
      c.fail("terrain.layers", fmt::format("{} layers, at most {} are read", layers.size(), kMaxPerlinLayers));
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const std::string f = fmt::format("terrain.layers[{}]", i);
      if (!layers[i].is_object())
        c.fail(f, fmt::format("expected {{\"period\": P, \"amplitude\": A}}, got {}", show(layers[i])));
      TerrainSource::Layer L;
      L.period = positive(c, member(c, layers[i], f, "period"), f + ".period");
      L.amplitude = number(c, member(c, layers[i], f, "amplitude"), f + ".amplitude");
      src.layers.push_back(L);
    }
    if (auto sh = t.find("shape"); sh != t.end()) {
      if (!sh->is_object())
        c.fail("terrain.shape", fmt::format("expected {{\"root\": r, \"power\": p}}, got {}", show(*sh)));
      src.shape_root = positive(c, member(c, *sh, "terrain.shape", "root"), "terrain.shape.root");
      src.shape_power = positive(c, member(c, *sh, "terrain.shape", "power"), "terrain.shape.power");
    }
    s.terrain = std::make_shared<Terrain>(make_perlin_terrain(src, s.bounds));
  } else if (k == "grid") {
    src.kind = TerrainSource::Kind::Grid;
    auto o = point(c, member(c, t, "terrain", "origin"), "terrain.origin", false);
    const double sp = positive(c, member(c, t, "terrain", "spacing"), "terrain.spacing");
    const int cols = integer(c, member(c, t, "terrain", "cols"), "terrain.cols", 2, 100000);
    const int rows = integer(c, member(c, t, "terrain", "rows"), "terrain.rows", 2, 100000);
    const json& h = member(c, t, "terrain", "heights");
    if (!h.is_array()) c.fail("terrain.heights", fmt::format("expected a list of numbers, got {}", show(h)));
    const std::size_t need = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
    if (need > kMaxGridCells)
      c.fail("terrain",
             fmt::format("rows x cols = {} x {} = {} cells, at most {} are read", rows, cols, need, kMaxGridCells));
    if (h.size() != need)
      c.fail("terrain.heights",
             fmt::format("holds {} numbers, rows x cols = {} x {} needs {}", h.size(), rows, cols, need));
    std::vector<double> hv(need);
    for (std::size_t i = 0; i < need; ++i) hv[i] = number(c, h[i], fmt::format("terrain.heights[{}]", i));
    const double gx1 = o[0] + (cols - 1) * sp, gy1 = o[1] + (rows - 1) * sp;
    const double tol = 1e-9 * std::max(1.0, s.extent());
    if (o[0] > s.bounds.x0 + tol || o[1] > s.bounds.y0 + tol || gx1 < s.bounds.x1 - tol || gy1 < s.bounds.y1 - tol)
      c.fail("terrain", fmt::format("the grid [{}, {}] x [{}, {}] does not cover bounds [{}, {}] x [{}, {}]", o[0], gx1,
                                    o[1], gy1, s.bounds.x0, s.bounds.x1, s.bounds.y0, s.bounds.y1));
    s.terrain = std::make_shared<Terrain>(o[0], o[1], sp, cols, rows, std::move(hv));
  } else if (k == "file") {
    src.kind = TerrainSource::Kind::File;
    const json& p = member(c, t, "terrain", "path");
    if (!p.is_string() || p.get<std::string>().empty())
      c.fail("terrain.path", fmt::format("expected a file path, got {}", show(p)));
    src.path = p.get<std::string>();
    fs::path fp(src.path);
    if (fp.is_relative() && !base_dir.empty()) fp = fs::path(base_dir) / fp;
    src.resolved_path = fp.lexically_normal().string();
    if (auto co = t.find("coordinates"); co != t.end()) {
      if (!co->is_string() || (*co != "map" && *co != "pixel"))
        c.fail("terrain.coordinates", fmt::format("expected \"map\" or \"pixel\", got {}", show(*co)));
      src.pixel = *co == "pixel";
    }
    Terrain dem = load_dem(src.resolved_path, c.file + ": terrain.path", src.pixel);
    const double tol = 1e-6 * std::max(1.0, s.extent());
    if (dem.x0() > s.bounds.x0 + tol || dem.y0() > s.bounds.y0 + tol || dem.x_max() < s.bounds.x1 - tol ||
        dem.y_max() < s.bounds.y1 - tol)
      c.fail("terrain.path",
             fmt::format("the elevation model '{}' covers [{}, {}] x [{}, {}], not bounds [{}, {}] x [{}, {}]",
                         src.path, dem.x0(), dem.x_max(), dem.y0(), dem.y_max(), s.bounds.x0, s.bounds.x1, s.bounds.y0,
                         s.bounds.y1));
    s.terrain = std::make_shared<Terrain>(std::move(dem));
  } else {
    c.fail("terrain.kind", fmt::format("unknown kind {} (known: perlin, grid, file)", show(kind)));
  }
}

/// The optional "cost_model" object: {"kind": "paper"} or {"kind": "spso", ...} (docs/formats.md).
void read_cost_model(const Ctx& c, const json& m, Scenario& s) {
  if (!m.is_object()) c.fail("cost_model", fmt::format("expected an object, got {}", show(m)));
  const json& kind = member(c, m, "cost_model", "kind");
  if (kind == "paper") {
    for (auto it = m.begin(); it != m.end(); ++it)
      if (it.key() != "kind") c.fail("cost_model." + it.key(), "unknown field for kind \"paper\"");
    return;
  }
  if (kind != "spso") c.fail("cost_model.kind", fmt::format("unknown kind {} (known: paper, spso)", show(kind)));
  SpsoSettings sp;
  static const char* const known[] = {"kind",    "threats",    "height",          "reference_height", "waypoints",
                                      "weights", "drone_size", "danger_distance", "angle_limit"};
  for (auto it = m.begin(); it != m.end(); ++it)
    if (std::find(std::begin(known), std::end(known), it.key()) == std::end(known))
      c.fail("cost_model." + it.key(),
             "unknown field (known: kind, threats, height, reference_height, waypoints, "
             "weights, drone_size, danger_distance, angle_limit)");
  member(c, m, "cost_model", "threats");
  sp.threats = sites(c, m, "threats", "cost_model.");
  if (auto it = m.find("height"); it != m.end()) {
    auto [lo, hi] = interval(c, *it, "cost_model.height");
    if (lo < 0) c.fail("cost_model.height[0]", fmt::format("{} is below the ground", lo));
    sp.h_min = lo, sp.h_max = hi;
  }
  sp.h_ref = 0.5 * (sp.h_min + sp.h_max);
  if (auto it = m.find("reference_height"); it != m.end()) {
    sp.h_ref = number(c, *it, "cost_model.reference_height");
    if (sp.h_ref < sp.h_min || sp.h_ref > sp.h_max)
      c.fail("cost_model.reference_height", fmt::format("{} is outside height [{}, {}]", sp.h_ref, sp.h_min, sp.h_max));
  }
  if (auto it = m.find("waypoints"); it != m.end()) sp.waypoints = integer(c, *it, "cost_model.waypoints", 1, 1000);
  if (auto it = m.find("weights"); it != m.end()) {
    if (!it->is_array() || it->size() != 4)
      c.fail("cost_model.weights", fmt::format("expected 4 numbers (J1..J4), got {}", show(*it)));
    for (std::size_t i = 0; i < 4; ++i) {
      sp.weights[i] = number(c, (*it)[i], fmt::format("cost_model.weights[{}]", i));
      if (sp.weights[i] < 0)
        c.fail(fmt::format("cost_model.weights[{}]", i), fmt::format("{} is negative", sp.weights[i]));
    }
  }
  if (auto it = m.find("drone_size"); it != m.end()) {
    sp.drone_size = number(c, *it, "cost_model.drone_size");
    if (sp.drone_size < 0) c.fail("cost_model.drone_size", fmt::format("{} is negative", sp.drone_size));
  }
  if (auto it = m.find("danger_distance"); it != m.end()) sp.danger = positive(c, *it, "cost_model.danger_distance");
  if (auto it = m.find("angle_limit"); it != m.end()) {
    sp.angle_limit_deg = number(c, *it, "cost_model.angle_limit");
    if (sp.angle_limit_deg < 0 || sp.angle_limit_deg > 180)
      c.fail("cost_model.angle_limit", fmt::format("{} is outside [0, 180] degrees", sp.angle_limit_deg));
  }
  s.spso = std::move(sp);
}

}  // namespace

Scenario scenario_from_json(const json& j, const std::string& origin, const std::string& base_dir) {
  const Ctx c{origin};
  if (!j.is_object()) c.fail("(top)", fmt::format("expected a JSON object, got {}", show(j)));
  Scenario s;
  s.source_file = origin;
  const json& fmtv = member(c, j, "", "format");
  if (!fmtv.is_number_integer() || fmtv.get<long>() != 1)
    c.fail("format", fmt::format("{} is not a supported format (this version reads format 1)", show(fmtv)));
  if (auto it = j.find("name"); it != j.end()) {
    if (!it->is_string()) c.fail("name", fmt::format("expected a string, got {}", show(*it)));
    s.name = it->get<std::string>();
  } else {
    s.name = fs::path(origin).stem().string();
  }
  s.bounds = rect(c, member(c, j, "", "bounds"), "bounds");
  if (!std::isfinite(s.bounds.x1 - s.bounds.x0) || !std::isfinite(s.bounds.y1 - s.bounds.y0))
    c.fail("bounds", "the width or height is too large for a double");
  if (auto it = j.find("uav"); it != j.end()) {
    if (!it->is_object()) c.fail("uav", fmt::format("expected an object, got {}", show(*it)));
    if (auto sh = it->find("safe_height"); sh != it->end()) {
      s.safe_height = number(c, *sh, "uav.safe_height");
      if (s.safe_height < 0) c.fail("uav.safe_height", fmt::format("{} must not be negative", show(*sh)));
    }
  }
  if (auto it = j.find("range_margin"); it != j.end()) {
    const double m = number(c, *it, "range_margin");
    if (!(m > 0)) c.fail("range_margin", fmt::format("{} must be positive (map units)", show(*it)));
    s.range_margin = m;
  }
  if (auto it = j.find("no_fly_rule"); it != j.end()) {
    const std::string rule = it->is_string() ? it->get<std::string>() : "";
    if (rule == "segments")
      s.no_fly_rule = NoFlyRule::Segments;
    else if (rule != "waypoints")
      c.fail("no_fly_rule", fmt::format("unknown rule {} (known: waypoints, segments)", show(*it)));
  }
  if (auto it = j.find("weights"); it != j.end()) {
    if (!it->is_array() || it->size() != 5)
      c.fail("weights", fmt::format("expected 5 numbers w1..w5, got {}", show(*it)));
    double sum = 0;
    for (std::size_t i = 0; i < 5; ++i) {
      s.weights[i] = number(c, (*it)[i], fmt::format("weights[{}]", i));
      if (s.weights[i] < 0) c.fail(fmt::format("weights[{}]", i), fmt::format("{} is negative", s.weights[i]));
      sum += s.weights[i];
    }
    if (std::abs(sum - 1.0) > 1e-6) c.fail("weights", fmt::format("{} sums to {}, not 1", show(*it), sum));
  }
  s.radars = sites(c, j, "radars");
  s.missiles = sites(c, j, "missiles");
  if (auto it = j.find("no_fly_zones"); it != j.end()) {
    if (!it->is_array()) c.fail("no_fly_zones", fmt::format("expected a list, got {}", show(*it)));
    if (it->size() > kMaxSites)
      c.fail("no_fly_zones", fmt::format("{} entries, at most {} are read", it->size(), kMaxSites));
    for (std::size_t i = 0; i < it->size(); ++i)
      s.no_fly_zones.push_back(rect(c, (*it)[i], fmt::format("no_fly_zones[{}]", i)));
  }
  auto endpoint = [&](const char* key, Vec2& xy, std::optional<double>& z) {
    auto p = point(c, member(c, j, "", key), key, true);
    xy = {p[0], p[1]};
    if (p.size() == 3) z = p[2];
    if (!s.bounds.contains(xy.x, xy.y))
      c.fail(key, fmt::format("({}, {}) is outside bounds [{}, {}] x [{}, {}]", xy.x, xy.y, s.bounds.x0, s.bounds.x1,
                              s.bounds.y0, s.bounds.y1));
    for (std::size_t i = 0; i < s.no_fly_zones.size(); ++i)
      if (s.no_fly_zones[i].contains_open(xy.x, xy.y))
        c.fail(key, fmt::format("({}, {}) is inside no_fly_zones[{}]", xy.x, xy.y, i));
  };
  endpoint("start", s.start, s.start_z);
  endpoint("goal", s.goal, s.goal_z);
  if (std::hypot(s.goal.x - s.start.x, s.goal.y - s.start.y) <= 1e-9 * std::max(1.0, s.extent()))
    c.fail("goal", fmt::format("({}, {}) equals the start", s.goal.x, s.goal.y));
  std::string base = base_dir;
  read_terrain(c, member(c, j, "", "terrain"), base, s);
  if (auto it = j.find("cost_model"); it != j.end()) read_cost_model(c, *it, s);
  if (s.spso && s.no_fly_rule != NoFlyRule::Waypoints)
    c.fail("no_fly_rule", "applies to the paper's cost model; the SPSO cost model's no-fly term is its own");
  if (s.start_z && *s.start_z < s.terrain->height(s.start.x, s.start.y) - 1e-9)
    c.fail("start[2]",
           fmt::format("height {} is below the ground ({})", *s.start_z, s.terrain->height(s.start.x, s.start.y)));
  if (s.goal_z && *s.goal_z < s.terrain->height(s.goal.x, s.goal.y) - 1e-9)
    c.fail("goal[2]",
           fmt::format("height {} is below the ground ({})", *s.goal_z, s.terrain->height(s.goal.x, s.goal.y)));
  return s;
}

namespace {

/// A SAX handler that builds the DOM like nlohmann's own, bounds the nesting
/// depth and keeps the field path of the value being read, so that an error
/// (a number too large for a double, a bad token) names the field.
class BoundedSax : public nlohmann::json_sax<json> {
 public:
  explicit BoundedSax(json& root) : dom_(root, false) {}
  bool null() override { return scalar(dom_.null()); }
  bool boolean(bool v) override { return scalar(dom_.boolean(v)); }
  bool number_integer(number_integer_t v) override { return scalar(dom_.number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) override { return scalar(dom_.number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) override { return scalar(dom_.number_float(v, s)); }
  bool string(string_t& v) override { return scalar(dom_.string(v)); }
  bool binary(binary_t& v) override { return scalar(dom_.binary(v)); }
  bool start_object(std::size_t n) override { return open(false) && dom_.start_object(n); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() override { return close() && dom_.end_object(); }
  bool start_array(std::size_t n) override { return open(true) && dom_.start_array(n); }
  bool end_array() override { return close() && dom_.end_array(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) override {
    const std::string f = field();
    if (e.id == 406)  // out_of_range.406: a number too large for a double
      error_ = fmt::format("{}: {} is too large for a double (at byte {})", f, shorten(token), position);
    else
      error_ = fmt::format("not valid JSON: {}{}", e.what(), f == "(top)" ? "" : " (in " + f + ")");
    return false;
  }
  const std::string& error() const { return error_; }

 private:
  struct Frame {
    bool array;
    std::size_t index = 0;
    std::string key;
  };
  static std::string shorten(const std::string& t) { return t.size() > 40 ? t.substr(0, 37) + "..." : t; }
  std::string field() const {
    std::string f;
    for (const Frame& fr : frames_) f += fr.array ? fmt::format("[{}]", fr.index) : (f.empty() ? "" : ".") + fr.key;
    return f.empty() ? "(top)" : f;
  }
  bool scalar(bool ok) {
    advance();
    return ok;
  }
  void advance() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  bool open(bool array) {
    if (frames_.size() >= kMaxJsonDepth) {
      error_ = fmt::format("nested deeper than {} levels of arrays and objects", kMaxJsonDepth);
      return false;
    }
    frames_.push_back({array, 0, {}});
    return true;
  }
  bool close() {
    if (!frames_.empty()) frames_.pop_back();
    advance();
    return true;
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
  std::string error_;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& origin) {
  json j;
  BoundedSax sax(j);
  bool ok = false;
  try {
    ok = json::sax_parse(text, &sax);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", origin, e.what()));
  }
  if (!ok)
    throw InputError(fmt::format("{}: {}", origin, sax.error().empty() ? std::string("not valid JSON") : sax.error()));
  return j;
}

json read_json_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(fmt::format("{}: cannot open the {}: is a folder", path, what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the {}: {}", path, what, std::strerror(errno)));
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxJsonBytes)
      throw InputError(
          fmt::format("{}: the {} is larger than {} MiB (the limit of a JSON file)", path, what, kMaxJsonBytes >> 20));
  }
  if (in.bad()) throw InputError(fmt::format("{}: cannot read the {}: {}", path, what, std::strerror(errno)));
  return parse_json_text(text, path);
}

Scenario load_scenario(const std::string& path) {
  const json j = read_json_file(path, "scenario file");
  return scenario_from_json(j, path, fs::path(path).parent_path().string());
}

json scenario_to_json(const Scenario& s) {
  json j;
  j["format"] = 1;
  j["name"] = s.name;
  j["bounds"] = {{"x", {s.bounds.x0, s.bounds.x1}}, {"y", {s.bounds.y0, s.bounds.y1}}};
  const TerrainSource& src = s.terrain_source;
  const Terrain& t = *s.terrain;
  switch (src.kind) {
    case TerrainSource::Kind::Perlin: {
      json layers = json::array();
      for (const auto& L : src.layers) layers.push_back({{"period", L.period}, {"amplitude", L.amplitude}});
      j["terrain"] = {{"kind", "perlin"},
                      {"seed", src.seed},
                      {"layers", layers},
                      {"shape", {{"root", src.shape_root}, {"power", src.shape_power}}}};
      break;
    }
    case TerrainSource::Kind::Grid:
      j["terrain"] = {{"kind", "grid"},   {"origin", {t.x0(), t.y0()}}, {"spacing", t.spacing()},
                      {"cols", t.cols()}, {"rows", t.rows()},           {"heights", t.heights()}};
      break;
    case TerrainSource::Kind::File:
      j["terrain"] = {{"kind", "file"}, {"path", src.path}};
      if (src.pixel) j["terrain"]["coordinates"] = "pixel";
      break;
  }
  auto pt = [](Vec2 p, const std::optional<double>& z) {
    json a = {p.x, p.y};
    if (z) a.push_back(*z);
    return a;
  };
  j["start"] = pt(s.start, s.start_z);
  j["goal"] = pt(s.goal, s.goal_z);
  auto site_list = [](const std::vector<Site>& v) {
    json a = json::array();
    for (const auto& x : v) a.push_back({{"center", {x.center.x, x.center.y}}, {"radius", x.radius}});
    return a;
  };
  j["radars"] = site_list(s.radars);
  j["missiles"] = site_list(s.missiles);
  json z = json::array();
  for (const auto& r : s.no_fly_zones) z.push_back({{"x", {r.x0, r.x1}}, {"y", {r.y0, r.y1}}});
  j["no_fly_zones"] = z;
  j["uav"] = {{"safe_height", s.safe_height}};
  j["weights"] = s.weights;
  if (s.range_margin) j["range_margin"] = *s.range_margin;
  if (s.no_fly_rule == NoFlyRule::Segments) j["no_fly_rule"] = "segments";
  if (s.spso) {
    const SpsoSettings& sp = *s.spso;
    json th = json::array();
    for (const auto& x : sp.threats) th.push_back({{"center", {x.center.x, x.center.y}}, {"radius", x.radius}});
    j["cost_model"] = {{"kind", "spso"},
                       {"threats", th},
                       {"height", {sp.h_min, sp.h_max}},
                       {"reference_height", sp.h_ref},
                       {"waypoints", sp.waypoints},
                       {"weights", sp.weights},
                       {"drone_size", sp.drone_size},
                       {"danger_distance", sp.danger},
                       {"angle_limit", sp.angle_limit_deg}};
  }
  return j;
}

namespace {

/// Writes all of `content` to `fd`; false with errno set on a failed write.
bool write_all(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void write_failed(const std::string& path, const char* what, int err) {
  throw InputError(fmt::format("{}: {}: {}", path, what, std::strerror(err)));
}

/// Standard output, a device or a pipe: written in place (never replaced), every result checked.
void write_in_place(const std::string& path, int fd, bool close_it, const std::string& content) {
  if (!write_all(fd, content)) {
    const int err = errno;
    if (close_it) ::close(fd);
    write_failed(path, "write failed", err);
  }
  if (close_it && ::close(fd) != 0) write_failed(path, "write failed (close)", errno);
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  if (path == "-") return write_in_place("standard output", STDOUT_FILENO, false, content);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: cannot write: is a folder", path));
    if (!S_ISREG(st.st_mode)) {
      // A device, a pipe or a socket: renaming a file over it would replace it.
      const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0) write_failed(path, "cannot write", errno);
      return write_in_place(path, fd, true, content);
    }
  }
  // A symbolic link to a file: the file it names is replaced, the link stays.
  fs::path target(path);
  std::error_code ec;
  if (fs::is_symlink(target, ec)) {
    const fs::path real = fs::weakly_canonical(target, ec);
    if (!ec) target = real;
  }
  fs::path dir = target.parent_path();
  if (!dir.empty() && !fs::is_directory(dir))
    throw InputError(fmt::format("{}: cannot write: folder '{}' does not exist", path, dir.string()));
  const std::string tmp = fmt::format("{}.tmp.{}", target.string(), ::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) write_failed(path, "cannot write", errno);
  const auto give_up = [&](const char* what, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    write_failed(path, what, err);
  };
  // An existing file keeps its permissions.
  if (S_ISREG(st.st_mode) && ::fchmod(fd, st.st_mode & 07777) != 0) give_up("cannot write", errno);
  if (!write_all(fd, content)) give_up("write failed", errno);
  // On disk before the rename: a crash after "wrote" never leaves an empty file.
  if (::fsync(fd) != 0) give_up("write failed (fsync)", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    write_failed(path, "write failed (close)", err);
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    write_failed(path, "cannot rename the temporary file into place", err);
  }
  // The rename itself on disk: fsync the folder (a file system that cannot is not an error).
  const std::string d = dir.empty() ? "." : dir.string();
  const int dfd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    const int r = ::fsync(dfd);
    const int err = errno;
    ::close(dfd);
    if (r != 0 && err != EINVAL && err != ENOTSUP) write_failed(path, "write failed (fsync of the folder)", err);
  }
}

void save_scenario(const Scenario& s, const std::string& path) {
  write_file_atomic(path, scenario_to_json(s).dump(1) + "\n");
}

}  // namespace evoprog
