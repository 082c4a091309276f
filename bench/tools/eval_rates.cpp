// One evaluation's wall time against its reference time (model time) map by
// map (docs/speed.md "On a CPU without AVX-512"): decode + smooth + evaluate
// of 64 heuristic paths of the on-board GA's layout, the median of 7 blocks of
// 2,048 calls, as calibrate() times the default scenario, on the default
// scenario, the same without its threats, Cases 1-4 and five of the paper's
// maps. On the reference machine every ratio is about 1; where the ratios
// spread, this CPU prices the model's terms in other proportions than the
// reference, which the two scales of --calibrate cannot follow.
//   build/bin/evoprog_eval_rates [ROUNDS=3]
// With `calibrate [N=15]`: N calls of calibrate() on density-more and on
// case1, one CSV row each, to see how much its scales move on this machine.
//   build/bin/evoprog_eval_rates calibrate [N=15]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"
#include "evoprog/search/problem.hpp"

int main(int argc, char** argv) {
  using namespace evoprog;
  if (argc > 1 && std::string(argv[1]) == "calibrate") {
    const int n = argc > 2 ? std::max(1, std::atoi(argv[2])) : 15;
    fmt::print("map,call,evaluation_scale,operator_scale\n");
    for (Scenario s : {load_scenario(fmt::format("{}/data/paper/density-more.json", EVOPROG_SOURCE_DIR)),
                       generate_preset("case1", 1)}) {
      const auto cost = make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(s)));
      for (int i = 0; i < n; ++i) {
        const Calibration c = calibrate({cost});
        fmt::print("{},{},{:.3f},{:.3f}\n", s.name, i, c.rates.evaluation_scale, c.rates.operator_scale);
        std::fflush(stdout);
      }
    }
    return 0;
  }
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<Scenario> maps{default_scenario()};
  Scenario free = default_scenario();
  free.radars.clear(), free.missiles.clear(), free.no_fly_zones.clear();
  free.name = "default-no-threats";
  maps.push_back(free);
  for (const char* c : {"case1", "case2", "case3", "case4"}) maps.push_back(generate_preset(c, 1));
  for (const char* m : {"terrain-1", "terrain-3", "density-sparse", "density-dense", "random-1"})
    maps.push_back(load_scenario(fmt::format("{}/data/paper/{}.json", EVOPROG_SOURCE_DIR, m)));
  fmt::print("round,map,sites,zones,m,threat_pairs,wall_ns,reference_ns,ratio\n");
  const PlannerSpec ga = onboard_ga_spec();
  for (int round = 0; round < rounds; ++round)
    for (const Scenario& sc : maps) {
      const auto cost = make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(sc)));
      const Mission& ms = cost->mission();
      const Problem pb(cost, control_point_count(ga, ms.length() / ms.unit()), ga.smoother);
      Rng rng(derive_seed(1, {0x43414C49ULL}));  // calibrate()'s paths
      std::vector<std::vector<double>> genes(64);
      for (auto& g : genes) heuristic_individual(pb, rng, g);
      Problem::Workspace ws;
      Evaluation e;
      constexpr int kBlock = 2048, kBlocks = 7;
      std::vector<double> blocks;
      for (int b = 0; b < kBlocks; ++b) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < kBlock; ++i) pb.evaluate(genes[static_cast<std::size_t>(i) % genes.size()], ws, e);
        blocks.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kBlock);
      }
      std::sort(blocks.begin(), blocks.end());
      const double calls = static_cast<double>(kBlock) * kBlocks;
      const double reference = pb.reference_evaluation_s() + pb.reference_work_s(ws.work) / calls;
      const double wall = blocks[blocks.size() / 2];
      fmt::print("{},{},{},{},{},{:.1f},{:.1f},{:.1f},{:.3f}\n", round, sc.name, sc.radars.size() + sc.missiles.size(),
                 sc.no_fly_zones.size(), pb.layout().m, static_cast<double>(ws.work.threat_pairs) / calls, wall * 1e9,
                 reference * 1e9, wall / reference);
      std::fflush(stdout);
    }
}
