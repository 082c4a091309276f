// irace over the 64-bit genome (docs/peers-ompl-irace.md): the parameter file,
// the target runner's cost, EP's run count, and the run of irace through Rscript.
#include "evoprog/tuning/irace.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {
namespace {

/// One irace parameter: a genome field (or End_param under one value of End).
struct IraceParam {
  std::string name;       ///< irace's name (R-safe: '#' becomes 'n')
  std::size_t field;      ///< index into genome_fields()
  std::string condition;  ///< "" = always active
};

std::string in_values(const std::string& name, std::initializer_list<int> v) {
  std::string s = name + " %in% c(";
  bool first = true;
  for (int x : v) s += fmt::format("{}\"{}\"", first ? "" : ", ", x), first = false;
  return s + ")";
}

/// The parameters in genome order, with the conditions under which a field matters.
const std::vector<IraceParam>& irace_params() {
  static const std::vector<IraceParam> list = [] {
    std::vector<IraceParam> l;
    const auto& fields = genome_fields();
    const std::string several_pops = in_values("nP", {1, 2, 3});
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::string tok = fields[i].token;
      std::string name = tok;
      if (!name.empty() && name[0] == '#') name = "n" + name.substr(1);
      if (tok == "End_param") {
        // Its meaning changes with End: generations or a time, one parameter each.
        l.push_back({"End_gen", i, in_values("End", {0})});
        l.push_back({"End_time", i, in_values("End", {1})});
        continue;
      }
      std::string cond;
      if (tok == "Di" || tok == "Mgrt" || tok == "Case2") cond = several_pops;
      if (tok == "Case2_param") cond = in_values("Case2", {1, 2, 3});
      if (tok == "Case1_param") cond = in_values("Case1", {1, 2, 3});
      if (tok == "Case3") cond = in_values("Case1", {1, 2, 3}) + " | " + in_values("Case2", {2});
      if (tok == "Explore_param" || tok == "Infer") cond = in_values("Explore", {0, 1, 2, 3, 4, 5, 6});
      l.push_back({name, i, cond});
    }
    return l;
  }();
  return list;
}

bool active(const IraceParam& p, std::uint64_t g) {
  if (p.condition.empty()) return true;
  const auto& f = genome_fields();
  const auto value_of = [&](const char* token) {
    for (const auto& x : f)
      if (std::string(x.token) == token) return static_cast<int>(field_value(g, x));
    return -1;
  };
  const int pops = value_of("#P"), case1 = value_of("Case1"), case2 = value_of("Case2");
  const int explore = value_of("Explore"), end = value_of("End");
  const std::string tok = f[p.field].token;
  if (p.name == "End_gen") return end == 0;
  if (p.name == "End_time") return end == 1;
  if (tok == "Di" || tok == "Mgrt" || tok == "Case2") return pops != 0;
  if (tok == "Case2_param") return pops != 0 && case2 != 0;
  if (tok == "Case1_param") return case1 != 0;
  if (tok == "Case3") return case1 != 0 || (pops != 0 && case2 == 2);
  if (tok == "Explore_param" || tok == "Infer") return explore != 7;
  return true;
}

std::string quote(const std::string& s) {
  if (s.find('\'') != std::string::npos)
    throw ConfigError(fmt::format("tune: the path '{}' holds a quote, which the target runner cannot pass", s));
  return "'" + s + "'";
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw InputError(fmt::format("{}: cannot write", p.string()));
}

int run_shell(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return st == -1 ? -1 : (WIFEXITED(st) ? WEXITSTATUS(st) : 128);
}

}  // namespace

std::string irace_parameter_file() {
  std::string s =
      "# The 64-bit planner genome (docs/genome.md) as irace parameters: one categorical\n"
      "# parameter per field, value = the field's value; conditions where a field matters\n"
      "# only under another (docs/peers-ompl-irace.md). Written by evoprog tune.\n";
  const auto& fields = genome_fields();
  for (const IraceParam& p : irace_params()) {
    std::string values;
    for (int v = 0; v < (1 << fields[p.field].bits); ++v) values += fmt::format("{}{}", v ? ", " : "", v);
    s += fmt::format("{:<14} \"{}=\" c ({})", p.name, p.name, values);
    if (!p.condition.empty()) s += " | " + p.condition;
    s += "\n";
  }
  return s;
}

std::uint64_t genome_from_irace(const std::vector<std::string>& args) {
  const auto& fields = genome_fields();
  std::uint64_t g = 0;
  for (const std::string& a : args) {
    const auto eq = a.find('=');
    const std::string name = a.substr(0, eq == std::string::npos ? 0 : eq);
    const auto it =
        std::find_if(irace_params().begin(), irace_params().end(), [&](const IraceParam& p) { return p.name == name; });
    if (eq == std::string::npos || it == irace_params().end())
      throw ConfigError(fmt::format("irace configuration: '{}' is not NAME=VALUE of a genome field", a));
    const GenomeField& f = fields[it->field];
    unsigned v = 0;
    try {
      std::size_t used = 0;
      const unsigned long x = std::stoul(a.substr(eq + 1), &used);
      if (used != a.size() - eq - 1 || x >= (1UL << f.bits)) throw std::out_of_range("value");
      v = static_cast<unsigned>(x);
    } catch (const std::exception&) {
      throw ConfigError(fmt::format("irace configuration: '{}': {} takes 0..{}", a, name, (1 << f.bits) - 1));
    }
    const int shift = 64 - f.first_bit - f.bits;
    g &= ~(((std::uint64_t{1} << f.bits) - 1) << shift);
    g |= static_cast<std::uint64_t>(v) << shift;
  }
  return g;
}

std::string irace_configuration(std::uint64_t genome) {
  std::string head, row;
  for (const IraceParam& p : irace_params()) {
    if (!head.empty()) head += ' ', row += ' ';
    head += p.name;
    row += active(p, genome) ? std::to_string(field_value(genome, genome_fields()[p.field])) : std::string("NA");
  }
  head += '\n', row += '\n';
  return head + row;
}

double irace_run_cost(std::uint64_t genome, const std::string& scenario_file, std::uint64_t seed,
                      const ProgrammerOptions& opt) {
  auto sc = std::make_shared<const Scenario>(load_scenario(scenario_file));
  const auto cost = make_cost_model(std::make_shared<const Mission>(sc));
  const RunOutcome r = run_genome(genome, cost, 0, seed, 0, opt);
  const GenomeScore s = aggregate_runs({r}, opt);
  return opt.w1 * s.fitness + opt.w2 * s.time_s / opt.expected_time_s;
}

long ep_planner_runs(const std::string& checkpoint_file, const ProgrammerOptions& opt, int missions) {
  const nlohmann::json j = read_json_file(checkpoint_file, "EP checkpoint");
  long runs = 0, genomes = 0;
  try {
    if (j.value("kind", "") != "evoprog-checkpoint") throw InputError("not an evoprog checkpoint");
    for (const auto& [g, s] : j.at("cache").items()) runs += s.at("runs").get<long>(), ++genomes;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: cache: {}", checkpoint_file, e.what()));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", checkpoint_file, e.what()));
  }
  const long finalists = std::min<long>(opt.final_candidates, genomes);
  const long racers = std::min<long>(opt.final_race, finalists) >= 2 ? std::min<long>(opt.final_race, finalists) : 0;
  const long race = race_repeats_per_mission(opt, missions);
  return runs + (finalists * opt.final_repeats + racers * race) * std::max(1, missions);
}

bool irace_available(const std::string& rscript, std::string* why) {
  if (run_shell(fmt::format("command -v {} >/dev/null 2>&1", quote(rscript))) != 0) {
    if (why) *why = fmt::format("{} not found (R is not installed: apt-get install r-base-core r-cran-irace)", rscript);
    return false;
  }
  if (run_shell(fmt::format("{} -e 'quit(status = if (requireNamespace(\"irace\", quietly = TRUE)) 0 else 3)' "
                            ">/dev/null 2>&1",
                            quote(rscript))) != 0) {
    if (why) *why = "the R package irace is not installed (apt-get install r-cran-irace)";
    return false;
  }
  return true;
}

TuneResult tune_with_irace(const TuneOptions& o) {
  namespace fs = std::filesystem;
  std::string why;
  if (!irace_available(o.rscript, &why)) throw ConfigError("tune: " + why);
  if (o.scenarios.empty()) throw ConfigError("tune: no scenario");
  if (o.max_experiments <= 0) throw ConfigError(fmt::format("tune: --runs {}: must be > 0", o.max_experiments));
  if (o.cli.empty() || !fs::exists(o.cli))
    throw ConfigError(fmt::format("tune: evoprog executable '{}' not found", o.cli));
  const fs::path dir = fs::absolute(o.work_dir.empty() ? fs::path("irace-work") : fs::path(o.work_dir));
  fs::create_directories(dir);

  std::string instances;
  std::vector<std::shared_ptr<const CostModel>> missions;
  std::vector<ScenarioRef> refs;
  for (const std::string& f : o.scenarios) {
    auto sc = std::make_shared<const Scenario>(load_scenario(f));
    missions.push_back(make_cost_model(std::make_shared<const Mission>(sc)));
    refs.push_back({sc->name, f});
    const std::string abs = fs::absolute(f).string();
    if (abs.find_first_of(" \t'\"") != std::string::npos)
      throw ConfigError(fmt::format("tune: scenario path '{}' holds a space or quote, which irace cannot pass", abs));
    instances += abs + "\n";
  }
  const ProgrammerOptions& ep = o.ep;
  const StopCondition lim = run_limit(ep);
  write_text(dir / "instances.txt", instances);
  write_text(dir / "parameters.txt", irace_parameter_file());
  // irace starts from the on-board GA, as EP's cluster does.
  const std::uint64_t onboard = ep.onboard != 0 ? ep.onboard : encode(find_planner("ga").spec);
  write_text(dir / "configurations.txt", irace_configuration(onboard));
  write_text(dir / "target-runner",
             fmt::format("#!/bin/sh\n"
                         "# irace target runner written by evoprog tune: one run of a configuration,\n"
                         "# scored as EP scores a run (evoprog tune-run). Arguments: configuration id,\n"
                         "# instance id, seed, instance, NAME=VALUE...\n"
                         "shift 2\n"
                         "exec {} tune-run --expected-time {} --w1 {} --w2 {} --time {} --max-evaluations {} "
                         "--max-seconds {} \"$@\"\n",
                         quote(fs::absolute(o.cli).string()), ep.expected_time_s, ep.w1, ep.w2, time_mode_name(ep.time),
                         lim.max_evaluations, lim.max_seconds));
  fs::permissions(dir / "target-runner", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec,
                  fs::perm_options::replace);
  // Small budgets: one race (with 33 parameters irace's default iterations need 728 runs or more).
  const bool small = o.max_experiments < 1000;
  write_text(dir / "scenario.txt",
             fmt::format("targetRunner = \"{0}/target-runner\"\n"
                         "parameterFile = \"{0}/parameters.txt\"\n"
                         "configurationsFile = \"{0}/configurations.txt\"\n"
                         "trainInstancesDir = \"\"\n"
                         "trainInstancesFile = \"{0}/instances.txt\"\n"
                         "execDir = \"{0}\"\n"
                         "logFile = \"{0}/irace.Rdata\"\n"
                         "maxExperiments = {1}\n"
                         "seed = {2}\n"
                         "parallel = {3}\n"
                         "deterministic = 0\n"
                         "digits = 8\n"
                         "{4}",
                         dir.string(), o.max_experiments, o.seed % 2147483647ULL, std::max(1, o.parallel),
                         small ? "nbIterations = 1\nfirstTest = 2\nmu = 2\n" : ""));
  write_text(dir / "run-irace.R",
             "# Runs irace on scenario.txt and writes the best configuration to best.txt.\n"
             "suppressPackageStartupMessages(library(irace))\n"
             "scenario <- readScenario(filename = \"scenario.txt\", scenario = defaultScenario())\n"
             "parameters <- readParameters(file = scenario$parameterFile)\n"
             "elites <- irace(scenario = scenario, parameters = parameters)\n"
             "load(scenario$logFile)\n"
             "exps <- iraceResults$experiments\n"
             "best <- elites[1, , drop = FALSE]\n"
             "costs <- exps[, as.character(best$.ID.)]\n"
             "costs <- costs[!is.na(costs)]\n"
             "conf <- removeConfigurationsMetaData(best)\n"
             "args <- c()\n"
             "for (n in names(conf)) if (!is.na(conf[[n]])) args <- c(args, paste0(n, \"=\", conf[[n]]))\n"
             "cat(\"experiments\", sum(!is.na(exps)), \"\\n\", file = \"best.txt\")\n"
             "cat(\"cost\", format(mean(costs), digits = 17), \"\\n\", file = \"best.txt\", append = TRUE)\n"
             "cat(\"runs\", length(costs), \"\\n\", file = \"best.txt\", append = TRUE)\n"
             "cat(\"config\", args, \"\\n\", file = \"best.txt\", append = TRUE)\n");
  fs::remove(dir / "best.txt");
  const int rc =
      run_shell(fmt::format("cd {} && {} run-irace.R > irace.out 2>&1", quote(dir.string()), quote(o.rscript)));
  std::ifstream in(dir / "best.txt");
  if (rc != 0 || !in)
    throw InputError(
        fmt::format("tune: irace failed (exit {}); its output is in {}", rc, (dir / "irace.out").string()));

  TuneResult r;
  std::string line;
  std::vector<std::string> config;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "experiments") ls >> r.experiments;
    if (key == "cost") ls >> r.mean_cost;
    if (key == "runs") ls >> r.elite_runs;
    if (key == "config")
      for (std::string a; ls >> a;) config.push_back(a);
  }
  r.genome = genome_from_irace(config);

  // The planner file, as EP writes one: re-scored on fresh seeds, with EP's options
  // (so that `plan --planner-file` runs it under the same run limit and clock).
  PlannerFile& pf = r.file;
  pf.name = "irace";
  pf.genome = r.genome;
  pf.onboard = onboard;
  pf.onboard_name = ep.onboard == 0 || ep.onboard == encode(find_planner("ga").spec) ? "ga" : "";
  pf.evolution.runs = r.elite_runs;
  pf.evolution.f_ep = r.mean_cost > 0 ? 1.0 / r.mean_cost : 0.0;
  pf.master_seed = o.seed;
  pf.rescore_seed = derive_seed(o.seed, {0x46524553ULL});
  pf.rescored = score_genome(r.genome, missions, pf.rescore_seed, ep.final_repeats, ep);
  pf.scenarios = refs;
  pf.missions = static_cast<int>(missions.size());
  pf.generations = 0;
  pf.options = ep;
  pf.options.seed = o.seed;
  pf.options.onboard = onboard;
  pf.version = EVOPROG_VERSION;
  return r;
}

}  // namespace evoprog
