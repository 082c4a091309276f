// Wall time against model time (issue 10, "Wall time = model time"): random
// genomes on case1..case4 and the paper's maps (data/paper/*.json), each run
// under the model clock to 10 ms of model time; the wall median over the model
// median per genome and map. Counters: the worst and median ratio and the share
// within 20 %; the label names the worst genome. /calibrated:0 at the
// reference rates, /calibrated:1 at this machine's (calibrate() on the
// default scenario), /calibrated:2 at each map's (calibrate({map}), as
// `evolve --calibrate` gives a planner evolved for that map). EVOPROG_WALL_GENOMES (200 by default) sets the genomes;
// EVOPROG_WALL_ROWS=FILE writes every row as CSV (genome, map, wall, model,
// ratio, evaluations, probe), to compare sweeps genome by genome. Run on a
// quiet machine:
//   build/bench/evoprog_bench --benchmark_filter=WallVsModel
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "evoprog/bench/latency.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"
#include "maps.hpp"

namespace {

using namespace evoprog;

std::vector<std::pair<std::string, std::shared_ptr<const CostModel>>> sweep_missions() {
  std::vector<std::pair<std::string, std::shared_ptr<const CostModel>>> out;
  for (const auto& name : bench_maps::sweep_map_names()) {
    auto sc = std::make_shared<const Scenario>(bench_maps::scenario_named(name));
    out.emplace_back(sc->name, make_cost_model(std::make_shared<const Mission>(sc)));
  }
  return out;
}

/// The share of ratios within 20 % of 1.
double share_within_20pct(const std::vector<double>& ratios) {
  const auto near = [](double x) { return x <= 1.2 && x >= 1 / 1.2; };
  return static_cast<double>(std::count_if(ratios.begin(), ratios.end(), near)) /
         static_cast<double>(std::max<std::size_t>(1, ratios.size()));
}

/// The sweep at the reference rates (state.range(0) = 0), at this machine's
/// measured by calibrate() on the default scenario before it (1), or at the
/// rates calibrate({map}) measures on each map (2: what `evolve --calibrate`
/// gives a planner evolved there; the maps one after the other).
void BM_WallVsModel(benchmark::State& state) {
  keep_freed_memory();  // as the CLI does (docs/speed.md "Where the deadline's tail came from")
  WallModelOptions opt;
  if (const char* g = std::getenv("EVOPROG_WALL_GENOMES")) opt.genomes = std::max(1, std::atoi(g));
  const auto missions = sweep_missions();
  std::vector<WallModelRow> rows;
  if (state.range(0) == 1) {
    opt.rates = calibrate().rates;
    state.counters["evaluation_scale"] = opt.rates.evaluation_scale;
    state.counters["operator_scale"] = opt.rates.operator_scale;
    state.counters["call_scale"] = opt.rates.call();
  }
  for (auto _ : state) {
    if (state.range(0) == 2) {
      rows.clear();
      for (const auto& mission : missions) {
        WallModelOptions one = opt;
        one.rates = calibrate({mission.second}).rates;
        const auto r = wall_model_sweep({mission}, one);
        rows.insert(rows.end(), r.begin(), r.end());
      }
    } else {
      rows = wall_model_sweep(missions, opt);
    }
  }
  if (const char* f = std::getenv("EVOPROG_WALL_ROWS")) {
    std::string csv = "genome,map,wall_s,model_s,ratio,evaluations,probe_ratio\n";
    for (const auto& r : rows)
      csv += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", genome_to_hex(r.genome), r.scenario,
                         r.wall_median_s, r.model_median_s, r.ratio, r.mean_evaluations, r.probe_ratio);
    write_file_atomic(f, csv);
  }
  std::vector<double> ratios;
  const WallModelRow* worst = nullptr;
  for (const auto& r : rows) {
    ratios.push_back(r.ratio);
    if (!worst || r.ratio > worst->ratio) worst = &r;
  }
  state.counters["worst_ratio"] = worst ? worst->ratio : 0;
  state.counters["median_ratio"] = percentile(ratios, 0.5);
  state.counters["p90_ratio"] = percentile(ratios, 0.9);
  state.counters["within_20pct"] = share_within_20pct(ratios);
  // The same with the machine's drift taken out (WallModelRow::probe_ratio).
  const std::vector<double> corrected = drift_corrected_ratios(rows);
  state.counters["drift_corrected_within_20pct"] = share_within_20pct(corrected);
  state.counters["drift_corrected_worst"] =
      corrected.empty() ? 0 : *std::max_element(corrected.begin(), corrected.end());
  // How much the machine's speed moved during the sweep: p90 over p10 of the probes.
  std::vector<double> probes;
  for (const auto& r : rows) probes.push_back(r.probe_ratio);
  state.counters["probe_p90_over_p10"] = percentile(probes, 0.9) / std::max(percentile(probes, 0.1), 1e-12);
  // Which speed mode the machine was in: the on-board GA's own wall/model
  // (about 0.83 in the fast mode of the project's VM, docs/speed.md).
  state.counters["probe_median"] = percentile(probes, 0.5);
  if (worst)
    state.SetLabel(fmt::format("worst {} on {}: wall {:.2f} ms, model {:.2f} ms", genome_to_hex(worst->genome),
                               worst->scenario, worst->wall_median_s * 1e3, worst->model_median_s * 1e3));
}
BENCHMARK(BM_WallVsModel)->Arg(0)->Arg(1)->Arg(2)->ArgName("calibrated")->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
