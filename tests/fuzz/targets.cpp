// The fuzzed readers (tests/fuzz/targets.hpp): each entry point calls the
// library's reader exactly as the CLI does, on bytes instead of a user's file.
#include "targets.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/plan_io.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/scenario/dem.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

#ifndef EVOPROG_FUZZ_DEM_DIR
#define EVOPROG_FUZZ_DEM_DIR ""
#endif

namespace evoprog::fuzz {

namespace {

/// 256 x 256 cells: every corpus file and any small DEM fits.
constexpr std::size_t kFuzzDemCells = std::size_t{1} << 16;

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// The bytes in a file of the given extension (the DEM readers take a path);
/// in /dev/shm when it exists, so that the fuzzer does not wear the disk.
std::string scratch_file(const std::uint8_t* data, std::size_t size, const char* ext) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/evoprog-fuzz-" + std::to_string(getpid()) + ext;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write the scratch file " + path);
  return path;
}

/// The settings of the seed checkpoints in tests/fuzz/corpus/checkpoint (written by
/// `evoprog evolve --cluster 4 --generations 2 --repeats 1 --seed 1`, on-board ga).
Programmer& checkpoint_reader() {
  static const std::vector<std::shared_ptr<const CostModel>> missions = {std::make_shared<const PaperCost>(
      std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())))};
  static ProgrammerOptions opt = [] {
    ProgrammerOptions o;
    o.cluster = 4;
    o.generations = 2;
    o.repeats = 1;
    o.seed = 1;
    o.onboard = encode(find_planner("ga").spec);
    return o;
  }();
  static std::unique_ptr<GenomeEvaluator> eval = make_serial_evaluator(missions, opt);
  static Programmer prog(opt, *eval);
  return prog;
}

void read(const std::string& target, const std::uint8_t* data, std::size_t size) {
  if (target == "scenario") {
    const std::string origin = "fuzz.json";
    (void)scenario_from_json(parse_json_text(text_of(data, size), origin), origin, EVOPROG_FUZZ_DEM_DIR);
  } else if (target == "ascii_grid") {
    (void)load_dem(scratch_file(data, size, ".asc"), "fuzz: terrain.path");
  } else if (target == "geotiff") {
    // The one difference from the CLI's reader: rasters above kFuzzDemCells are
    // refused (the same check as kMaxDemCells'), because a mutated header that
    // declares millions of cells makes GDAL zero-fill up to 256 MiB per input
    // and holds the fuzzer at ~460 inputs/s (docs/robustness.md).
    (void)load_dem(scratch_file(data, size, ".tif"), "fuzz: terrain.path", false, kFuzzDemCells);
  } else if (target == "planner_file") {
    (void)planner_file_from_json(parse_json_text(text_of(data, size), "planner.json"), "planner.json");
  } else if (target == "rates_file") {
    (void)rates_file_from_json(parse_json_text(text_of(data, size), "rates.json"), "rates.json");
  } else if (target == "plan") {
    (void)plan_from_json(parse_json_text(text_of(data, size), "plan.json"), "plan.json");
  } else if (target == "checkpoint") {
    checkpoint_reader().load_state(text_of(data, size));
  } else if (target == "genome") {
    (void)parse_genome(text_of(data, size));
  } else {
    throw std::invalid_argument("unknown fuzz target " + target);
  }
}

}  // namespace

const std::vector<std::string>& target_names() {
  static const std::vector<std::string> names = {"scenario",   "ascii_grid", "geotiff",    "planner_file",
                                                 "rates_file", "plan",       "checkpoint", "genome"};
  return names;
}

bool read_input(const std::string& target, const std::uint8_t* data, std::size_t size) {
  try {
    read(target, data, size);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace evoprog::fuzz
