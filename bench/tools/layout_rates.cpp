// One evaluation's wall time against its reference (model) time for every
// smoother and control-point rule of the genome (#CP, Cv) on each map of the
// wall-versus-model sweep (docs/speed.md "The evaluation's rates fitted to
// planner runs"): 32 random and 32 heuristic paths evaluated in turn, repeated
// to about 2 ms, the median of 5 rounds after one warm-up; one CSV row per
// map, smoother, rule and kind of path with the parts of its reference time
// and its threat pairs and radar terms per evaluation. Where the ratio wall /
// reference moves with the smoother, m or the map, the model prices that part
// in other proportions than this CPU. scripts/fit-evaluation-rates.py takes
// the on-board GA's row on the default scenario for its scale and checks the
// rates it fits on the heuristic rows.
//   build/bin/evoprog_layout_rates [MAP...] > layouts.csv
// MAP: default, case1..case4 or a paper map name (data/paper/MAP.json); by
// default Cases 1-4 and every paper map.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "../maps.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/path/smoother.hpp"
#include "evoprog/search/problem.hpp"

int main(int argc, char** argv) {
  using namespace evoprog;
  using Clock = std::chrono::steady_clock;
  keep_freed_memory();
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.empty()) names = bench_maps::sweep_map_names();
  fmt::print(
      "map,sites,zones,smoother,per,n,m,kind,wall_ns,reference_ns,ratio,call_ns,smooth_ns,cost_ns,threat_pairs,"
      "radar_terms\n");
  for (const auto& name : names) {
    const Scenario sc = bench_maps::scenario_named(name);
    const auto cost = make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(sc)));
    const double d = cost->mission().length() / cost->mission().unit();
    for (const SmootherKind kind :
         {SmootherKind::Bezier, SmootherKind::BSpline, SmootherKind::Rts, SmootherKind::TangentCircle})
      for (const int per : {10, 5, 2, 1}) {
        const int n = static_cast<int>(d / per) + 2;  // genome.md, #CP
        const Problem problem(cost, n, kind);
        for (const bool heuristic : {false, true}) {
          constexpr int kPaths = 32;
          Rng rng(derive_seed(7, {static_cast<std::uint64_t>(per), static_cast<std::uint64_t>(kind)}));
          std::vector<std::vector<double>> pop(kPaths);
          for (auto& g : pop) {
            if (heuristic) {
              heuristic_individual(problem, rng, g);
            } else {
              g.resize(problem.layout().lo.size());
              for (std::size_t k = 0; k < g.size(); ++k)
                g[k] = rng.uniform(problem.layout().lo[k], problem.layout().hi[k]);
            }
          }
          Problem::Workspace ws;
          Evaluation e;
          // Repeats so that one round takes about 2 ms.
          const int repeats = std::max(1, static_cast<int>(2e-3 / (problem.reference_evaluation_s() * kPaths)));
          std::vector<double> walls, refs;
          PathWork work;
          for (int round = 0; round < 6; ++round) {
            ws.work = {};
            const auto t0 = Clock::now();
            for (int r = 0; r < repeats; ++r)
              for (const auto& g : pop) problem.evaluate(g, ws, e);
            const double w = std::chrono::duration<double>(Clock::now() - t0).count();
            const double evals = static_cast<double>(repeats) * kPaths;
            if (round == 0) continue;  // warm-up
            walls.push_back(w / evals);
            refs.push_back(problem.reference_evaluation_s() + problem.reference_work_s(ws.work) / evals);
            work = ws.work;
          }
          std::sort(walls.begin(), walls.end());
          const double wall = walls[walls.size() / 2], ref = refs.back();
          const double evals = static_cast<double>(repeats) * kPaths;
          const int m = problem.layout().m;
          fmt::print("{},{},{},{},{},{},{},{},{:.1f},{:.1f},{:.3f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f}\n", sc.name,
                     sc.radars.size() + sc.missiles.size(), sc.no_fly_zones.size(), to_string(kind), per,
                     problem.layout().n, m, heuristic ? "heuristic" : "random", wall * 1e9, ref * 1e9, wall / ref,
                     problem.reference_call_s() * 1e9, reference_smooth_s(kind, problem.layout().n + 2, m) * 1e9,
                     cost->reference_evaluation_s(m) * 1e9, static_cast<double>(work.threat_pairs) / evals,
                     static_cast<double>(work.radar_terms) / evals);
        }
      }
    std::fflush(stdout);
  }
}
