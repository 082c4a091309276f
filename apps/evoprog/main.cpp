// evoprog: the command line. A thin layer over the library: parse, call, print.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "evoprog/api/plan.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/map.hpp"
#include "evoprog/report/plan_io.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/report/view.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace ev = evoprog;

namespace {

std::shared_ptr<const ev::Scenario> scenario_or_default(const std::string& path) {
  if (path.empty()) return std::make_shared<const ev::Scenario>(ev::default_scenario());
  return std::make_shared<const ev::Scenario>(ev::load_scenario(path));
}

}  // namespace

namespace evoprog::cli {

void guarded(const std::function<int()>& body) {
  int rc = 0;
  try {
    rc = body();
  } catch (const InputError& e) {
    fmt::print(stderr, "evoprog: error: {}\n", e.what());
    rc = 1;
  } catch (const Error& e) {
    fmt::print(stderr, "evoprog: error: {}\n", e.what());
    rc = 2;
  }
  if (rc != 0) throw CLI::RuntimeError(rc);
}

std::string rates_text(const ModelRates& r) {
  return fmt::format("evaluations x{:.2f} (their fixed part x{:.2f}), operators x{:.2f} of the reference",
                     r.evaluation_scale, r.call(), r.operator_scale);
}

void check_output_folder(const std::string& path, const char* flag) {
  if (path.empty()) return;
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw ev::InputError(fmt::format("{} {}: folder '{}' does not exist", flag, path, dir.string()));
}

void make_output_folder(const std::string& dir, const char* flag) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw ev::InputError(fmt::format("{} {}: cannot create the folder ({})", flag, dir,
                                     ec ? ec.message() : std::string("a file is in the way")));
}

void check_view_extension(const std::string& path, const char* flag) {
  if (path.empty()) return;
  const auto ext = std::filesystem::path(path).extension().string();
  if (ext != ".html") throw ev::InputError(fmt::format("{} {}: unknown view format '{}' (use .html)", flag, path, ext));
}

void check_image_extension(const std::string& path, const char* flag, const char* what) {
  if (path.empty()) return;
  const auto ext = std::filesystem::path(path).extension().string();
  if (ext != ".svg" && ext != ".png")
    throw ev::InputError(fmt::format("{} {}: unknown {} format '{}' (use .svg or .png)", flag, path, what, ext));
}

std::string describe(const ev::Scenario& s) {
  return fmt::format("{} ({:g} x {:g}, {} radars, {} missile sites, {} no-fly zones)", s.name,
                     s.bounds.x1 - s.bounds.x0, s.bounds.y1 - s.bounds.y0, s.radars.size(), s.missiles.size(),
                     s.no_fly_zones.size());
}

}  // namespace evoprog::cli

namespace {

using ev::cli::check_output_folder;
using ev::cli::describe;

void check_map_extension(const std::string& path, const char* flag) {
  ev::cli::check_image_extension(path, flag, "map");
}

struct PlanArgs {
  std::string scenario, planner = "ga", genome, planner_file, output, map, view, deadline;
  std::uint64_t seed = 1;
  double seconds = 0;                     // --seconds: an ending override of that running time (0 = the planner's own)
  std::optional<double> stop_at_fitness;  // --stop-at-fitness F
  bool stop_on_success = false;
  bool quiet = false;
};

int cmd_plan(const PlanArgs& a) {
  check_output_folder(a.output, "--output");
  check_output_folder(a.map, "--map");
  check_map_extension(a.map, "--map");
  check_output_folder(a.view, "--view");
  ev::cli::check_view_extension(a.view, "--view");
  ev::PlanRequest req;
  if (!a.planner_file.empty())
    req.planner.planner_file = a.planner_file;
  else if (!a.genome.empty())
    req.planner.genome = ev::parse_genome(a.genome);
  else
    req.planner.name = a.planner;
  auto scenario = scenario_or_default(a.scenario);
  req.scenario = scenario;
  req.seed = a.seed;
  if (a.seconds > 0) req.budget.ending = ev::EndingOverride{.kind = ev::EndKind::Time, .seconds = a.seconds};
  if (!a.deadline.empty()) req.budget.deadline_s = ev::cli::parse_duration(a.deadline, "--deadline");
  // Targets that end the run early (planner/stop.hpp): the first one met ends it, with status "target".
  if (a.stop_on_success) req.budget.stop = req.budget.stop || ev::StopRule::success();
  if (a.stop_at_fitness && !std::isfinite(*a.stop_at_fitness))
    throw ev::ConfigError(fmt::format("--stop-at-fitness {}: must be a finite number", *a.stop_at_fitness));
  if (a.stop_at_fitness) req.budget.stop = req.budget.stop || ev::StopRule::fitness_at_most(*a.stop_at_fitness);
  const ev::PlanResult r = ev::plan(req);
  const std::string& name = r.planner_name;
  const std::string& genome = r.genome;
  if (!a.output.empty()) ev::save_plan(r, a.output);
  if (!a.map.empty()) ev::render_map(*scenario, {{name, r.waypoints}}, {}, a.map);
  if (!a.view.empty()) ev::write_view(*scenario, {{name, r.waypoints, r.eval}}, {}, a.view);

  if (!a.quiet) {
    const auto& f = r.eval.f;
    const auto& g = r.eval.g;
    fmt::print("scenario     {}\n", describe(*scenario));
    fmt::print("planner      {}{}\n", name,
               genome.empty() ? "" : "  genome " + ev::genome_to_hex(ev::parse_genome(genome)));
    fmt::print("fitness      {:.4f}  (length {:.3f}, altitude {:.3f}, radar {:.3f}, missile {:.3f}, turning {:.3f})\n",
               r.eval.fitness, f.length, f.altitude, f.radar, f.missile, f.turning);
    fmt::print("constraints  climb {:.3g}, glide {:.3g}, min height {:.3g}, no-fly {:g}, range {:g}\n", g.climb,
               g.glide, g.min_height, g.no_fly, g.range);
    fmt::print("success      {}  (segments crossing a no-fly zone: {})\n", r.eval.success ? "yes" : "no",
               r.eval.no_fly_segments);
    fmt::print("time         {:.2f} ms wall, {:.2f} ms model, {} evaluations, {} generations ({}), seed {}\n",
               r.time_s * 1e3, r.model_time_s * 1e3, r.evaluations, r.generations, r.status, a.seed);
    std::string wrote;
    for (const auto* file : {&a.output, &a.map, &a.view})
      if (!file->empty()) wrote += (wrote.empty() ? "" : ", ") + *file;
    if (!wrote.empty()) fmt::print("wrote        {}\n", wrote);
  }
  return 0;
}

int cmd_scenario(const std::string& preset, std::uint64_t seed, const std::string& output, bool list) {
  if (list) {
    for (const auto& p : ev::presets()) fmt::print("{:<14} {}\n", p.name, p.description);
    return 0;
  }
  if (preset.empty()) throw ev::ConfigError("scenario: give --preset NAME (see evoprog scenario --list)");
  check_output_folder(output, "--output");
  const ev::Scenario s = ev::generate_preset(preset, seed);
  if (output.empty()) {
    fmt::print("{}\n", ev::scenario_to_json(s).dump(1));
  } else {
    ev::save_scenario(s, output);
    fmt::print("wrote {}: {}\n", output, describe(s));
  }
  return 0;
}

int cmd_render(const std::string& scenario_path, const std::vector<std::string>& plans, const std::string& output,
               bool no_profile) {
  check_map_extension(output, "--output");
  check_output_folder(output, "--output");
  auto scenario = scenario_or_default(scenario_path);
  std::vector<ev::MapPath> paths;
  for (const auto& p : plans) {
    ev::PlanResult r = ev::load_plan(p);
    std::string label = r.planner_name.empty() ? std::filesystem::path(p).stem().string() : r.planner_name;
    if (plans.size() > 1) label += fmt::format(" ({})", std::filesystem::path(p).stem().string());
    paths.push_back({label, std::move(r.waypoints)});
  }
  ev::MapOptions opt;
  opt.profile = !no_profile;
  ev::render_map(*scenario, paths, opt, output);
  fmt::print("wrote {}\n", output);
  return 0;
}

// The 3-D view of a scenario with planned paths (docs/view.md).
int cmd_view(const std::string& scenario_path, const std::vector<std::string>& plans, const std::string& output,
             long max_triangles) {
  ev::cli::check_view_extension(output, "--output");
  check_output_folder(output, "--output");
  auto scenario = scenario_or_default(scenario_path);
  std::vector<ev::ViewPath> paths;
  for (const auto& p : plans) {
    ev::PlanResult r = ev::load_plan(p);
    std::string label = r.planner_name.empty() ? std::filesystem::path(p).stem().string() : r.planner_name;
    if (plans.size() > 1) label += fmt::format(" ({})", std::filesystem::path(p).stem().string());
    paths.push_back({label, std::move(r.waypoints), r.eval});
  }
  ev::ViewOptions opt;
  opt.max_triangles = max_triangles;
  ev::write_view(*scenario, paths, opt, output);
  fmt::print("wrote {}\n", output);
  return 0;
}

int cmd_planners() {
  for (const auto& p : ev::named_planners()) {
    const std::string g = p.is_peer()             ? "(peer)"
                          : ev::encodable(p.spec) ? ev::genome_to_hex(ev::encode(p.spec))
                                                  : "(outside the genome)";
    fmt::print("{:<17} {:<20} {}\n", p.name, g, p.description);
  }
  return 0;
}

int cmd_genome_explain(const std::string& text) {
  fmt::print("{}", ev::genome_explanation(ev::parse_genome(text)));
  return 0;
}

/// Initialises the cluster before anything else and finalises it on every way out of main.
struct ClusterGuard {
  ev::ClusterContext ctx;
  ClusterGuard(int& argc, char**& argv) : ctx(ev::cluster_init(argc, argv)) {}
  ~ClusterGuard() { ev::cluster_finalize(ctx); }
  ClusterGuard(const ClusterGuard&) = delete;
  ClusterGuard& operator=(const ClusterGuard&) = delete;
};

}  // namespace

int main(int argc, char** argv) {
  // Planner runs again and again (plan, bench, evolve): keep the heap they free (core/memory.hpp).
  evoprog::keep_freed_memory();
  const ClusterGuard cluster(argc, argv);
  const bool lead = cluster.ctx.rank == 0;
  CLI::App app{"evoprog: evolutionary path planners for UAVs, and the Evolutionary Programmer that writes them"};
  app.set_version_flag("--version", std::string("evoprog ") + EVOPROG_VERSION);
  app.require_subcommand(1);

  PlanArgs pa;
  auto* plan = app.add_subcommand("plan", "Plan a path on a scenario (the built-in default without SCENARIO)");
  plan->add_option("scenario", pa.scenario, "Scenario file (format 1)")->check(CLI::ExistingFile);
  auto* opt_planner =
      plan->add_option("--planner", pa.planner, "Named planner (see `evoprog planners`)")->capture_default_str();
  auto* opt_genome = plan->add_option("--genome", pa.genome, "64-bit planner genome: 64 characters of 0/1 or 0x + hex");
  auto* opt_pfile = plan->add_option("--planner-file", pa.planner_file, "Evolved planner file (planner.json)")
                        ->check(CLI::ExistingFile);
  opt_planner->excludes(opt_genome);
  opt_pfile->excludes(opt_planner)->excludes(opt_genome);
  plan->add_option("--seed", pa.seed, "Random seed (written into the output)")->capture_default_str();
  plan->add_option("-o,--output", pa.output, "Write the plan result (JSON, format 1) here");
  plan->add_option("--map", pa.map, "Draw the map (.svg or .png) here");
  plan->add_option("--view", pa.view, "Write the 3-D view (.html) here");
  plan->add_flag("-q,--quiet", pa.quiet, "Print nothing on success");
  plan->add_option("--seconds", pa.seconds, "Run for this long instead of the planner's own ending (equal-time runs)")
      ->check(CLI::PositiveNumber);
  plan->add_option("--deadline", pa.deadline,
                   "Hard wall-clock deadline (e.g. 20ms): the run stops there and returns its best path so far; "
                   "the only bound on a --genome");
  plan->add_flag("--stop-on-success", pa.stop_on_success,
                 "End the run at the first generation whose best path is a success (status 'target')");
  plan->add_option("--stop-at-fitness", pa.stop_at_fitness,
                   "End the run once the best path's fitness F is at most this (status 'target')");

  std::string preset, sc_out;
  std::uint64_t sc_seed = 1;
  bool sc_list = false;
  auto* scen = app.add_subcommand("scenario", "Generate a scenario from a preset of the paper");
  scen->add_option("--preset", preset, "Preset name (see --list)");
  scen->add_option("--seed", sc_seed, "Seed of the generator")->capture_default_str();
  scen->add_option("-o,--output", sc_out, "Write the scenario here (stdout without)");
  scen->add_flag("--list", sc_list, "List the presets");

  std::string r_scen, r_out;
  std::vector<std::string> r_plans;
  bool r_noprof = false;
  auto* render = app.add_subcommand("render", "Draw a scenario and planned paths (.svg or .png)");
  render->add_option("scenario", r_scen, "Scenario file (the built-in default without)")->check(CLI::ExistingFile);
  render->add_option("--plan", r_plans, "Plan result file(s) to draw")->check(CLI::ExistingFile);
  render->add_option("-o,--output", r_out, "Output file, .svg or .png")->required();
  render->add_flag("--no-profile", r_noprof, "Leave out the altitude profile");

  std::string v_scen, v_out;
  long v_tris = ev::ViewOptions{}.max_triangles;
  std::vector<std::string> v_plans;
  auto* view = app.add_subcommand("view", "Write a 3-D view of a scenario and planned paths (one .html file)");
  view->add_option("scenario", v_scen, "Scenario file (the built-in default without)")->check(CLI::ExistingFile);
  view->add_option("--plan", v_plans, "Plan result file(s) to show")->check(CLI::ExistingFile);
  view->add_option("-o,--output", v_out, "Output file, .html")->required();
  view->add_option("--max-triangles", v_tris, "Bound on the terrain mesh (every k-th grid point)")
      ->capture_default_str()
      ->check(CLI::Range(2L, 100'000'000L));

  ev::cli::EvolveArgs ea, aa;
  auto* evolve =
      app.add_subcommand("evolve", "Evolve the planner that suits the scenarios best (the Evolutionary Programmer)");
  ev::cli::add_evolution_flags(*evolve, ea, false);
  auto* adapt =
      app.add_subcommand("adapt", "Run the on-board planner, evolve a planner for the scenario, and compare the two");
  ev::cli::add_evolution_flags(*adapt, aa, true);

  const ev::cli::BenchCommand bench = ev::cli::add_bench(app);

  auto* planners = app.add_subcommand("planners", "List the named planners with their genomes");

  std::string g_text;
  auto* genome = app.add_subcommand("genome", "Work with 64-bit planner genomes");
  genome->require_subcommand(1);
  auto* explain = genome->add_subcommand("explain", "Print every slot of a genome by name");
  explain->add_option("genome", g_text, "64 characters of 0/1, or 0x + hex")->required();
  auto* reference = genome->add_subcommand("reference", "Print the genome reference (docs/genome.md)");

  // `bench spso` (apps/evoprog/bench_spso.cpp) joins the paper's suites.
  ev::cli::add_bench_spso(*bench.app);
  ev::cli::add_tune(app);
  ev::cli::add_bench_latency(*bench.app);
  ev::cli::add_calibrate(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (!lead) return e.get_exit_code();
    return app.exit(e);
  }
  try {
    if (*evolve) return ev::cli::cmd_evolve(ea, cluster.ctx, false);
    if (*adapt) return ev::cli::cmd_evolve(aa, cluster.ctx, true);
    if (*plan) return cmd_plan(pa);
    if (bench.chosen()) return bench.run();
    if (*scen) return cmd_scenario(preset, sc_seed, sc_out, sc_list);
    if (*render) return cmd_render(r_scen, r_plans, r_out, r_noprof);
    if (*view) return cmd_view(v_scen, v_plans, v_out, v_tris);
    if (*planners) return cmd_planners();
    if (*explain) return cmd_genome_explain(g_text);
    if (*reference) {
      fmt::print("{}", ev::genome_reference_markdown());
      return 0;
    }
  } catch (const ev::InputError& e) {
    if (lead) fmt::print(stderr, "evoprog: error: {}\n", e.what());
    return 1;
  } catch (const ev::Error& e) {
    if (lead) fmt::print(stderr, "evoprog: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "evoprog: internal error: {}\n", e.what());
    return 70;
  }
  return 0;
}
