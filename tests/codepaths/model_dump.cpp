// Prints every field of many evaluations, in hexadecimal floating point, so
// that builds of the hot loops for different instruction sets can be compared
// bit for bit (tests/codepaths/compare.sh). The paths: heuristic and uniformly
// random genomes of 3, 14 and 40 control points through each smoother, on the
// default scenario, every preset and the paper's maps.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"
#include "evoprog/search/problem.hpp"

int main(int argc, char** argv) {
  using namespace evoprog;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  std::vector<Scenario> scenarios{default_scenario()};
  for (const auto& p : presets()) scenarios.push_back(generate_preset(p.name, 3));
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(argv[1]) / "paper"))
    if (e.path().extension() == ".json") scenarios.push_back(load_scenario(e.path().string()));
  for (const auto& sc : scenarios) {
    auto cost =
        std::make_shared<const PaperCost>(std::make_shared<const Mission>(std::make_shared<const Scenario>(sc)));
    for (int kind = 0; kind < 4; ++kind)
      for (int n : {3, 14, 40}) {
        const Problem problem(cost, n, static_cast<SmootherKind>(kind));
        Rng rng(static_cast<std::uint64_t>(11 + n + kind));
        std::mt19937_64 uniform(static_cast<std::uint64_t>(7 * n + kind));
        Problem::Workspace ws;
        for (int i = 0; i < 40; ++i) {
          std::vector<double> genes;
          heuristic_individual(problem, rng, genes);
          if (i % 2)
            for (std::size_t j = 0; j < genes.size(); ++j)
              genes[j] =
                  std::uniform_real_distribution<double>(problem.layout().lo[j], problem.layout().hi[j])(uniform);
          Evaluation e;
          problem.evaluate(genes, ws, e);
          std::printf("%a %a %a %a %a %a %a %a %a %a %a %d %d\n", e.f.length, e.f.altitude, e.f.radar, e.f.missile,
                      e.f.turning, e.fitness, e.g.climb, e.g.glide, e.g.min_height, e.g.no_fly, e.g.range,
                      e.no_fly_segments, e.success ? 1 : 0);
        }
      }
  }
  return 0;
}
