// What calibrate() measures on each map (docs/speed.md "On a CPU without
// AVX-512"): one evaluation's wall time against its reference time (model
// time), and the operators' scale, calibrate({map}) called ROUNDS times on
// each map: by default the default scenario, the same without its threats,
// Cases 1-4 and five of the paper's maps. On the reference machine every
// ratio is about 1; where the ratios spread from map to map, this CPU prices
// the model's terms in other proportions than the reference.
//   build/bin/evoprog_eval_rates [ROUNDS=3] [MAP...]
// MAP: default, default-no-threats, case1..case4 or a paper map name
// (data/paper/MAP.json); e.g. `evoprog_eval_rates 15 density-more case1`.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "../maps.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace {

evoprog::Scenario map_named(const std::string& name) {
  using namespace evoprog;
  if (name == "default-no-threats") {
    Scenario s = default_scenario();
    s.radars.clear(), s.missiles.clear(), s.no_fly_zones.clear();
    s.name = name;
    return s;
  }
  return bench_maps::scenario_named(name);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace evoprog;
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> names(argv + std::min(argc, 2), argv + argc);
  if (names.empty())
    names = {"default",   "default-no-threats", "case1",          "case2",         "case3",   "case4",
             "terrain-1", "terrain-3",          "density-sparse", "density-dense", "random-1"};
  std::vector<std::shared_ptr<const CostModel>> maps;
  for (const auto& n : names)
    maps.push_back(make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(map_named(n)))));
  fmt::print("round,map,sites,zones,m,wall_ns,reference_ns,evaluation_scale,operator_scale,call_scale\n");
  for (int round = 0; round < rounds; ++round)
    for (const auto& cost : maps) {
      const Scenario& sc = cost->mission().scenario();
      const Calibration c = calibrate({cost});
      fmt::print("{},{},{},{},{},{:.1f},{:.1f},{:.3f},{:.3f},{:.3f}\n", round, sc.name,
                 sc.radars.size() + sc.missiles.size(), sc.no_fly_zones.size(), c.waypoints, c.evaluation_s * 1e9,
                 c.reference_evaluation_s * 1e9, c.rates.evaluation_scale, c.rates.operator_scale, c.rates.call());
      std::fflush(stdout);
    }
}
