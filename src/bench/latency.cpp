// Latency of planners and the wall-versus-model sweep (include/evoprog/bench/latency.hpp).
#include "evoprog/bench/latency.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "evoprog/core/rng.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {

namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size()));
  const std::size_t k = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
  return values[std::min(k, values.size() - 1)];
}

LatencyReport measure_latency(const ResolvedPlanner& planner, const std::shared_ptr<const CostModel>& cost,
                              const LatencyOptions& options) {
  LatencyReport r;
  r.runs = std::max(0, options.runs);
  int successes = 0, strict = 0;
  double evaluations = 0, fitness = 0, success_fitness = 0;
  const std::string name = cost->mission().scenario().name;
  for (int w = 1; w <= options.warmup; ++w)
    (void)plan(planner, cost, name, options.first_seed - static_cast<std::uint64_t>(w), options.budget);
  for (int i = 0; i < r.runs; ++i) {
    const double c0 = thread_cpu_s();
    const PlanResult p = plan(planner, cost, name, options.first_seed + static_cast<std::uint64_t>(i), options.budget);
    r.cpu_s.push_back(thread_cpu_s() - c0);
    r.wall_s.push_back(p.time_s);
    r.model_s.push_back(p.model_time_s);
    r.fitness.push_back(p.eval.fitness);
    fitness += p.eval.fitness;
    if (p.eval.success) success_fitness += p.eval.fitness;
    successes += p.eval.success ? 1 : 0;
    strict += is_strict_success(p.eval) ? 1 : 0;
    if (!p.eval.success) {
      ++r.failures;
      const auto g = p.eval.g.as_array();
      for (std::size_t k = 0; k < g.size(); ++k) r.failed_by[k] += Constraints::is_violated(g[k]) ? 1 : 0;
    }
    evaluations += static_cast<double>(p.evaluations);
    if (p.status == to_string(PlanStatus::Deadline)) ++r.deadline_stops;
  }
  if (r.runs == 0) return r;
  r.wall_p50_s = percentile(r.wall_s, 0.5);
  r.wall_p90_s = percentile(r.wall_s, 0.9);
  r.wall_p99_s = percentile(r.wall_s, 0.99);
  r.wall_max_s = percentile(r.wall_s, 1);
  r.model_p50_s = percentile(r.model_s, 0.5);
  r.model_p90_s = percentile(r.model_s, 0.9);
  r.model_p99_s = percentile(r.model_s, 0.99);
  r.model_max_s = percentile(r.model_s, 1);
  r.cpu_p50_s = percentile(r.cpu_s, 0.5);
  r.cpu_p99_s = percentile(r.cpu_s, 0.99);
  r.success_rate = successes / static_cast<double>(r.runs);
  r.strict_success_rate = strict / static_cast<double>(r.runs);
  r.mean_evaluations = evaluations / r.runs;
  r.fitness_mean = fitness / r.runs;
  r.fitness_median = percentile(r.fitness, 0.5);
  r.success_fitness_mean = successes > 0 ? success_fitness / successes : 0.0;
  return r;
}

std::uint64_t wall_model_genome(std::uint64_t seed, int index) {
  Rng rng(derive_seed(seed, {0x57414C4CULL, static_cast<std::uint64_t>(index)}));
  return rng.next();
}

double wall_model_probe() {
  static const auto cost =
      make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
  const PlannerSpec ga = onboard_ga_spec();
  std::vector<double> ratios;
  for (std::uint64_t r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    Planner p(ga, cost, derive_seed(3, {r}), ClockKind::Model, EndingOverride{EndKind::Generations, 30, 0});
    p.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ratios.push_back(wall / std::max(p.model_time_s(), 1e-12));
  }
  return percentile(ratios, 0.5);
}

std::vector<double> drift_corrected_ratios(const std::vector<WallModelRow>& rows) {
  std::vector<double> probes;
  for (const auto& r : rows)
    if (r.probe_ratio > 0) probes.push_back(r.probe_ratio);
  const double typical = percentile(probes, 0.5);
  std::vector<double> out;
  for (const auto& r : rows) out.push_back(r.probe_ratio > 0 ? r.ratio * typical / r.probe_ratio : r.ratio);
  return out;
}

std::vector<WallModelRow> wall_model_sweep(
    const std::vector<std::pair<std::string, std::shared_ptr<const CostModel>>>& costs,
    const WallModelOptions& options) {
  std::vector<WallModelRow> rows;
  PlanBudget budget;
  budget.clock = ClockKind::Model;
  budget.ending = EndingOverride{EndKind::Time, 0, options.model_seconds};
  for (int g = 0; g < options.genomes; ++g) {
    const std::uint64_t genome = wall_model_genome(options.seed, g);
    // As resolve_planner gives a genome, under the sweep's model rates.
    const ResolvedPlanner planner{std::make_shared<const GenomePlanner>("genome", decode(genome), StopCondition{},
                                                                        ClockKind::Wall, options.rates),
                                  "genome", genome_to_string(genome)};
    const double probe = options.probe ? wall_model_probe() : 0;
    for (const auto& [name, cost] : costs) {
      LatencyOptions lo;
      lo.runs = options.runs;
      lo.first_seed = 1;
      lo.budget = budget;
      const LatencyReport lr = measure_latency(planner, cost, lo);
      WallModelRow row{genome, name, lr.wall_p50_s, lr.model_p50_s, 0, lr.mean_evaluations, probe};
      row.ratio = row.model_median_s > 0 ? row.wall_median_s / row.model_median_s : 0;
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace evoprog
