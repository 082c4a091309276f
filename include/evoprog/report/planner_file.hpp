#pragma once
// The evolved planner file (planner.json, format 1; docs/formats.md): the
// genome the Evolutionary Programmer chose, its slots by name, its scores
// during the evolution and on fresh seeds, and everything needed to repeat the
// evolution (seeds, scenarios, missions, options, on-board genome, version).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "evoprog/programmer/programmer.hpp"

namespace evoprog {

/// One scenario an evolution ran on: its name and where it came from (a file,
/// or e.g. "preset dense seed 4", "built-in default").
struct ScenarioRef {
  std::string name;
  std::string source;
};

/// The contents of planner.json.
struct PlannerFile {
  std::string name = "evolved";    ///< the planner's name in plan results and maps
  std::uint64_t genome = 0;        ///< the evolved genome
  std::uint64_t onboard = 0;       ///< the on-board planner's genome the evolution started from
  std::string onboard_name;        ///< its registry name, "" when given as a genome
  GenomeScore evolution;           ///< its score during the evolution
  GenomeScore rescored;            ///< its score on fresh seeds (options.final_repeats runs per mission)
  std::uint64_t master_seed = 0;   ///< --seed
  std::uint64_t rescore_seed = 0;  ///< the seed base of the re-scoring
  std::vector<ScenarioRef> scenarios;
  int missions = 0;           ///< missions (start/goal pairs) over all scenarios
  int generations = 0;        ///< generations the evolution ran
  ProgrammerOptions options;  ///< seed, onboard and time are the fields above / time_mode
  std::string version;        ///< the evoprog version that wrote the file
  /// The evolution was interrupted (SIGINT/SIGTERM, issue 13): `genome` is the best
  /// of the last complete generation and `rescored` its evolution score (not re-scored).
  bool interrupted = false;
};

/// "model" or "measured".
std::string time_mode_name(TimeMode t);
/// Parses "model" or "measured"; throws ConfigError naming `what` and the text.
TimeMode parse_time_mode(const std::string& text, const std::string& what);

/// The options as JSON (every field of ProgrammerOptions but seed, onboard and time).
nlohmann::json options_to_json(const ProgrammerOptions& o);
nlohmann::json score_to_json(const GenomeScore& s);

nlohmann::json planner_file_to_json(const PlannerFile& p);
/// Reads planner.json content; `origin` names the file in errors, which have
/// the form "FILE: FIELD: what is wrong".
PlannerFile planner_file_from_json(const nlohmann::json& j, const std::string& origin);
/// Atomic write (temporary file + rename).
void save_planner_file(const PlannerFile& p, const std::string& path);
/// Throws InputError naming the file (and the field) when it cannot be read.
PlannerFile load_planner_file(const std::string& path);

/// {evaluation_scale, operator_scale, call_scale} (call_scale written as ModelRates::call()).
nlohmann::json model_rates_to_json(const ModelRates& r);

/// A machine's rates of model time as `evoprog calibrate` writes them
/// (docs/formats.md "Rates file"), for `evolve --model-rates`: an evolution on
/// one machine for the planner's time on another, and the same genome from
/// the same seed and rates.
struct RatesFile {
  ModelRates rates;
  std::vector<std::string> scenarios;  ///< the scenarios calibrate() timed
  std::string version;                 ///< the evoprog version that wrote the file
};
nlohmann::json rates_file_to_json(const RatesFile& f);
/// Errors have the form "FILE: FIELD: what is wrong".
RatesFile rates_file_from_json(const nlohmann::json& j, const std::string& origin);
/// Atomic write (temporary file + rename).
void save_rates_file(const RatesFile& f, const std::string& path);
/// Throws InputError naming the file (and the field) when it cannot be read.
RatesFile load_rates_file(const std::string& path);

}  // namespace evoprog
