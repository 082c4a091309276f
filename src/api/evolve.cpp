// One whole evolution (include/evoprog/api/evolve.hpp): what the CLI's
// `evolve` and `adapt` do beyond flags and printing.
#include "evoprog/api/evolve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {

namespace {

using json = nlohmann::json;

/// "A-B" or "A": an inclusive range of seeds.
std::pair<std::uint64_t, std::uint64_t> parse_seed_range(const std::string& text) {
  const auto bad = [&]() {
    return ConfigError(fmt::format("--preset-seeds {}: not a seed range (use A-B, e.g. 1-50, or one seed)", text));
  };
  const auto number = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19) throw bad();
    return static_cast<std::uint64_t>(std::stoull(s));
  };
  const auto dash = text.find('-');
  const std::uint64_t a = number(text.substr(0, dash));
  const std::uint64_t b = dash == std::string::npos ? a : number(text.substr(dash + 1));
  if (b < a || b - a >= 100000) throw bad();
  return {a, b};
}

double wall_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// Reads one checkpoint file into `prog` after checking its settings.
void load_checkpoint(Programmer& prog, const std::string& path, const json& settings) {
  const json j = read_json_file(path, "checkpoint (--resume)");
  if (!j.is_object() || !j.contains("settings") || !j["settings"].is_object())
    throw InputError(fmt::format("{}: settings: missing (not a checkpoint written by evoprog evolve)", path));
  for (const auto& [key, now] : settings.items()) {
    const json& then = j["settings"].contains(key) ? j["settings"][key] : json();
    if (then != now)
      throw ConfigError(fmt::format("--resume: checkpoint {} was written with other settings: {} is {} there, {} now",
                                    path, key, then.dump(), now.dump()));
  }
  try {
    prog.load_state(j.dump());
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("--resume: checkpoint {}: {}", path, e.what()));
  }
}

}  // namespace

EvolveMissions build_missions(const std::vector<std::string>& files, const std::vector<std::string>& presets,
                              const std::string& preset_seeds, int missions_per_scenario, std::uint64_t seed) {
  EvolveMissions m;
  for (const auto& f : files) {
    m.scenarios.push_back(std::make_shared<const Scenario>(load_scenario(f)));
    m.refs.push_back({m.scenarios.back()->name, f});
  }
  if (!presets.empty()) {
    const auto [lo, hi] = parse_seed_range(preset_seeds.empty() ? "1" : preset_seeds);
    for (const std::string& preset : presets)
      for (std::uint64_t s = lo; s <= hi; ++s) {
        m.scenarios.push_back(std::make_shared<const Scenario>(generate_preset(preset, s)));
        m.refs.push_back({m.scenarios.back()->name, fmt::format("preset {} seed {}", preset, s)});
      }
  } else if (!preset_seeds.empty()) {
    throw ConfigError(fmt::format("--preset-seeds {}: give --preset NAME too", preset_seeds));
  }
  if (m.scenarios.empty()) {
    m.scenarios.push_back(std::make_shared<const Scenario>(default_scenario()));
    m.refs.push_back({m.scenarios.back()->name, "built-in default"});
  }
  for (std::size_t i = 0; i < m.scenarios.size(); ++i) {
    const auto& s = m.scenarios[i];
    m.costs.push_back(make_cost_model(std::make_shared<const Mission>(s)));
    for (int k = 1; k < missions_per_scenario; ++k) {
      const auto [start, goal] = random_start_goal(
          *s, derive_seed(seed, {0x4D495353ULL, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(k)}));
      m.costs.push_back(make_cost_model(std::make_shared<const Mission>(s, start, goal)));
    }
  }
  return m;
}

json checkpoint_settings(const EvolveMissions& m, const ProgrammerOptions& o) {
  json sc = json::array();
  for (const auto& r : m.refs) sc.push_back({{"name", r.name}, {"source", r.source}});
  return {{"scenarios", sc},
          {"missions", m.costs.size()},
          {"w1", o.w1},
          {"w2", o.w2},
          {"expected_time_s", o.expected_time_s},
          {"time_mode", time_mode_name(o.time)},
          {"crossover_rate", o.crossover_rate},
          {"mutation_rate", o.mutation_rate},
          {"elites", o.elites},
          {"later_stage", o.later_stage}};
}

std::string previous_checkpoint(const std::string& path) { return path + ".1"; }

void write_checkpoint(const Programmer& prog, const std::string& path, const json& settings) {
  json j = parse_json_text(prog.save_state(), "checkpoint");
  j["settings"] = settings;
  std::error_code ec;
  // The last checkpoint becomes the previous one; a failed rename keeps it where it was.
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::rename(path, previous_checkpoint(path), ec);
  write_file_atomic(path, j.dump());
}

std::string resume_checkpoint(Programmer& prog, const std::string& path, const json& settings, std::string& note) {
  note.clear();
  std::error_code ec;
  const std::string prev = previous_checkpoint(path);
  try {
    load_checkpoint(prog, path, settings);
    return path;
  } catch (const InputError& e) {
    // Missing, truncated or corrupted: the previous good one, if there is one.
    if (!std::filesystem::exists(prev, ec)) throw;
    try {
      load_checkpoint(prog, prev, settings);
    } catch (const InputError& e2) {
      throw InputError(fmt::format("{}; the previous checkpoint is refused too: {}", e.what(), e2.what()));
    }
    note = fmt::format("{} is refused ({}); resumed from the previous checkpoint {}", path, e.what(), prev);
    return prev;
  }
}

Onboard resolve_onboard(const std::string& text, const std::string& flag) {
  if (looks_like_genome(text)) return {parse_genome(text), ""};
  const NamedPlanner& np = find_planner(text);
  if (!encodable(np.spec))
    throw ConfigError(
        fmt::format("{} {}: this planner uses an operator outside the genome; give a planner "
                    "the genome expresses or a genome",
                    flag, text));
  return {encode(np.spec), np.name};
}

EvolutionRun run_as_evolved(std::uint64_t genome, const std::shared_ptr<const CostModel>& cost,
                            const ProgrammerOptions& o) {
  EvolutionRun r;
  r.seed = job_seed(derive_seed(o.seed, {0x53494E47ULL}), genome, 0, 0);
  const GenomePlanner planner(genome_to_hex(genome), decode(genome), run_limit(o), run_clock(o), o.model_rates);
  r.outcome = planner.plan(cost, r.seed, PlanBudget{});
  r.time_s = o.time == TimeMode::Model ? r.outcome.model_s : r.outcome.wall_s;
  return r;
}

Evolved evolve(const EvolveRequest& req, EvolveObserver& observer) {
  const ProgrammerOptions& opt = req.options;
  const bool lead = req.cluster.rank == 0;
  const json settings = checkpoint_settings(req.missions, opt);
  auto evaluator = make_cluster_evaluator(req.missions.costs, opt, req.threads, req.cluster);
  Programmer prog(opt, *evaluator);
  if (req.cancel) prog.set_cancel(req.cancel);
  Evolved out;
  if (req.resume) {
    std::string note;
    out.resumed_from = resume_checkpoint(prog, req.checkpoint, settings, note);
    observer.resumed(out.resumed_from, prog.generation(), note);
  }
  const bool checkpoints = lead && !req.checkpoint.empty();
  prog.run([&](const GenerationRecord& r) {
    observer.generation(r);
    if (checkpoints && r.generation % req.checkpoint_every == 0) write_checkpoint(prog, req.checkpoint, settings);
  });
  out.interrupted = prog.interrupted();
  out.has_result = prog.started();
  if (!out.has_result) return out;
  // The state of the last complete generation (also when interrupted).
  if (checkpoints) write_checkpoint(prog, req.checkpoint, settings);

  PlannerFile& pf = out.planner;
  pf.onboard = opt.onboard;
  pf.onboard_name = req.onboard_name;
  pf.master_seed = opt.seed;
  pf.rescore_seed = prog.rescore_seed();
  pf.scenarios = req.missions.refs;
  pf.missions = static_cast<int>(req.missions.costs.size());
  pf.options = opt;
  pf.version = EVOPROG_VERSION;
  if (!out.interrupted && req.calibration && req.recalibrate && req.cluster.size == 1) {
    // The second calibration, with the evaluator's threads idle (EvolveRequest::recalibrate).
    const double t0 = wall_s();
    observer.phase("recalibrating", 0, 1, 0);
    out.recalibration = req.recalibrate();
    observer.phase("recalibrating", 1, 1, wall_s() - t0);
    out.recalibrated = faster_machine(*out.recalibration, *req.calibration);
    if (out.recalibrated) prog.set_model_rates(out.recalibration->rates);
    pf.options.model_rates = prog.options().model_rates;
  }
  if (!out.interrupted) {
    // The result, robust against luck: the best genomes of the evolution are
    // re-scored on fresh seeds and the best of them is reported (collective).
    const double t0 = wall_s();
    const auto [best, rescored] = prog.finalize(opt.final_candidates, opt.final_repeats, [&](int done, int total) {
      observer.phase("rescoring", done, total, wall_s() - t0);
    });
    if (req.rescore_onboard) out.onboard_rescored = prog.rescore(opt.onboard, opt.final_repeats);
    // A signal during the re-scoring: the batch is incomplete, the evolution's best is kept.
    out.interrupted = req.cancel != nullptr && evaluator->agree(req.cancel->load());
    if (!out.interrupted) {
      pf.genome = best;
      pf.rescored = rescored;
    }
  }
  if (out.interrupted) {
    pf.genome = prog.best();
    pf.rescored = prog.best_score();
    pf.interrupted = true;
  }
  pf.evolution = prog.score_of(pf.genome);
  pf.generations = prog.generation();
  out.log = prog.log();
  out.evaluations = prog.evaluations();
  return out;
}

}  // namespace evoprog
