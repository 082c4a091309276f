// The Python module `evoprog` (pybind11): scenarios (from files, presets or a
// NumPy height array), planning through the library's plan API
// (evoprog/api/plan.hpp, the same path as the CLI's `plan`), the Evolutionary
// Programmer (paper section IV), genomes, and cost models written in Python.
// docs/library.md, "Python", describes the API.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "evoprog/api/plan.hpp"
#include "evoprog/bench/stats.hpp"
#include "evoprog/bench/suite.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/planner/path_planner.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace py = pybind11;
using json = nlohmann::json;

namespace evoprog::python {
namespace {

// ------------------------------------------------------------------ conversions

/// A path as an N x 3 array (x, y, z columns), a copy.
py::array_t<double> to_numpy(const Path3& p) {
  py::array_t<double> a({static_cast<py::ssize_t>(p.size()), static_cast<py::ssize_t>(3)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    r(k, 0) = p.x[i];
    r(k, 1) = p.y[i];
    r(k, 2) = p.z[i];
  }
  return a;
}

/// An N x 3 array as a path; `what` names the argument in the error.
Path3 from_numpy(const py::handle& h, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 2 || a.shape(1) != 3)
    throw InputError(std::string(what) + ": expected an N x 3 array of points (x, y, z)");
  auto r = a.unchecked<2>();
  Path3 p(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) p.set(static_cast<std::size_t>(i), {r(i, 0), r(i, 1), r(i, 2)});
  return p;
}

/// os.fspath for str and path-like objects.
std::string fspath(const py::handle& h) { return py::module_::import("os").attr("fspath")(h).cast<std::string>(); }
bool is_pathlike(const py::handle& h) { return py::isinstance<py::str>(h) || py::hasattr(h, "__fspath__"); }

/// Python values (dicts, lists, tuples, numbers, strings, NumPy arrays) as JSON.
json to_json(const py::handle& h) {
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) {
    try {
      return h.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return h.cast<std::uint64_t>();
    }
  }
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    json o = json::object();
    for (const auto& [k, v] : h.cast<py::dict>()) o[py::str(k).cast<std::string>()] = to_json(v);
    return o;
  }
  if (py::isinstance<py::array>(h) || py::hasattr(h, "tolist")) return to_json(h.attr("tolist")());
  if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
    json a = json::array();
    for (const auto& v : h) a.push_back(to_json(v));
    return a;
  }
  if (is_pathlike(h)) return fspath(h);
  throw InputError("cannot use a value of Python type " + py::str(py::type::of(h)).cast<std::string>() +
                   " in a scenario");
}

// ------------------------------------------------------------------ scenario

/// The cost model of a scenario, built on first use (with the GIL held).
struct CostCache {
  std::shared_ptr<const CostModel> cost;
};

/// A scenario with its cost model, built on first use and kept (and shared by
/// copies): planning the same scenario again costs no set-up (the radar masks
/// are computed once).
struct PyScenario {
  std::shared_ptr<const Scenario> scenario;
  std::shared_ptr<CostCache> cache = std::make_shared<CostCache>();
  const std::shared_ptr<const CostModel>& cost_model() const {
    if (!cache->cost) cache->cost = make_cost_model(std::make_shared<const Mission>(scenario));
    return cache->cost;
  }
};

/// The built-in default scenario, built once per process.
const PyScenario& default_py_scenario() {
  static const PyScenario s{std::make_shared<const Scenario>(default_scenario())};
  return s;
}

/// A site (radar or missile) given as (x, y, radius) becomes the format's object.
json site_json(const py::handle& h) {
  if (!py::isinstance<py::dict>(h) && py::len(h) == 3) {
    auto t = h.cast<py::sequence>();
    return {{"center", {to_json(t[0]), to_json(t[1])}}, {"radius", to_json(t[2])}};
  }
  return to_json(h);
}
/// A rectangle given as (x0, x1, y0, y1) becomes the format's {"x": [..], "y": [..]}.
json rect_json(const py::handle& h) {
  if (!py::isinstance<py::dict>(h) && py::len(h) == 4) {
    auto t = h.cast<py::sequence>();
    return {{"x", {to_json(t[0]), to_json(t[1])}}, {"y", {to_json(t[2]), to_json(t[3])}}};
  }
  return to_json(h);
}
json list_json(const py::handle& h, json (*item)(const py::handle&)) {
  json a = json::array();
  for (const auto& v : h) a.push_back(item(v));
  return a;
}

constexpr const char* kScenarioOrigin = "evoprog.Scenario";

/// evoprog.Scenario(heights, ...): a grid terrain from a 2-D array. The same
/// checks (and messages) as a scenario file: the fields are the file's fields.
PyScenario make_grid_scenario(const py::handle& heights, double spacing, const py::handle& origin,
                              const py::handle& bounds, const py::handle& start, const py::handle& goal,
                              const py::handle& radars, const py::handle& missiles, const py::handle& no_fly_zones,
                              double safe_height, const py::handle& weights, const std::string& name) {
  const auto h = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(heights);
  if (!h || h.ndim() != 2)
    throw InputError(std::string(kScenarioOrigin) +
                     ": heights: expected a 2-D array heights[row, col] (row j at y = y0 + j*spacing)");
  const auto rows = h.shape(0), cols = h.shape(1);
  json hv = json::array();
  const double* d = h.data();
  for (py::ssize_t i = 0; i < rows * cols; ++i) hv.push_back(d[i]);
  json j = json::object();
  j["format"] = 1;
  j["name"] = name;
  const json o = origin.is_none() ? json{0.0, 0.0} : to_json(origin);
  j["terrain"] = {{"kind", "grid"}, {"origin", o},  {"spacing", spacing},
                  {"cols", cols},   {"rows", rows}, {"heights", hv}};
  if (bounds.is_none()) {
    // The grid's own extent.
    if (o.is_array() && o.size() == 2 && o[0].is_number() && o[1].is_number()) {
      const double x0 = o[0].get<double>(), y0 = o[1].get<double>();
      j["bounds"] = {{"x", {x0, x0 + static_cast<double>(cols - 1) * spacing}},
                     {"y", {y0, y0 + static_cast<double>(rows - 1) * spacing}}};
    }
  } else {
    j["bounds"] = rect_json(bounds);
  }
  j["start"] = to_json(start);
  j["goal"] = to_json(goal);
  j["radars"] = list_json(radars, site_json);
  j["missiles"] = list_json(missiles, site_json);
  j["no_fly_zones"] = list_json(no_fly_zones, rect_json);
  j["uav"] = {{"safe_height", safe_height}};
  if (!weights.is_none()) j["weights"] = to_json(weights);
  return {std::make_shared<const Scenario>(scenario_from_json(j, kScenarioOrigin, ""))};
}

/// A scenario argument: None (the built-in default), a path or a Scenario.
const PyScenario& scenario_arg(const py::handle& h, std::optional<PyScenario>& loaded) {
  if (h.is_none()) return default_py_scenario();
  if (py::isinstance<PyScenario>(h)) return h.cast<const PyScenario&>();
  if (is_pathlike(h)) {
    loaded = PyScenario{std::make_shared<const Scenario>(load_scenario(fspath(h)))};
    return *loaded;
  }
  throw ConfigError("scenario: expected None, a scenario file path or an evoprog.Scenario, got " +
                    py::str(py::type::of(h)).cast<std::string>());
}

py::tuple site_tuple(const Site& s) { return py::make_tuple(s.center.x, s.center.y, s.radius); }
py::tuple rect_tuple(const Rect& r) { return py::make_tuple(r.x0, r.x1, r.y0, r.y1); }

// ------------------------------------------------------------------ evaluation and cost models

py::dict objectives_dict(const Objectives& f) {
  py::dict d;
  d["length"] = f.length;
  d["altitude"] = f.altitude;
  d["radar"] = f.radar;
  d["missile"] = f.missile;
  d["turning"] = f.turning;
  return d;
}
py::dict constraints_dict(const Constraints& g) {
  py::dict d;
  d["climb"] = g.climb;
  d["glide"] = g.glide;
  d["min_height"] = g.min_height;
  d["no_fly"] = g.no_fly;
  d["range"] = g.range;
  return d;
}

/// Five numbers from a dict with the given keys (in order) or a sequence of 5.
std::array<double, 5> five(const py::handle& h, const std::array<const char*, 5>& keys, const char* what) {
  std::array<double, 5> v{};
  if (py::isinstance<py::dict>(h)) {
    auto d = h.cast<py::dict>();
    for (std::size_t i = 0; i < 5; ++i) {
      if (!d.contains(keys[i])) throw InputError(std::string(what) + ": missing '" + keys[i] + "'");
      v[i] = d[keys[i]].cast<double>();
    }
    return v;
  }
  const auto s = py::cast<std::vector<double>>(h);
  if (s.size() != 5) throw InputError(std::string(what) + ": expected 5 numbers, got " + std::to_string(s.size()));
  std::copy(s.begin(), s.end(), v.begin());
  return v;
}
constexpr std::array<const char*, 5> kObjectiveKeys{"length", "altitude", "radar", "missile", "turning"};
constexpr std::array<const char*, 5> kConstraintKeys{"climb", "glide", "min_height", "no_fly", "range"};

Evaluation make_evaluation(const py::handle& objectives, const py::handle& constraints, std::optional<double> fitness,
                           const Weights& w, std::optional<bool> success, int no_fly_segments) {
  const auto f = five(objectives, kObjectiveKeys, "objectives");
  const auto g = five(constraints, kConstraintKeys, "constraints");
  Evaluation e;
  e.f = {f[0], f[1], f[2], f[3], f[4]};
  e.g = {g[0], g[1], g[2], g[3], g[4]};
  double F = 0;
  for (std::size_t i = 0; i < 5; ++i) F += w[i] * f[i];
  e.fitness = fitness ? *fitness : F;
  e.success = success ? *success : is_success(e.g);
  e.no_fly_segments = no_fly_segments;
  return e;
}

/// evoprog.CostModel: the base of cost models written in Python. The base
/// scores with the paper's model (section II.C); a subclass overrides
/// evaluate(control, waypoints) and returns an Evaluation or a pair
/// (objectives, constraints). Called from the planner with the GIL taken, so
/// planning with it is single-threaded.
class PyCostModel : public CostModel {
 public:
  explicit PyCostModel(const PyScenario& s)
      : mission_(std::make_shared<const Mission>(s.scenario)), paper_(std::make_shared<const PaperCost>(mission_)) {}
  std::string_view name() const override { return "python"; }
  const Mission& mission() const override { return *mission_; }
  void evaluate(const Path3& control, const Path3& waypoints, Evaluation& out) const override {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const PyCostModel*>(this), "evaluate");
    if (!f) {
      paper_->evaluate(control, waypoints, out);
      return;
    }
    const py::object r = f(to_numpy(control), to_numpy(waypoints));
    if (py::isinstance<Evaluation>(r)) {
      out = r.cast<Evaluation>();
    } else if (py::isinstance<py::tuple>(r) && py::len(r) == 2) {
      const auto t = r.cast<py::tuple>();
      out = make_evaluation(t[0], t[1], std::nullopt, mission_->scenario().weights, std::nullopt, 0);
    } else {
      throw ConfigError("CostModel.evaluate: return an evoprog.Evaluation or a pair (objectives, constraints), got " +
                        py::str(py::type::of(r)).cast<std::string>());
    }
  }
  /// The paper's model on the same mission.
  Evaluation paper(const Path3& control, const Path3& waypoints) const {
    Evaluation e;
    paper_->evaluate(control, waypoints, e);
    return e;
  }
  std::shared_ptr<const Scenario> scenario() const { return mission_->scenario_ptr(); }

 private:
  std::shared_ptr<const Mission> mission_;
  std::shared_ptr<const PaperCost> paper_;
};

// ------------------------------------------------------------------ planners

/// An evolved planner from evoprog.evolve: the genome with the run limit and
/// clock it was evolved under, its scores and what a planner.json needs.
struct Evolved {
  PlannerFile file;
  std::vector<GenerationRecord> log;
  ResolvedPlanner resolved() const {
    return {std::make_shared<const GenomePlanner>(file.name, decode(file.genome), run_limit(file.options),
                                                  run_clock(file.options)),
            file.name, genome_to_string(file.genome)};
  }
};

bool is_planner_name(const std::string& text) {
  const auto& all = named_planners();
  return std::any_of(all.begin(), all.end(), [&](const NamedPlanner& p) { return p.name == text; });
}

/// A Python int as a 64-bit genome; ConfigError when it does not fit.
std::uint64_t genome_int(const py::handle& h) {
  try {
    return h.cast<std::uint64_t>();
  } catch (const py::cast_error&) {
    throw ConfigError("genome: " + py::str(h).cast<std::string>() + " is not a 64-bit genome (0 .. 2**64 - 1)");
  }
}

std::uint64_t genome_arg(const py::handle& h) {
  if (py::isinstance<py::int_>(h) && !py::isinstance<py::bool_>(h)) return genome_int(h);
  if (py::isinstance<py::str>(h)) return parse_genome(h.cast<std::string>());
  if (py::isinstance<Evolved>(h)) return h.cast<const Evolved&>().file.genome;
  throw ConfigError("genome: expected an int or text (64 characters of 0/1, or 0x + hex), got " +
                    py::str(py::type::of(h)).cast<std::string>());
}

/// A planner argument: a registry name, a genome (int or text), a planner file
/// path, or an evoprog.Evolved.
ResolvedPlanner planner_arg(const py::handle& h) {
  if (py::isinstance<Evolved>(h)) return h.cast<const Evolved&>().resolved();
  PlannerChoice c;
  if (py::isinstance<py::bool_>(h))
    throw ConfigError("planner: expected a name, a genome or a planner file, got a bool");
  if (py::isinstance<py::int_>(h)) {
    c.genome = genome_int(h);
  } else if (py::isinstance<py::str>(h) || py::hasattr(h, "__fspath__")) {
    const std::string text = fspath(h);
    const bool path_object = !py::isinstance<py::str>(h);
    if (!path_object && is_planner_name(text))
      c.name = text;
    else if (!path_object && looks_like_genome(text))
      c.genome = parse_genome(text);
    else if (path_object || text.find('/') != std::string::npos || (text.size() > 5 && text.ends_with(".json")))
      c.planner_file = text;
    else
      c.name = text;  // unknown: resolve_planner's error lists the known names
  } else {
    throw ConfigError("planner: expected a name, a genome (int or text), a planner file or an evoprog.Evolved, got " +
                      py::str(py::type::of(h)).cast<std::string>());
  }
  return resolve_planner(c);
}

PlanBudget budget_arg(long max_generations, long max_evaluations, double max_seconds) {
  if (max_generations < 0)
    throw ConfigError("max_generations: " + std::to_string(max_generations) + " must be 0 or more");
  if (max_evaluations < 0)
    throw ConfigError("max_evaluations: " + std::to_string(max_evaluations) + " must be 0 or more");
  if (!(max_seconds >= 0) || !std::isfinite(max_seconds))
    throw ConfigError("max_seconds: " + std::to_string(max_seconds) + " must be 0 or more");
  PlanBudget b;
  b.extra.max_generations = static_cast<int>(std::min<long>(max_generations, 1L << 30));
  b.extra.max_evaluations = max_evaluations;
  b.extra.max_seconds = max_seconds;
  return b;
}

/// evoprog.plan: the library's plan API with Python arguments.
PlanResult plan_py(const py::handle& scenario, const py::handle& planner, std::uint64_t seed,
                   const std::shared_ptr<PyCostModel>& cost_model, long max_generations, long max_evaluations,
                   double max_seconds, const py::object& stop) {
  const ResolvedPlanner resolved = planner_arg(planner);
  PlanBudget budget = budget_arg(max_generations, max_evaluations, max_seconds);
  if (!stop.is_none()) {
    if (!PyCallable_Check(stop.ptr())) throw ConfigError("stop: must be a callable (progress dict -> bool) or None");
    // The caller's test as a StopRule (planner/stop.hpp), run with the GIL
    // held; an exception in it ends the plan and reaches the caller.
    budget.stop = StopRule::when([stop](const RunProgress& p) {
      py::gil_scoped_acquire gil;
      py::dict d;
      d["generation"] = p.generation;
      d["evaluations"] = p.evaluations;
      d["seconds"] = p.seconds;
      d["best_fitness"] = p.best_fitness;
      d["best_success"] = p.best_success;
      return stop(d).cast<bool>();
    });
  }
  std::shared_ptr<const CostModel> cost;
  std::string name;
  std::optional<PyScenario> loaded;
  if (cost_model) {
    if (!scenario.is_none())
      throw ConfigError("plan: give the scenario to the cost model (CostModel(scenario)), not to plan as well");
    cost = cost_model;
    name = cost_model->mission().scenario().name;
  } else {
    const PyScenario& s = scenario_arg(scenario, loaded);
    cost = s.cost_model();
    name = s.scenario->name;
  }
  py::gil_scoped_release release;
  return plan(resolved, cost, name, seed, budget);
}

// ------------------------------------------------------------------ evolution

py::dict score_dict(const GenomeScore& s) {
  py::dict d;
  d["f_ep"] = s.f_ep;
  d["fitness"] = s.fitness;
  d["raw_fitness"] = s.raw_fitness;
  d["time_s"] = s.time_s;
  d["success"] = s.success;
  d["violation"] = s.violation;
  d["evaluations"] = s.evaluations;
  d["runs"] = s.runs;
  return d;
}
py::dict record_dict(const GenerationRecord& r) {
  py::dict d;
  d["generation"] = r.generation;
  d["best_f_ep"] = r.best_f_ep;
  d["median_f_ep"] = r.median_f_ep;
  d["best_genome"] = genome_to_hex(r.best_genome);
  d["best_fitness"] = r.best_fitness;
  d["best_success"] = r.best_success;
  d["best_time_s"] = r.best_time_s;
  d["evaluations"] = r.evaluations;
  d["elapsed_s"] = r.elapsed_s;
  return d;
}

/// The on-board planner of an evolution: a registry name the genome expresses, or a genome.
std::pair<std::uint64_t, std::string> onboard_arg(const py::handle& h) {
  if (py::isinstance<py::str>(h) && !looks_like_genome(h.cast<std::string>())) {
    const NamedPlanner& np = find_planner(h.cast<std::string>());
    if (np.is_peer() || !encodable(np.spec))
      throw ConfigError("onboard: " + np.name + " uses an operator outside the genome; give a genome planner");
    return {encode(np.spec), np.name};
  }
  return {genome_arg(h), ""};
}

/// The scenarios argument of evolve and calibrate: None, one scenario or path, or a list of them.
std::vector<py::object> scenario_items(const py::handle& scenarios) {
  std::vector<py::object> items;
  if (scenarios.is_none() || is_pathlike(scenarios) || py::isinstance<PyScenario>(scenarios))
    items.push_back(py::reinterpret_borrow<py::object>(scenarios));
  else
    for (const auto& s : scenarios) items.push_back(py::reinterpret_borrow<py::object>(s));
  return items;
}

/// evoprog.evolve: the Evolutionary Programmer on the given scenarios (the
/// scenarios' own start and goal, plus `missions - 1` random ones each, seeded
/// as `evoprog evolve --missions`), with the thread evaluator.
Evolved evolve_py(const py::handle& scenarios, double budget_s, std::optional<int> generations_arg, std::uint64_t seed,
                  int threads, int cluster, int repeats, double expected_time_s, const py::handle& onboard,
                  const std::string& time, int missions, int final_repeats, int final_candidates, int final_race,
                  int final_race_repeats, int resample_top, double w1, double w2, bool calibrate_rates,
                  const py::object& model_rates, const py::object& progress) {
  const auto bad = [](const std::string& field, const std::string& value, const std::string& why) {
    return ConfigError(field + ": " + value + " " + why);
  };
  if (cluster < 2) throw bad("cluster", std::to_string(cluster), "the cluster needs at least 2 genomes");
  // As `evoprog evolve`: a budget given alone is the run's length.
  const int generations = generations_arg ? *generations_arg : (budget_s > 0 ? 0 : 30);
  if (generations < 0) throw bad("generations", std::to_string(generations), "must be 0 or more");
  if (!(budget_s >= 0) || !std::isfinite(budget_s))
    throw bad("budget_s", std::to_string(budget_s), "must be 0 or more");
  if (generations == 0 && !(budget_s > 0))
    throw ConfigError("generations 0 without budget_s: the evolution would never end; give either or both");
  if (repeats < 1) throw bad("repeats", std::to_string(repeats), "at least one run per genome");
  if (final_repeats < 1) throw bad("final_repeats", std::to_string(final_repeats), "at least one run");
  if (final_candidates < 1) throw bad("final_candidates", std::to_string(final_candidates), "at least one genome");
  if (final_race < 0) throw bad("final_race", std::to_string(final_race), "must be 0 or more");
  if (final_race_repeats < 1) throw bad("final_race_repeats", std::to_string(final_race_repeats), "at least one run");
  if (resample_top < 0) throw bad("resample_top", std::to_string(resample_top), "must be 0 or more");
  if (threads < 0) throw bad("threads", std::to_string(threads), "must be 0 (all cores) or more");
  if (missions < 1) throw bad("missions", std::to_string(missions), "at least one mission per scenario");
  if (!(expected_time_s > 0)) throw bad("expected_time_s", std::to_string(expected_time_s), "E_t must be positive");
  if (!(w1 >= 0) || !(w2 >= 0) || std::abs(w1 + w2 - 1) > 1e-9)
    throw ConfigError("w1, w2: " + std::to_string(w1) + ", " + std::to_string(w2) +
                      ": the weights must be non-negative and sum to 1");

  ProgrammerOptions opt;
  opt.cluster = cluster;
  opt.generations = generations;
  opt.budget_s = budget_s;
  opt.expected_time_s = expected_time_s;
  opt.w1 = w1;
  opt.w2 = w2;
  opt.repeats = repeats;
  opt.final_repeats = final_repeats;
  opt.final_candidates = final_candidates;
  opt.final_race = final_race;
  opt.final_race_repeats = final_race_repeats;
  opt.resample_top = resample_top;
  opt.time = parse_time_mode(time, "time");
  opt.seed = seed;
  const auto [onboard_genome, onboard_name] = onboard_arg(onboard);
  opt.onboard = onboard_genome;

  const std::vector<py::object> items = scenario_items(scenarios);
  if (items.empty()) throw ConfigError("scenarios: the list is empty");
  std::vector<ScenarioRef> refs;
  std::vector<std::shared_ptr<const CostModel>> costs;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::optional<PyScenario> loaded;
    const PyScenario& s = scenario_arg(items[i], loaded);
    refs.push_back({s.scenario->name, items[i].is_none()                ? "built-in default"
                                      : is_pathlike(items[i])           ? fspath(items[i])
                                      : s.scenario->source_file.empty() ? "python"
                                                                        : s.scenario->source_file});
    costs.push_back(s.cost_model());
    for (int k = 1; k < missions; ++k) {
      const auto [start, goal] = random_start_goal(
          *s.scenario,
          derive_seed(seed, {0x4D495353ULL, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(k)}));
      costs.push_back(make_cost_model(std::make_shared<const Mission>(s.scenario, start, goal)));
    }
  }

  // calibrate=True: this machine's rates of model time, measured on the
  // missions (as `evoprog evolve --calibrate`; planner/calibration.hpp), and
  // again before the re-scoring.
  if (calibrate_rates && !model_rates.is_none())
    throw ConfigError("calibrate, model_rates: give one (calibrate measures the rates, model_rates reads them)");
  std::optional<Calibration> first;
  if (calibrate_rates) {
    py::gil_scoped_release release;
    first = calibrate(costs);
    opt.model_rates = first->rates;
  }
  // model_rates="rates.json": the rates `evoprog calibrate` (or evoprog.calibrate) wrote.
  if (!model_rates.is_none()) opt.model_rates = load_rates_file(fspath(model_rates)).rates;
  auto evaluator = make_thread_evaluator(costs, opt, threads);
  Programmer prog(opt, *evaluator);
  // progress(record) after each generation; returning False stops the evolution there.
  const auto report = [&]() {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (progress.is_none()) return true;
    const py::object r = progress(record_dict(prog.log().back()));
    return !(py::isinstance<py::bool_>(r) && !r.cast<bool>());
  };
  {
    py::gil_scoped_release release;
    prog.start();
  }
  bool go = report();
  while (go && !prog.done()) {
    {
      py::gil_scoped_release release;
      prog.step();
    }
    go = report();
  }
  Evolved e;
  {
    py::gil_scoped_release release;
    // Measured again, the faster machine's rates for the re-scoring (as `evolve --calibrate`, api/evolve.hpp).
    if (first) {
      const Calibration again = calibrate(costs);
      if (faster_machine(again, *first)) prog.set_model_rates(again.rates);
    }
    const auto [best, rescored] = prog.finalize(opt.final_candidates, opt.final_repeats);
    e.file.genome = best;
    e.file.rescored = rescored;
  }
  e.file.onboard = opt.onboard;
  e.file.onboard_name = onboard_name;
  e.file.evolution = prog.score_of(e.file.genome);
  e.file.master_seed = opt.seed;
  e.file.rescore_seed = prog.rescore_seed();
  e.file.scenarios = refs;
  e.file.missions = static_cast<int>(costs.size());
  e.file.generations = prog.generation();
  e.file.options = opt;
  e.file.options.model_rates = prog.options().model_rates;
  e.file.version = EVOPROG_VERSION;
  e.log = prog.log();
  return e;
}

// ------------------------------------------------------------------ bench suites

py::dict run_dict(const bench::RunRecord& r) {
  py::dict d;
  d["suite"] = r.suite, d["scenario"] = r.scenario, d["planner"] = r.planner, d["mode"] = r.mode;
  d["limit_s"] = r.limit_s, d["run"] = r.run, d["seed"] = r.seed;
  d["start"] = py::make_tuple(r.start_x, r.start_y), d["goal"] = py::make_tuple(r.goal_x, r.goal_y);
  d["fitness"] = r.eval.fitness, d["violation"] = r.eval.g.total(), d["success"] = r.eval.success;
  d["strict_success"] = r.strict_success, d["wall_s"] = r.wall_s, d["model_s"] = r.model_s;
  d["evaluations"] = r.evaluations, d["generations"] = r.generations, d["status"] = r.status;
  return d;
}

/// A stop asked from Python (an exception in progress, or Ctrl-C): unwinds the
/// suite; the Python error itself is raised again by bench_py.
struct SuiteStopped : std::runtime_error {
  SuiteStopped() : std::runtime_error("the bench suite was stopped from Python") {}
};

py::list bench_py(const std::string& suite, int runs, int anytime_runs, double budget_s, std::uint64_t seed,
                  int threads, const py::handle& output, const std::vector<std::string>& planners,
                  const py::handle& data, bool quick, bool view, int evolve_missions, bool resume,
                  const py::object& progress) {
  // As `evoprog bench` (apps/evoprog/bench.cpp): --quick sets the small sizes
  // that the other arguments do not give.
  bench::SuiteOptions o;
  if (quick) o = bench::quick_options(o);
  if (runs > 0) o.runs = runs;
  if (anytime_runs > 0) o.anytime_runs = anytime_runs;
  if (budget_s > 0) o.evolve_budget_s = budget_s;
  if (runs < 0) throw ConfigError(fmt::format("runs {}: must be 1 or more (0: the default)", runs));
  if (anytime_runs < 0) throw ConfigError(fmt::format("anytime_runs {}: must be 0 (= runs) or more", anytime_runs));
  if (!(budget_s >= 0) || !std::isfinite(budget_s))
    throw ConfigError(fmt::format("budget_s {}: must be 0 (the default) or more", budget_s));
  o.seed = seed, o.threads = threads, o.view = view, o.evolve_missions = evolve_missions, o.planners = planners;
  o.resume = resume;
  o.output_dir = fspath(output);
  if (!data.is_none()) o.data_dir = fspath(data);
  o.command = fmt::format("evoprog.bench(\"{}\", ...) from Python", suite);
  // progress(dict) under the suite's lock, from whichever thread ran the work:
  // an exception it raises, or Ctrl-C seen on the calling thread, stops the suite.
  const std::thread::id caller = std::this_thread::get_id();
  std::optional<py::error_already_set> stopped;
  o.progress = [&](const bench::Progress& p) {
    py::gil_scoped_acquire gil;
    try {
      if (std::this_thread::get_id() == caller && PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!progress.is_none()) {
        py::dict d;
        d["suite"] = p.suite, d["scenario"] = p.scenario, d["phase"] = p.phase, d["done"] = p.done;
        d["total"] = p.total, d["elapsed_s"] = p.elapsed_s;
        d["left_s"] = p.left_s >= 0 ? py::object(py::float_(p.left_s)) : py::object(py::none());
        progress(d);
      }
    } catch (py::error_already_set& e) {
      stopped.emplace(std::move(e));
      throw SuiteStopped();
    }
  };
  std::vector<bench::SuiteResult> results;
  try {
    py::gil_scoped_release release;
    results = bench::run_suites(suite, o);
  } catch (const SuiteStopped&) {
    if (stopped) throw std::move(*stopped);
    throw;
  }
  py::list out;
  for (const auto& r : results) {
    py::dict d;
    d["suite"] = r.suite, d["folder"] = r.folder, d["files"] = r.files;
    py::list rows;
    for (const auto& rec : r.runs) rows.append(run_dict(rec));
    d["runs"] = rows;
    out.append(d);
  }
  return out;
}

// ------------------------------------------------------------------ genomes

py::dict decode_py(const py::handle& genome) {
  const std::uint64_t g = genome_arg(genome);
  py::dict d;
  const auto& fields = genome_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) d[fields[i].token] = genome_value_names(i)[field_value(g, fields[i])];
  return d;
}

}  // namespace
}  // namespace evoprog::python

PYBIND11_MODULE(evoprog, m) {
  using namespace evoprog;
  using namespace evoprog::python;
  m.doc() =
      "evoprog: evolutionary path planners for UAVs and the Evolutionary Programmer that writes them "
      "(Lou, Ding & Wu). See docs/library.md.";
  m.attr("__version__") = EVOPROG_VERSION;

  // Errors: evoprog.Error, and InputError / ConfigError, which are also ValueErrors.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  const py::tuple input_bases = py::make_tuple(py::handle(PyExc_ValueError), error);
  static py::exception<InputError> input_error(m, "InputError", input_bases);
  static py::exception<ConfigError> config_error(m, "ConfigError", input_bases);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const ConfigError& e) {
      PyErr_SetString(config_error.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  py::class_<PyScenario>(m, "Scenario",
                         "A scenario (scenario format 1, paper section II.A): mission space, terrain, threats, start "
                         "and goal, UAV limits, objective weights.")
      .def(py::init(&make_grid_scenario), py::arg("heights"), py::kw_only(), py::arg("spacing") = 1.0,
           py::arg("origin") = py::none(), py::arg("bounds") = py::none(), py::arg("start"), py::arg("goal"),
           py::arg("radars") = py::tuple(), py::arg("missiles") = py::tuple(), py::arg("no_fly_zones") = py::tuple(),
           py::arg("safe_height") = 2.0, py::arg("weights") = py::none(), py::arg("name") = "python",
           "A scenario on grid terrain: heights[j, i] is the ground at x = x0 + i*spacing, y = y0 + j*spacing "
           "(origin = (x0, y0); row 0 is the lowest y). bounds (x0, x1, y0, y1) defaults to the grid; sites are "
           "(x, y, radius), no-fly zones (x0, x1, y0, y1). Checked like a scenario file.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::string& origin) {
            return PyScenario{std::make_shared<const Scenario>(scenario_from_json(to_json(d), origin, ""))};
          },
          py::arg("data"), py::arg("origin") = "<dict>", "A scenario from a dict in scenario format 1.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario->name; })
      .def_property_readonly("source_file", [](const PyScenario& s) { return s.scenario->source_file; })
      .def_property_readonly("bounds", [](const PyScenario& s) { return rect_tuple(s.scenario->bounds); })
      .def_property_readonly("start",
                             [](const PyScenario& s) {
                               const Vec3 p = s.scenario->start3();
                               return py::make_tuple(p.x, p.y, p.z);
                             })
      .def_property_readonly("goal",
                             [](const PyScenario& s) {
                               const Vec3 p = s.scenario->goal3();
                               return py::make_tuple(p.x, p.y, p.z);
                             })
      .def_property_readonly("radars",
                             [](const PyScenario& s) {
                               py::list l;
                               for (const auto& r : s.scenario->radars) l.append(site_tuple(r));
                               return l;
                             })
      .def_property_readonly("missiles",
                             [](const PyScenario& s) {
                               py::list l;
                               for (const auto& r : s.scenario->missiles) l.append(site_tuple(r));
                               return l;
                             })
      .def_property_readonly("no_fly_zones",
                             [](const PyScenario& s) {
                               py::list l;
                               for (const auto& r : s.scenario->no_fly_zones) l.append(rect_tuple(r));
                               return l;
                             })
      .def_property_readonly("safe_height", [](const PyScenario& s) { return s.scenario->safe_height; })
      .def_property_readonly("weights", [](const PyScenario& s) { return s.scenario->weights; })
      .def_property_readonly("spacing", [](const PyScenario& s) { return s.scenario->terrain->spacing(); })
      .def_property_readonly(
          "origin",
          [](const PyScenario& s) { return py::make_tuple(s.scenario->terrain->x0(), s.scenario->terrain->y0()); })
      .def_property_readonly(
          "heights",
          [](const PyScenario& s) {
            const Terrain& t = *s.scenario->terrain;
            py::array_t<double> a({static_cast<py::ssize_t>(t.rows()), static_cast<py::ssize_t>(t.cols())});
            std::copy(t.heights().begin(), t.heights().end(), a.mutable_data());
            return a;
          },
          "The terrain grid as a (rows, cols) array, a copy.")
      .def(
          "height", [](const PyScenario& s, double x, double y) { return s.scenario->terrain->height(x, y); },
          py::arg("x"), py::arg("y"), "Ground height at (x, y).")
      .def(
          "to_json", [](const PyScenario& s) { return scenario_to_json(*s.scenario).dump(); },
          "The scenario as format-1 JSON text.")
      .def(
          "save", [](const PyScenario& s, const py::object& path) { save_scenario(*s.scenario, fspath(path)); },
          py::arg("path"), "Writes the scenario file (format 1) atomically.")
      .def("__repr__", [](const PyScenario& s) {
        const auto& sc = *s.scenario;
        return "<evoprog.Scenario '" + sc.name + "': " + std::to_string(sc.radars.size()) + " radars, " +
               std::to_string(sc.missiles.size()) + " missile sites, " + std::to_string(sc.no_fly_zones.size()) +
               " no-fly zones>";
      });

  m.def(
      "load_scenario",
      [](const py::object& path) { return PyScenario{std::make_shared<const Scenario>(load_scenario(fspath(path)))}; },
      py::arg("path"), "Reads and checks a scenario file (format 1); errors name the file and the field.");
  m.def(
      "default_scenario", []() { return default_py_scenario(); },
      "The built-in default scenario (preset 'default', seed 1: the paper's mission).");
  m.def(
      "preset",
      [](const std::string& name, std::uint64_t seed) {
        return PyScenario{std::make_shared<const Scenario>(generate_preset(name, seed))};
      },
      py::arg("name"), py::arg("seed") = 1, "A generated scenario of the paper's presets (section V).");
  m.def(
      "presets",
      []() {
        std::vector<std::pair<std::string, std::string>> v;
        for (const auto& p : presets()) v.emplace_back(p.name, p.description);
        return v;
      },
      "The presets as (name, description) pairs.");

  py::class_<Evaluation>(m, "Evaluation",
                         "The scores of one path: objectives f1..f5, fitness F = sum w_i f_i, constraints, success "
                         "(paper section II.C, V.B).")
      .def(py::init([](const py::handle& objectives, const py::handle& constraints, std::optional<double> fitness,
                       std::optional<bool> success, int no_fly_segments) {
             return make_evaluation(objectives, constraints, fitness, kPaperWeights, success, no_fly_segments);
           }),
           py::arg("objectives"), py::arg("constraints"), py::arg("fitness") = py::none(),
           py::arg("success") = py::none(), py::arg("no_fly_segments") = 0,
           "objectives: length, altitude, radar, missile, turning (a dict or 5 numbers); constraints: climb, glide, "
           "min_height, no_fly, range. fitness defaults to the paper's weights' sum, success to the paper's rule.")
      .def_property_readonly("objectives", [](const Evaluation& e) { return objectives_dict(e.f); })
      .def_property_readonly("constraints", [](const Evaluation& e) { return constraints_dict(e.g); })
      .def_readonly("fitness", &Evaluation::fitness)
      .def_readonly("success", &Evaluation::success)
      .def_readonly("no_fly_segments", &Evaluation::no_fly_segments)
      .def("__repr__", [](const Evaluation& e) {
        return "<evoprog.Evaluation fitness " + std::to_string(e.fitness) + (e.success ? ", success>" : ", failure>");
      });

  py::class_<PyCostModel, std::shared_ptr<PyCostModel>>(
      m, "CostModel",
      "A cost model the C++ planners optimise. Subclass it and override evaluate(control, waypoints) -> "
      "Evaluation or (objectives, constraints); the base class is the paper's model (section II.C). Planning with "
      "a Python cost model is single-threaded and slow: for research.")
      .def(py::init([](const py::object& scenario) {
             std::optional<PyScenario> loaded;
             const PyScenario& s = scenario_arg(scenario, loaded);
             return std::make_shared<PyCostModel>(s);
           }),
           py::arg("scenario") = py::none(), "The cost model of the scenario's mission (None: the built-in default).")
      .def(
          "evaluate",
          [](const PyCostModel& c, const py::handle& control, const py::handle& waypoints) {
            return c.paper(from_numpy(control, "control"), from_numpy(waypoints, "waypoints"));
          },
          py::arg("control"), py::arg("waypoints"),
          "The paper's model: control points (N x 3, start and goal included) and waypoints (m x 3).")
      .def_property_readonly("scenario", [](const PyCostModel& c) { return PyScenario{c.scenario()}; });

  py::class_<PlanResult>(m, "PlanResult", "One planned path with its scores (the plan result file, format 1).")
      .def_property_readonly(
          "waypoints", [](const PlanResult& r) { return to_numpy(r.waypoints); },
          "The smoothed path, N x 3 (x, y, z), first = start, last = goal.")
      .def_property_readonly(
          "control_points", [](const PlanResult& r) { return to_numpy(r.control_points); },
          "The control points, start and goal included, n x 3.")
      .def_property_readonly("objectives", [](const PlanResult& r) { return objectives_dict(r.eval.f); })
      .def_property_readonly("constraints", [](const PlanResult& r) { return constraints_dict(r.eval.g); })
      .def_property_readonly("fitness", [](const PlanResult& r) { return r.eval.fitness; })
      .def_property_readonly("success", [](const PlanResult& r) { return r.eval.success; })
      .def_property_readonly("evaluation", [](const PlanResult& r) { return r.eval; })
      .def_readonly("evaluations", &PlanResult::evaluations)
      .def_readonly("generations", &PlanResult::generations)
      .def_readonly("time_s", &PlanResult::time_s, "Wall time of the planner run (the CLI's `time` line).")
      .def_readonly("model_time_s", &PlanResult::model_time_s)
      .def_readonly("status", &PlanResult::status)
      .def_readonly("seed", &PlanResult::seed)
      .def_readonly("planner", &PlanResult::planner_name)
      .def_readonly("genome", &PlanResult::genome)
      .def_readonly("scenario", &PlanResult::scenario)
      .def(
          "to_json", [](const PlanResult& r) { return plan_to_json(r).dump(); }, "The plan result file's JSON text.")
      .def(
          "save", [](const PlanResult& r, const py::object& path) { save_plan(r, fspath(path)); }, py::arg("path"),
          "Writes the plan result file (format 1) atomically.")
      .def("__repr__", [](const PlanResult& r) {
        return "<evoprog.PlanResult " + r.planner_name + " on " + r.scenario + ": fitness " +
               std::to_string(r.eval.fitness) + (r.eval.success ? ", success>" : ", failure>");
      });

  m.def("plan", &plan_py, py::arg("scenario") = py::none(), py::arg("planner") = "ga", py::arg("seed") = 0,
        py::kw_only(), py::arg("cost_model") = nullptr, py::arg("max_generations") = 0, py::arg("max_evaluations") = 0,
        py::arg("max_seconds") = 0.0, py::arg("stop") = py::none(),
        "Plans once through the library's plan API (as `evoprog plan`). scenario: None (the built-in default), a "
        "file path or a Scenario; planner: a registry name (evoprog.planners()), a genome (int or text), a planner "
        "file (planner.json) or an Evolved; cost_model: a CostModel (then the scenario is the cost model's); "
        "max_*: limits on top of the planner's own ending (0 = none); stop: a callable given a dict (generation, "
        "evaluations, seconds, best_fitness, best_success) after each generation, True ends the run with status "
        "'stopped'.");

  py::class_<Evolved>(m, "Evolved", "A planner evolved by evoprog.evolve; pass it as planner= to evoprog.plan.")
      .def_property_readonly("genome", [](const Evolved& e) { return e.file.genome; })
      .def_property_readonly("genome_hex", [](const Evolved& e) { return genome_to_hex(e.file.genome); })
      .def_property_readonly(
          "score", [](const Evolved& e) { return score_dict(e.file.rescored); },
          "Its score on fresh seeds (final_repeats runs per mission).")
      .def_property_readonly("evolution_score", [](const Evolved& e) { return score_dict(e.file.evolution); })
      .def_property_readonly("generations", [](const Evolved& e) { return e.file.generations; })
      .def_property_readonly("log",
                             [](const Evolved& e) {
                               py::list l;
                               for (const auto& r : e.log) l.append(record_dict(r));
                               return l;
                             })
      .def(
          "plan",
          [](const Evolved& e, const py::handle& scenario, std::uint64_t seed) {
            return plan_py(scenario, py::cast(e), seed, nullptr, 0, 0, 0.0, py::none());
          },
          py::arg("scenario") = py::none(), py::arg("seed") = 0,
          "Plans with the evolved planner, under the run limit and clock it was evolved with.")
      .def(
          "save", [](const Evolved& e, const py::object& path) { save_planner_file(e.file, fspath(path)); },
          py::arg("path"), "Writes planner.json (for `evoprog plan --planner-file`).")
      .def("explain", [](const Evolved& e) { return genome_explanation(e.file.genome); })
      .def("__repr__", [](const Evolved& e) {
        return "<evoprog.Evolved " + genome_to_hex(e.file.genome) + ": F_EP " + std::to_string(e.file.rescored.f_ep) +
               ", success " + std::to_string(e.file.rescored.success) + ">";
      });

  m.def("evolve", &evolve_py, py::arg("scenarios") = py::none(), py::kw_only(), py::arg("budget_s") = 0.0,
        py::arg("generations") = py::none(), py::arg("seed") = 1, py::arg("threads") = 0, py::arg("cluster") = 20,
        py::arg("repeats") = 2, py::arg("expected_time_s") = 0.01, py::arg("onboard") = "ga", py::arg("time") = "model",
        py::arg("missions") = 1, py::arg("final_repeats") = 30, py::arg("final_candidates") = 16,
        py::arg("final_race") = 4, py::arg("final_race_repeats") = 100, py::arg("resample_top") = 4,
        py::arg("w1") = 0.9, py::arg("w2") = 0.1, py::arg("calibrate") = false, py::arg("model_rates") = py::none(),
        py::arg("progress") = py::none(),
        "The Evolutionary Programmer (paper section IV; as `evoprog evolve`): evolves the planner genome that suits "
        "the scenarios best. scenarios: None, a path or Scenario, or a list of them; generations: 30 by default, "
        "until budget_s when only budget_s is given; calibrate: measure this machine's rates of model time on the "
        "missions, and again when the generations end, keeping the faster machine's (as `evoprog evolve "
        "--calibrate`); model_rates: a rates file of `evoprog calibrate` or "
        "evoprog.calibrate to evolve under (as `--model-rates`); progress(record) is called "
        "after every generation with a dict (generation, best_f_ep, ...); returning False stops the evolution. "
        "Returns an Evolved.");

  m.def(
      "calibrate",
      [](const py::handle& scenarios, const py::object& output) {
        std::vector<std::shared_ptr<const CostModel>> costs;
        for (const auto& item : scenario_items(scenarios)) {
          if (item.is_none()) continue;  // the built-in default: calibrate() without missions
          std::optional<PyScenario> loaded;
          costs.push_back(scenario_arg(item, loaded).cost_model());
        }
        Calibration c;
        {
          py::gil_scoped_release release;
          c = calibrate(costs);
        }
        const RatesFile f{c.rates, c.scenarios, EVOPROG_VERSION};
        if (!output.is_none()) save_rates_file(f, fspath(output));
        py::dict d;
        d["evaluation_scale"] = c.rates.evaluation_scale;
        d["operator_scale"] = c.rates.operator_scale;
        d["call_scale"] = c.rates.call();
        d["scenarios"] = c.scenarios;
        return d;
      },
      py::arg("scenarios") = py::none(), py::kw_only(), py::arg("output") = py::none(),
      "This machine's rates of model time (as `evoprog calibrate`): planner runs of random genomes on the "
      "scenarios (None, a path or Scenario, or a list; None is the built-in default), about a second. Returns "
      "a dict of the scales; output: also write them as a rates file for evolve(model_rates=...).");

  m.def("bench", &bench_py, py::arg("suite"), py::kw_only(), py::arg("runs") = 0, py::arg("anytime_runs") = 0,
        py::arg("budget_s") = 0.0, py::arg("seed") = 1, py::arg("threads") = 0, py::arg("output") = "bench-results",
        py::arg("planners") = std::vector<std::string>{}, py::arg("data") = py::none(), py::arg("quick") = false,
        py::arg("view") = false, py::arg("evolve_missions") = 1, py::arg("resume") = false,
        py::arg("progress") = py::none(),
        "The paper's experiments at equal budgets (as `evoprog bench SUITE`; docs/bench.md): suite is density, "
        "terrain, missions, comparison or all; writes report.md, runs.csv, the figures and EP's planner files into "
        "output/SUITE/. runs (100), anytime_runs (= runs) and budget_s (EP's evolution per map, 60) take their "
        "defaults at 0, or quick's small sizes; planners: registry names or planner files (EP is always in); data: "
        "the folder holding paper/ ($EVOPROG_DATA or the repository's data/). progress(dict) is called at most "
        "twice a second; an exception it raises, or Ctrl-C, stops the suite and is raised (runs.csv keeps the runs "
        "done); resume=True continues such a suite in the same output. Returns a list of "
        "{suite, folder, files, runs}, runs a list of dicts (the rows of runs.csv, in part).");

  m.def("keep_freed_memory", &keep_freed_memory,
        "Keeps the heap memory a planner run frees for the next run (glibc: no trimming), for steady times when "
        "planning again and again; for the whole process. Returns False where it does nothing.");
  m.def("decode", &decode_py, py::arg("genome"), "Every slot of a genome: {token: meaning of its value}.");
  m.def(
      "explain", [](const py::handle& g) { return genome_explanation(genome_arg(g)); }, py::arg("genome"),
      "What `evoprog genome explain` prints.");
  m.def(
      "genome_hex", [](const py::handle& g) { return genome_to_hex(genome_arg(g)); }, py::arg("genome"));
  m.def(
      "planners",
      []() {
        py::list l;
        for (const auto& p : named_planners()) {
          const bool g = !p.is_peer() && encodable(p.spec);
          l.append(
              py::make_tuple(p.name, g ? py::object(py::int_(encode(p.spec))) : py::object(py::none()), p.description));
        }
        return l;
      },
      "The named planners as (name, genome or None, description).");

  // The benchmark reports' statistics (bench/stats.hpp, docs/bench.md), for
  // scripts that compare planners outside the suites.
  auto st =
      m.def_submodule("stats", "Success rates with Wilson intervals, quartiles, Mann-Whitney U and Fisher tests.");
  st.def(
      "wilson",
      [](int k, int n) {
        if (n < 0 || k < 0 || k > n)
          throw py::value_error(fmt::format("wilson: need 0 <= k <= n, got k={} n={}", k, n));
        const auto w = stats::wilson(k, n);
        return py::make_tuple(w.p, w.lo, w.hi);
      },
      py::arg("k"), py::arg("n"), "k successes of n: (rate, lower, upper) of the Wilson 95 % interval.");
  st.def(
      "quartiles",
      [](std::vector<double> x) {
        const auto q = stats::quartiles(std::move(x));
        return py::make_tuple(q.q1, q.median, q.q3);
      },
      py::arg("x"), "(q1, median, q3), type 7 interpolation; ValueError for an empty sample.");
  st.def("mann_whitney_p", &stats::mann_whitney_p, py::arg("a"), py::arg("b"),
         "Two-sided p of the Mann-Whitney U test (normal approximation, tie and continuity corrections).");
  st.def(
      "fisher_exact_p",
      [](int k1, int n1, int k2, int n2) {
        if (k1 < 0 || k1 > n1 || k2 < 0 || k2 > n2)
          throw py::value_error(fmt::format("fisher_exact_p: need 0 <= k <= n, got {}/{} and {}/{}", k1, n1, k2, n2));
        return stats::fisher_exact_p(k1, n1, k2, n2);
      },
      py::arg("k1"), py::arg("n1"), py::arg("k2"), py::arg("n2"),
      "Two-sided p of Fisher's exact test of k1/n1 against k2/n2.");
}
