// planner.json (format 1), see docs/formats.md.
#include "evoprog/report/planner_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {

using json = nlohmann::json;

std::string time_mode_name(TimeMode t) { return t == TimeMode::Model ? "model" : "measured"; }

TimeMode parse_time_mode(const std::string& text, const std::string& what) {
  if (text == "model") return TimeMode::Model;
  if (text == "measured") return TimeMode::Measured;
  throw ConfigError(fmt::format("{} {}: unknown time mode (use model or measured)", what, text));
}

json model_rates_to_json(const ModelRates& r) {
  return {{"evaluation_scale", r.evaluation_scale}, {"operator_scale", r.operator_scale}, {"call_scale", r.call()}};
}

json options_to_json(const ProgrammerOptions& o) {
  json j = {{"cluster", o.cluster},
            {"generations", o.generations},
            {"budget_s", o.budget_s},
            {"expected_time_s", o.expected_time_s},
            {"w1", o.w1},
            {"w2", o.w2},
            {"repeats", o.repeats},
            {"final_repeats", o.final_repeats},
            {"final_candidates", o.final_candidates},
            {"final_race", o.final_race},
            {"final_race_repeats", o.final_race_repeats},
            {"resample_top", o.resample_top},
            {"resample_rounds", o.resample_rounds},
            {"crossover_rate", o.crossover_rate},
            {"mutation_rate", o.mutation_rate},
            {"elites", o.elites},
            {"later_stage", o.later_stage},
            {"planner_max_evaluations", o.planner_limit.max_evaluations},
            {"planner_max_seconds", o.planner_limit.max_seconds},
            {"model_rates", model_rates_to_json(o.model_rates)}};
  // Written only when fields were held (`--fix`), so earlier files read the same.
  if (!o.fixed.empty()) j["fixed_fields"] = {genome_to_hex(o.fixed.mask), genome_to_hex(o.fixed.bits)};
  return j;
}

json score_to_json(const GenomeScore& s) {
  return {{"f_ep", s.f_ep},       {"fitness", s.fitness},     {"raw_fitness", s.raw_fitness}, {"time_s", s.time_s},
          {"success", s.success}, {"violation", s.violation}, {"evaluations", s.evaluations}, {"runs", s.runs}};
}

namespace {

// Reads typed fields of one JSON object; every error names the file and the
// field path ("FILE: scores.rescored.f_ep: ...").
class Reader {
 public:
  Reader(const json& j, std::string origin, std::string path)
      : j_(j), origin_(std::move(origin)), path_(std::move(path)) {
    if (!j_.is_object()) fail("", fmt::format("expected a JSON object, got {}", j_.dump()));
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", origin_, field(key), what));
  }
  std::string field(const std::string& key) const {
    if (path_.empty()) return key.empty() ? std::string("(top level)") : key;
    return key.empty() ? path_ : path_ + "." + key;
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  const json& at(const std::string& key) const {
    if (!j_.contains(key)) fail(key, "missing (required)");
    return j_.at(key);
  }
  Reader object(const std::string& key) const { return Reader(at(key), origin_, field(key)); }
  double number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number()) fail(key, fmt::format("expected a number, got {}", v.dump()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, fmt::format("{} is not finite", v.dump()));
    return d;
  }
  long integer(const std::string& key, long lo, long hi = std::numeric_limits<long>::max()) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail(key, fmt::format("expected an integer, got {}", v.dump()));
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      fail(key, fmt::format("{} is above {}", v.dump(), hi));
    const long x = v.get<long>();
    if (x < lo) fail(key, fmt::format("{} is below {}", x, lo));
    if (x > hi) fail(key, fmt::format("{} is above {}", x, hi));
    return x;
  }
  int small(const std::string& key, int lo) const {
    return static_cast<int>(integer(key, lo, std::numeric_limits<int>::max()));
  }
  std::uint64_t seed(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_unsigned()) fail(key, fmt::format("expected a non-negative integer, got {}", v.dump()));
    return v.get<std::uint64_t>();
  }
  std::string text(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail(key, fmt::format("expected a string, got {}", v.dump()));
    return v.get<std::string>();
  }
  std::uint64_t genome(const std::string& key) const {
    const std::string t = text(key);
    try {
      return parse_genome(t);
    } catch (const ConfigError& e) {
      fail(key, e.what());
    }
  }
  const std::string& origin() const { return origin_; }

 private:
  const json& j_;
  std::string origin_, path_;
};

/// The rates of model time (planner.json's options.model_rates, the rates file).
/// Files written before the model counted smoothers and threats (December
/// 2026) give seconds per waypoint and per gene, against the references of
/// that model (20 ns and 2 ns): read as the same scales.
ModelRates read_model_rates(const Reader& m) {
  ModelRates rates;
  const bool legacy = !m.has("evaluation_scale") && m.has("seconds_per_waypoint");
  const char* first = legacy ? "seconds_per_waypoint" : "evaluation_scale";
  const char* second = legacy ? "seconds_per_gene" : "operator_scale";
  const double a = m.number(first), b = m.number(second);
  if (!(a > 0) || !(b >= 0))
    m.fail(first,
           fmt::format("{} {} and {} {}: the first must be positive, the second not negative", first, a, second, b));
  rates.evaluation_scale = legacy ? a / 20e-9 : a;
  rates.operator_scale = legacy ? b / 2e-9 : b;
  // Files written before the fixed part had a scale of its own: that of the
  // rest of the evaluation (0), which is the model time they were evolved under.
  if (m.has("call_scale")) {
    const double c = m.number("call_scale");
    if (!(c > 0)) m.fail("call_scale", fmt::format("call_scale {}: must be positive", c));
    rates.call_scale = c;
  }
  return rates;
}

GenomeScore read_score(const Reader& r) {
  GenomeScore s;
  s.f_ep = r.number("f_ep");
  s.fitness = r.number("fitness");
  s.raw_fitness = r.number("raw_fitness");
  s.time_s = r.number("time_s");
  s.success = r.number("success");
  if (s.success < 0 || s.success > 1) r.fail("success", fmt::format("{} is not a share in [0, 1]", s.success));
  s.violation = r.number("violation");
  s.evaluations = r.integer("evaluations", 0);
  s.runs = r.small("runs", 0);
  return s;
}

ProgrammerOptions read_options(const Reader& r) {
  ProgrammerOptions o;
  o.cluster = r.small("cluster", 2);
  o.generations = r.small("generations", 0);
  o.budget_s = r.number("budget_s");
  o.expected_time_s = r.number("expected_time_s");
  if (!(o.expected_time_s > 0)) r.fail("expected_time_s", fmt::format("{} is not positive", o.expected_time_s));
  o.w1 = r.number("w1");
  o.w2 = r.number("w2");
  if (o.w1 < 0 || o.w2 < 0 || std::abs(o.w1 + o.w2 - 1) > 1e-9)
    r.fail("w2", fmt::format("W1 = {}, W2 = {}: they must be non-negative and sum to 1", o.w1, o.w2));
  o.repeats = r.small("repeats", 1);
  o.final_repeats = r.small("final_repeats", 0);
  o.final_candidates = r.small("final_candidates", 1);
  // Planner files written before the race (December 2026) had none.
  o.final_race = r.has("final_race") ? r.small("final_race", 0) : 0;
  o.final_race_repeats = r.has("final_race_repeats") ? r.small("final_race_repeats", 0) : 0;
  o.resample_top = r.small("resample_top", 0);
  o.resample_rounds = r.small("resample_rounds", 0);
  o.crossover_rate = r.number("crossover_rate");
  o.mutation_rate = r.number("mutation_rate");
  o.elites = r.small("elites", 0);
  o.later_stage = r.number("later_stage");
  o.planner_limit.max_evaluations = r.integer("planner_max_evaluations", 0);
  o.planner_limit.max_seconds = r.number("planner_max_seconds");
  if (r.has("fixed_fields")) {
    const json& f = r.at("fixed_fields");
    if (!f.is_array() || f.size() != 2 || !f[0].is_string() || !f[1].is_string())
      r.fail("fixed_fields", fmt::format("{} is not [mask, bits] as two genome hex strings", f.dump()));
    o.fixed.mask = parse_genome(f[0].get<std::string>());
    o.fixed.bits = parse_genome(f[1].get<std::string>()) & o.fixed.mask;
  }
  // Files written before the calibration have none: the reference rates.
  if (r.has("model_rates")) o.model_rates = read_model_rates(r.object("model_rates"));
  return o;
}

}  // namespace

json planner_file_to_json(const PlannerFile& p) {
  json slots = json::object();
  const auto& fields = genome_fields();
  for (std::size_t i = 0; i < fields.size(); ++i)
    slots[fields[i].token] = genome_value_names(i).at(field_value(p.genome, fields[i]));
  json scen = json::array();
  for (const auto& s : p.scenarios) scen.push_back({{"name", s.name}, {"source", s.source}});
  json onboard = {{"genome", genome_to_string(p.onboard)}, {"genome_hex", genome_to_hex(p.onboard)}};
  if (!p.onboard_name.empty()) onboard["name"] = p.onboard_name;
  json out = {{"format", 1},
              {"kind", "evoprog-planner"},
              {"name", p.name},
              {"genome", genome_to_string(p.genome)},
              {"genome_hex", genome_to_hex(p.genome)},
              {"slots", slots},
              {"scores", {{"evolution", score_to_json(p.evolution)}, {"rescored", score_to_json(p.rescored)}}},
              {"seeds", {{"master", p.master_seed}, {"rescore", p.rescore_seed}}},
              {"scenarios", scen},
              {"missions", p.missions},
              {"generations", p.generations},
              {"options", options_to_json(p.options)},
              {"onboard", onboard},
              {"time_mode", time_mode_name(p.options.time)},
              {"version", p.version}};
  if (p.interrupted) out["interrupted"] = true;
  return out;
}

PlannerFile planner_file_from_json(const json& j, const std::string& origin) {
  const Reader r(j, origin, "");
  const json& format = r.at("format");
  if (format != 1) r.fail("format", fmt::format("{} is not planner format 1", format.dump()));
  const std::string kind = r.text("kind");
  if (kind != "evoprog-planner") r.fail("kind", fmt::format("'{}' is not an evoprog planner (evoprog-planner)", kind));
  PlannerFile p;
  p.name = r.has("name") ? r.text("name") : "evolved";
  if (p.name.empty()) r.fail("name", "empty");
  p.genome = r.genome("genome");
  if (r.has("genome_hex")) {
    const std::uint64_t h = r.genome("genome_hex");
    if (h != p.genome)
      r.fail("genome_hex", fmt::format("{} does not match genome ({})", genome_to_hex(h), genome_to_hex(p.genome)));
  }
  const Reader scores = r.object("scores");
  p.evolution = read_score(scores.object("evolution"));
  p.rescored = read_score(scores.object("rescored"));
  const Reader seeds = r.object("seeds");
  p.master_seed = seeds.seed("master");
  p.rescore_seed = seeds.seed("rescore");
  const json& sc = r.at("scenarios");
  if (!sc.is_array()) r.fail("scenarios", fmt::format("expected a list, got {}", sc.dump()));
  for (std::size_t i = 0; i < sc.size(); ++i) {
    const Reader s(sc[i], origin, fmt::format("scenarios[{}]", i));
    p.scenarios.push_back({s.text("name"), s.text("source")});
  }
  p.missions = r.small("missions", 1);
  p.generations = r.small("generations", 0);
  p.options = read_options(r.object("options"));
  const Reader ob = r.object("onboard");
  p.onboard = ob.genome("genome");
  if (ob.has("name")) p.onboard_name = ob.text("name");
  p.options.onboard = p.onboard;
  p.options.seed = p.master_seed;
  const std::string tm = r.text("time_mode");
  if (tm != "model" && tm != "measured") r.fail("time_mode", fmt::format("'{}' is not model or measured", tm));
  p.options.time = tm == "model" ? TimeMode::Model : TimeMode::Measured;
  p.version = r.text("version");
  if (r.has("interrupted")) {
    const json& v = r.at("interrupted");
    if (!v.is_boolean()) r.fail("interrupted", fmt::format("expected true or false, got {}", v.dump()));
    p.interrupted = v.get<bool>();
  }
  return p;
}

void save_planner_file(const PlannerFile& p, const std::string& path) {
  write_file_atomic(path, planner_file_to_json(p).dump(2) + "\n");
}

PlannerFile load_planner_file(const std::string& path) {
  return planner_file_from_json(read_json_file(path, "planner file"), path);
}

json rates_file_to_json(const RatesFile& f) {
  json j = model_rates_to_json(f.rates);
  j["format"] = "evoprog-model-rates-1";
  j["scenarios"] = f.scenarios;
  j["version"] = f.version;
  return j;
}

RatesFile rates_file_from_json(const json& j, const std::string& origin) {
  const Reader r(j, origin, "");
  const json& format = r.at("format");
  if (format != "evoprog-model-rates-1")
    r.fail("format", fmt::format("{} is not \"evoprog-model-rates-1\" (a file of `evoprog calibrate`)", format.dump()));
  RatesFile f;
  f.rates = read_model_rates(r);
  if (r.has("scenarios")) {
    const json& s = r.at("scenarios");
    if (!s.is_array()) r.fail("scenarios", fmt::format("expected an array of names, got {}", s.dump()));
    for (const json& n : s) {
      if (!n.is_string()) r.fail("scenarios", fmt::format("expected a name, got {}", n.dump()));
      f.scenarios.push_back(n.get<std::string>());
    }
  }
  if (r.has("version")) f.version = r.text("version");
  return f;
}

void save_rates_file(const RatesFile& f, const std::string& path) {
  write_file_atomic(path, rates_file_to_json(f).dump(2) + "\n");
}

RatesFile load_rates_file(const std::string& path) {
  return rates_file_from_json(read_json_file(path, "rates file"), path);
}

}  // namespace evoprog
