// The data behind the rates of model time (docs/speed.md "Wall time against
// model time"): random genomes (draw 1 is BM_WallVsModel's) on Cases 1-4 and
// three of the paper's maps (with ALL, every one of them, as the sweep), each
// run under the model clock to 10 ms of model time, 3 seeds after one untimed
// run; one CSV row per run with its wall time and every count model time is
// made of. scripts/fit-model-time.py fits the operator rates to them,
// scripts/fit-evaluation-rates.py --runs the evaluation's (on another draw
// than the sweep's, which then checks them).
//   build/bin/evoprog_model_rows [GENOMES=160] [DRAW=1] [ALL] > rows.csv
//   build/bin/evoprog_model_rows 0xGENOME,0xGENOME,... [ALL] > rows.csv  (these genomes)
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "../maps.hpp"
#include "evoprog/bench/latency.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/path/smoother.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"

int main(int argc, char** argv) {
  using namespace evoprog;
  keep_freed_memory();  // as the CLI does
  // Either a list of genomes, or a count of random genomes and their draw.
  std::vector<std::uint64_t> listed;
  const bool listing = argc > 1 && std::string(argv[1]).starts_with("0x");
  if (listing) {
    const std::string list = argv[1];
    for (std::size_t at = 0; at < list.size();) {
      const std::size_t end = std::min(list.find(',', at), list.size());
      listed.push_back(parse_genome(list.substr(at, end - at)));
      at = end + 1;
    }
  }
  const int genomes = listing ? static_cast<int>(listed.size()) : argc > 1 ? std::max(1, std::atoi(argv[1])) : 160;
  const std::uint64_t draw = !listing && argc > 2 ? static_cast<std::uint64_t>(std::max(1, std::atoi(argv[2]))) : 1;
  const int all_at = listing ? 2 : 3;
  const bool all = argc > all_at && std::string(argv[all_at]) == "ALL";
  std::vector<std::shared_ptr<const CostModel>> maps;
  const auto add = [&maps](Scenario s) {
    maps.push_back(make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(std::move(s)))));
  };
  const std::vector<std::string> names =
      all ? bench_maps::sweep_map_names()
          : std::vector<std::string>{"case1", "case2", "case3", "case4", "terrain-1", "density-dense", "random-1"};
  for (const auto& name : names) add(bench_maps::scenario_named(name));
  fmt::print(
      "genome,map,seed,wall_s,model_s,evaluations,reference_evaluation_s,individuals,heuristic_genes,"
      "individual_s,antibody_pairs,pair_genes,clone_pairs,repair_genes,repair_moves,generations,threat_pairs,"
      "radar_terms,m,sites,zones,probe_ratio,n,smoother,operator_s,call_s,ranked,rank_s,sort\n");
  for (int g = 0; g < genomes; ++g) {
    const std::uint64_t genome = listing ? listed[static_cast<std::size_t>(g)] : wall_model_genome(draw, g);
    const PlannerSpec spec = decode(genome);
    const double probe = wall_model_probe();  // the machine's speed now (drift)
    for (const auto& cost : maps) {
      const Scenario& sc = cost->mission().scenario();
      for (std::uint64_t seed = 0; seed <= 3; ++seed) {
        const auto t0 = std::chrono::steady_clock::now();
        Planner p(spec, cost, 1000 + seed, ClockKind::Model, EndingOverride{EndKind::Time, 0, 0.01});
        p.run();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (seed == 0) continue;  // the untimed first run
        const ModelWork& w = p.model_work();
        fmt::print(
            "{},{},{},{:.6g},{:.6g},{},{:.6g},{},{},{:.6g},{},{},{},{},{},{},{},{},{},{},{},{:.6g},{},{},{:.6g},{:.6g},"
            "{},{:.6g},{}"
            "\n",
            genome_to_hex(genome), sc.name, seed, wall, p.model_time_s(), p.evaluations(),
            p.problem().reference_evaluation_s(), w.individuals, w.heuristic_genes, w.individual_s, w.antibody_pairs,
            w.pair_genes, w.clone_pairs, w.repair.genes, w.repair.moves, p.generation(), p.path_work().threat_pairs,
            p.path_work().radar_terms, p.problem().layout().m, sc.radars.size() + sc.missiles.size(),
            sc.no_fly_zones.size(), probe, p.problem().layout().n, to_string(p.problem().smoother().kind()),
            w.reference_s(), p.call_model_s(), w.ranked, w.rank_s, static_cast<int>(spec.sort));
      }
    }
    std::fflush(stdout);
  }
}
