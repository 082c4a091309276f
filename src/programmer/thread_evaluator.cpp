// Parallel scoring of genomes on one machine with oneTBB. Each genome's score
// is computed independently and written to its own slot, so the result does
// not depend on the number of threads or the scheduling (in Model time).
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "evoprog/programmer/programmer.hpp"

namespace evoprog {
namespace {

class ThreadEvaluator final : public GenomeEvaluator {
 public:
  ThreadEvaluator(std::vector<std::shared_ptr<const CostModel>> m, ProgrammerOptions o, int threads)
      : missions_(std::move(m)), opt_(o), arena_(threads > 0 ? threads : tbb::task_arena::automatic) {}
  using GenomeEvaluator::evaluate;
  void evaluate(const std::vector<std::uint64_t>& g, const std::vector<std::uint64_t>& seeds, int repeats,
                std::vector<GenomeScore>& out) override {
    // One job per (genome, mission, repetition), the largest first, so that a
    // few heavy genomes do not leave a core idle at the end of the batch; each
    // result goes to its own slot and is aggregated in a fixed order.
    const int missions = static_cast<int>(missions_.size());
    const std::size_t per = static_cast<std::size_t>(missions) * static_cast<std::size_t>(repeats);
    std::vector<std::size_t> order(g.size() * per);
    for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
    std::vector<double> cost(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) cost[i] = estimated_cost(g[i]);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cost[a / per] > cost[b / per]; });
    std::vector<RunOutcome> runs(order.size());
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, order.size(), 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t q = range.begin(); q != range.end(); ++q) {
              if (cancel_requested()) continue;  // interrupted: the batch is discarded
              const std::size_t j = order[q], i = j / per, rest = j % per;
              const int k = static_cast<int>(rest / static_cast<std::size_t>(repeats));
              const int r = static_cast<int>(rest % static_cast<std::size_t>(repeats));
              runs[j] = run_genome(g[i], missions_[k], k, seeds.at(i), r, opt_);
            }
          },
          tbb::simple_partitioner());
    });
    out.assign(g.size(), GenomeScore{});
    for (std::size_t i = 0; i < g.size(); ++i)
      out[i] = aggregate_runs(std::vector<RunOutcome>(runs.begin() + static_cast<long>(i * per),
                                                      runs.begin() + static_cast<long>((i + 1) * per)),
                              opt_);
  }
  std::string name() const override { return "threads"; }
  void set_model_rates(const ModelRates& rates) override { opt_.model_rates = rates; }

 private:
  std::vector<std::shared_ptr<const CostModel>> missions_;
  ProgrammerOptions opt_;
  tbb::task_arena arena_;
};

}  // namespace

std::unique_ptr<GenomeEvaluator> make_thread_evaluator(std::vector<std::shared_ptr<const CostModel>> missions,
                                                       ProgrammerOptions opt, int threads) {
  return std::make_unique<ThreadEvaluator>(std::move(missions), opt, threads);
}

}  // namespace evoprog
