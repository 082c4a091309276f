// The planner pipeline (paper section III): sort, rank, elitism, selection,
// exploitation, exploration, evaluation, replacement, ending criteria, and the
// genome's "other operators" (section IV.A; docs/operators-other.md).
#include "evoprog/planner/engine.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "../operators/other_operators.hpp"
#include "evoprog/operators/init.hpp"

namespace evoprog {

bool better_path(const Evaluation& a, const Evaluation& b) {
  if (a.success != b.success) return a.success;
  if (!a.success) {
    const double va = a.g.total(), vb = b.g.total();
    if (va != vb) return va < vb;
  }
  return a.fitness < b.fitness;
}

/// The operators of the genome's ending criterion and "other operators" rows
/// that keep state, built only when their slot is on.
struct Planner::Slots {
  std::vector<detail::PrematurityState> premature;  // Case1, one per population
  std::optional<detail::Repairer> repair;           // Rpar
  std::optional<detail::Antibody> antibody;         // Anti
  std::optional<detail::Pfih> pfih;                 // PFIH
  int injection = 0;                                // Injc: individuals per generation
  int migrants = 0;                                 // Mgrt: individuals per migration
  double decay = 1;                                 // Decy
  Ranking post;                                     // ranking after replacement
  detail::MigrationScratch migration;               // Mgrt's orders and migrants
  std::vector<Population*> active;                  // populations still evolving
  std::vector<int> active_index;
};

Planner::Planner(const PlannerSpec& spec, std::shared_ptr<const CostModel> cost, std::uint64_t seed, ClockKind clock,
                 const std::optional<EndingOverride>& ending, const Deadline& deadline)
    : spec_(spec), seed_(seed), rng_(seed), clock_(clock), deadline_(deadline), slots_(std::make_unique<Slots>()) {
  const Mission& ms = cost->mission();
  const int n = control_point_count(spec_, ms.length() / ms.unit());
  problem_ = std::make_unique<Problem>(std::move(cost), n, spec_.smoother);
  work_.individual_s = reference_individual_s(spec_, problem_->layout().genes());
  work_.rank_s = reference_rank_s(spec_, problem_->layout().genes());
  sorter_ = make_sorter(spec_.sort, spec_.sort_param);
  selector_ = make_selector(spec_.selection, spec_.selection_param);
  explorer_ = spec_.explore == ExploreKind::None ? nullptr : make_explorer(spec_.explore, spec_.explore_param);
  const int size = population_size(spec_);
  scores_by_rank_ = rank_scores(spec_.rank, size);
  end_kind_ = ending ? ending->kind : spec_.end;
  if (end_kind_ == EndKind::Generations) {
    state_.horizon = ending ? std::max(1, ending->generations) : generation_limit(spec_);
  } else {
    time_limit_s_ = ending ? ending->seconds : time_limit_s(spec_);
    state_.horizon = 100;
  }
  const int pc = population_count(spec_);
  Slots& sl = *slots_;
  sl.premature.resize(pc);
  if (spec_.repair != RepairKind::None) sl.repair.emplace(spec_.repair);
  if (antibody_rate(spec_) > 0) sl.antibody.emplace(antibody_rate(spec_));
  if (spec_.pfih != 0) sl.pfih.emplace(spec_.pfih);
  sl.injection = detail::injection_count(injection_share(spec_), size);
  sl.migrants = detail::migrant_count(migration_rate(spec_), size);
  sl.decay = decay_factor(spec_);
  pop_status_.resize(pc);
  t0_ = std::chrono::steady_clock::now();
  deadline_.bind_model_clock([this] { return model_time_s(); });
  pops_.resize(pc);
  for (std::size_t j = 0; j < pops_.size(); ++j)
    exploiters_.push_back(make_exploiter(spec_.exploit, spec_.exploit_param));
  for (auto& pop : pops_) {
    pop.resize(size);
    for (auto& ind : pop) {
      if (deadline_.expired()) {
        // Past the deadline: the rest of the populations copy the first
        // individual, unevaluated, and the run ends before its first generation.
        ind.genes = pops_[0][0].genes;
        mark_skipped(ind.eval);
        continue;
      }
      heuristic_individual(*problem_, rng_, ind.genes);
      count_heuristic(1);
      evaluate(ind);
    }
    update_best(pop);
  }
}

Planner::~Planner() = default;

double Planner::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

double Planner::model_time_s() const {
  return rates_.model_s(evaluation_model_s(), call_model_s(), work_.reference_s());
}

double Planner::call_model_s() const { return static_cast<double>(state_.evaluations) * problem_->reference_call_s(); }

double Planner::evaluation_model_s() const {
  return static_cast<double>(state_.evaluations) * problem_->reference_evaluation_s() +
         problem_->reference_work_s(ws_.work);
}

double Planner::clock_s() const { return clock_ == ClockKind::Model ? model_time_s() : elapsed_s(); }

void Planner::evaluate(Individual& ind) {
  // The first evaluation always runs, so that a run always has a path to return.
  if (state_.evaluations > 0 && deadline_.poll()) {
    mark_skipped(ind.eval);
    return;
  }
  problem_->evaluate(ind.genes, ws_, ind.eval);
  ++state_.evaluations;
}

void Planner::update_best(std::span<const Individual> pop) {
  for (const auto& ind : pop)
    if (!is_skipped(ind.eval) && (!have_best_ || better_path(ind.eval, best_.eval))) {
      best_.genes = ind.genes;
      best_.eval = ind.eval;
      have_best_ = true;
    }
}

void Planner::evolve(Population& pop, int index) {
  Slots& sl = *slots_;
  // MAPS: each population sees its own progress schedule (docs/operators-other.md).
  RunState local;
  const bool maps = spec_.division == Division::Maps && pops_.size() > 1;
  if (maps) {
    local = state_;
    local.progress = detail::maps_progress(state_.progress, index, static_cast<int>(pops_.size()));
  }
  const RunState& st = maps ? local : state_;
  // Each population has its own exploiter: operators with run state (JADE's
  // archive and adaptive F/CR, PSO's draws) must not mix populations.
  Exploiter& exploiter = *exploiters_[index];
  const detail::Evaluator eval{*problem_, ws_, state_.evaluations, &deadline_};
  const detail::Better better{*sorter_, st};

  // The hard deadline is read between operators, and every few evaluations
  // (evaluate, Evaluator): once it has passed the generation stops where it
  // is, and the children evaluated so far still count for the best path.
  std::size_t nc = 0;  // children this generation (set after exploitation)
  const auto cut = [this, &nc](bool children) {
    if (!deadline_.check()) return false;
    if (children) update_best(std::span<const Individual>(next_.data(), nc));
    return true;
  };
  if (cut(false)) return;
  const int size = static_cast<int>(pop.size());
  sorter_->rank(pop, st, ranking_);
  if (cut(false)) return;
  if (sl.antibody) {
    detail::PairWork w;
    sl.antibody->apply(pop, problem_->layout(), ranking_, w);
    work_.antibody_pairs += static_cast<double>(w.pairs);
    work_.pair_genes += static_cast<double>(w.genes);
  }
  scores_.resize(size);
  for (int i = 0; i < size; ++i) scores_[i] = scores_by_rank_[ranking_.rank[i]];

  const Replacement repl = exploiter.replacement();
  const double share = elitism_share(spec_);
  const int elites = share > 0 ? std::clamp(static_cast<int>(std::lround(share * size)), 1, size - 1) : 0;
  const int wanted = repl == Replacement::Generational ? size - elites : size;

  parents_.clear();
  selector_->select(ranking_, scores_, exploiter.parents_needed(wanted, spec_.twins), rng_, parents_);
  if (spec_.cellular) detail::cellular_mates(parents_, ranking_);
  children_.clear();
  OperatorContext ctx{*problem_, rng_, st, ws_};
  const long own_before = exploiter.extra_evaluations();
  exploiter.exploit({pop, ranking_, parents_, wanted, spec_.twins}, ctx, children_);
  state_.evaluations += exploiter.extra_evaluations() - own_before;
  if (cut(false)) return;

  // Exploration of all children at once (Explorer::explore_population; the
  // per-child operators draw exactly as explore() child by child). Decy scales
  // the exploration step by decay^t (1 when off).
  const double decay = sl.decay == 1 ? 1.0 : std::pow(sl.decay, state_.generation);
  nc = children_.size();
  // next_ keeps at least a population's worth of individuals between
  // generations, so that children and elites are assigned into vectors that
  // already have their capacity (no allocation in the generation loop).
  if (next_.size() < std::max(nc, pop.size())) next_.resize(std::max(nc, pop.size()));
  for (auto& c : children_) problem_->canonicalize(c.genes);
  if (!explorer_) {
    for (std::size_t k = 0; k < nc; ++k) {
      next_[k].genes.swap(children_[k].genes);
      evaluate(next_[k]);
    }
  } else if (spec_.infer) {
    // Infer = 1: the explored child is kept even when it is worse.
    if (decay != 1) {
      before_.resize(nc);
      for (std::size_t k = 0; k < nc; ++k) before_[k] = children_[k].genes;
    }
    explorer_->explore_population(children_, pop, ranking_, ctx, changed_);
    for (std::size_t k = 0; k < nc; ++k) {
      Individual& ind = next_[k];
      ind.genes.swap(children_[k].genes);
      if (decay != 1 && changed_[k]) detail::decay_step(ind.genes, before_[k], decay);
      problem_->canonicalize(ind.genes);
      evaluate(ind);
    }
  } else {
    // Infer = 0: the explored child is kept only when it is not worse than before.
    for (std::size_t k = 0; k < nc; ++k) {
      next_[k].genes = children_[k].genes;
      evaluate(next_[k]);
    }
    explorer_->explore_population(children_, pop, ranking_, ctx, changed_);
    for (std::size_t k = 0; k < nc; ++k) {
      if (!changed_[k]) continue;
      Individual& ind = next_[k];
      trial_.genes.swap(children_[k].genes);
      if (decay != 1) detail::decay_step(trial_.genes, ind.genes, decay);
      problem_->canonicalize(trial_.genes);
      evaluate(trial_);
      if (!sorter_->better(ind.eval, trial_.eval, st)) {
        ind.genes.swap(trial_.genes);
        ind.eval = trial_.eval;
      }
    }
  }
  if (cut(true)) return;
  // Rpar: an infeasible child is repaired, each trial evaluated and kept when better.
  if (sl.repair) {
    for (std::size_t k = 0; k < nc; ++k) sl.repair->repair(next_[k], *problem_, rng_, eval, better);
    work_.repair = sl.repair->work();
    if (cut(true)) return;
  }

  switch (repl) {
    case Replacement::Generational: {
      // Elitism: the best `elites` survive unchanged, children fill the rest.
      // (Assigned into next_'s slots from nc on: the same individuals as
      // appending copies, without allocating.)
      const std::size_t n = static_cast<std::size_t>(size);
      for (std::size_t k = nc; k < n; ++k) {
        const std::size_t e = k - nc;
        next_[k] = pop[ranking_.order[e < static_cast<std::size_t>(elites) ? e : k % n]];
      }
      next_.resize(n);
      pop.swap(next_);
      break;
    }
    case Replacement::Greedy:
      for (std::size_t k = 0; k < nc; ++k) {
        Individual& parent = pop[children_[k].parent];
        if (sorter_->better(next_[k].eval, parent.eval, st)) {
          parent.genes.swap(next_[k].genes);
          parent.eval = next_[k].eval;
          parent.unsuccessful = 0;
        } else {
          ++parent.unsuccessful;
        }
      }
      break;
    case Replacement::Always:
      for (std::size_t k = 0; k < nc; ++k) {
        Individual& parent = pop[children_[k].parent];
        parent.genes.swap(next_[k].genes);
        parent.eval = next_[k].eval;
      }
      break;
  }
  exploiter.after_replacement(pop, ranking_, ctx);

  // Diversity maintenance and local optimisation on the new population.
  if (cut(false)) return;
  if (spec_.forbid_clones) detail::forbid_clones(pop, *problem_, rng_, eval);
  if (sl.injection > 0 && !cut(false)) {
    count_heuristic(std::min(sl.injection, size - 1));
    rank_again(pop, st, sl.post);
    detail::inject(pop, sl.post, sl.injection, *problem_, rng_, eval);
  }
  if (sl.pfih && !cut(false)) {
    rank_again(pop, st, sl.post);
    sl.pfih->apply(pop, sl.post, *problem_, eval, better);
  }
}

void Planner::rank_again(std::span<const Individual> pop, const RunState& st, Ranking& r) {
  sorter_->rank(pop, st, r);
  work_.ranked += static_cast<double>(pop.size());
}

void Planner::between_populations() {
  Slots& sl = *slots_;
  if (pops_.size() < 2) return;
  sl.active.clear();
  sl.active_index.clear();
  for (std::size_t j = 0; j < pops_.size(); ++j)
    if (!pop_status_[j].stopped) {
      sl.active.push_back(&pops_[j]);
      sl.active_index.push_back(static_cast<int>(j));
    }
  if (sl.active.size() < 2) return;
  const int t = state_.generation;  // generations completed, after the increment
  const auto migrate = [&](int count) {
    work_.ranked += static_cast<double>(detail::ring_migration(sl.active, count, *sorter_, state_, sl.migration));
  };
  switch (spec_.division) {
    case Division::Default:
    case Division::Maps:
      // Mgrt every generation along the ring of populations.
      if (sl.migrants > 0) migrate(sl.migrants);
      break;
    case Division::Island:
      // Island model: migration only every kIslandPeriod generations, at least one individual.
      if (t % detail::kIslandPeriod == 0) migrate(std::max(1, sl.migrants));
      break;
    case Division::Cegda: {
      if (sl.migrants > 0) migrate(sl.migrants);
      if (t % detail::kCegdaPeriod == 0) {
        const detail::Evaluator eval{*problem_, ws_, state_.evaluations, &deadline_};
        const int lost = detail::cegda_compete(sl.active, *problem_, rng_, eval);
        if (lost >= 0) sl.premature[sl.active_index[lost]].reset();
      }
      break;
    }
  }
}

void Planner::ending_cases() {
  Slots& sl = *slots_;
  const int pc = static_cast<int>(pops_.size());
  const Layout& L = problem_->layout();
  const detail::Evaluator eval{*problem_, ws_, state_.evaluations, &deadline_};
  // Case1 (+ Case3): prematurity of each running population.
  if (spec_.premature != PrematureKind::None) {
    for (int j = 0; j < pc; ++j) {
      if (pop_status_[j].stopped) continue;
      Population& pop = pops_[j];
      const int b = detail::best_index(pop);
      if (!detail::premature(spec_.premature, spec_.premature_param, pop, b, L, sl.premature[j])) continue;
      if (spec_.restart) {
        // Case3 = 1: restart from heuristic individuals, keeping the best as one elite.
        detail::reinitialise(pop, b, *problem_, rng_, eval);
        count_heuristic(static_cast<double>(pop.size() - 1));
        sl.premature[j].reset();
        ++pop_status_[j].restarts;
        update_best(pop);
      } else {
        pop_status_[j].stopped = true;
        pop_status_[j].stop_generation = state_.generation;
      }
    }
  }
  // Case2: a running population whose best is too similar to the best of a
  // better population that has a success.
  if (spec_.similar != SimilarAction::Nothing && pc > 1) {
    const double thr = detail::similarity_threshold(spec_.similar_param);
    for (int p = 0; p < pc; ++p) {
      if (pop_status_[p].stopped) continue;
      const Individual& bp = pops_[p][detail::best_index(pops_[p])];
      bool act = false;
      for (int q = 0; q < pc && !act; ++q) {
        // A killed population duplicated another one: it is no reference.
        if (q == p || pop_status_[q].killed) continue;
        const Individual& bq = pops_[q][detail::best_index(pops_[q])];
        if (!bq.eval.success) continue;
        const bool q_leads = better_path(bq.eval, bp.eval) || (!better_path(bp.eval, bq.eval) && q < p);
        act = q_leads && detail::gene_similarity(L, bp.genes, bq.genes) >= thr;
      }
      if (!act) continue;
      switch (spec_.similar) {
        case SimilarAction::Nothing:
          break;
        case SimilarAction::Reset:
          detail::reinitialise(pops_[p], -1, *problem_, rng_, eval);
          count_heuristic(static_cast<double>(pops_[p].size()));
          sl.premature[p].reset();
          ++pop_status_[p].similar_actions;
          break;
        case SimilarAction::Kill:
          pop_status_[p].stopped = pop_status_[p].killed = true;
          pop_status_[p].stop_generation = state_.generation;
          break;
        case SimilarAction::Adjust:
          rank_again(pops_[p], state_, sl.post);
          detail::adjust_population(pops_[p], sl.post, *problem_, rng_, eval);
          count_heuristic(static_cast<double>(pops_[p].size() / 2));
          ++pop_status_[p].similar_actions;
          break;
      }
      update_best(pops_[p]);
    }
  }
  if (std::all_of(pop_status_.begin(), pop_status_.end(), [](const PopulationStatus& s) { return s.stopped; }))
    status_ = PlanStatus::Premature;
}

void Planner::step() {
  if (done()) return;
  for (std::size_t j = 0; j < pops_.size(); ++j) {
    if (pop_status_[j].stopped) continue;
    evolve(pops_[j], static_cast<int>(j));
    update_best(pops_[j]);
    if (deadline_.expired()) {
      // The hard deadline: the generation is cut short here.
      ++state_.generation;
      status_ = PlanStatus::Deadline;
      return;
    }
    // Model time: the operators' work per individual, and forbid clones'
    // comparisons of every pair (which stop at the first differing gene; the
    // antibody's distances are counted where they are taken, in evolve).
    const double size = static_cast<double>(pops_[j].size());
    work_.individuals += size;
    if (spec_.forbid_clones) work_.clone_pairs += size * (size - 1) / 2;
  }
  ++state_.generation;
  between_populations();
  ending_cases();
  check_end({});
}

void Planner::check_end(const StopCondition& extra) {
  if (done()) return;
  if (deadline_.check()) {
    status_ = PlanStatus::Deadline;
    return;
  }
  const double el = clock_s();
  if (end_kind_ == EndKind::Generations) {
    state_.progress = std::min(1.0, static_cast<double>(state_.generation) / state_.horizon);
    if (state_.generation >= state_.horizon) status_ = PlanStatus::Generations;
  } else {
    state_.progress = std::min(1.0, el / time_limit_s_);
    if (state_.generation > 0)
      state_.horizon =
          std::max(state_.generation, static_cast<int>(state_.generation / std::max(state_.progress, 1e-9)));
    if (el >= time_limit_s_) status_ = PlanStatus::Time;
  }
  if (done()) return;
  if (extra.max_generations > 0 && state_.generation >= extra.max_generations)
    status_ = PlanStatus::Generations;
  else if (extra.max_evaluations > 0 && state_.evaluations >= extra.max_evaluations)
    status_ = PlanStatus::Evaluations;
  else if (extra.max_seconds > 0 && el + (extra.seconds_hold ? mean_generation_s_ : 0.0) >= extra.max_seconds)
    // Not a generation that would end past the bound, judged by the mean
    // generation so far (the last one misjudges after a restart or an
    // injection): the bound holds (a run limit of 20 ms used to end at 21-23 ms).
    status_ = PlanStatus::Time;
}

RunProgress Planner::progress() const {
  RunProgress p;
  p.generation = state_.generation;
  p.evaluations = state_.evaluations;
  p.seconds = clock_s();
  if (have_best_) {
    p.best_fitness = best_.eval.fitness;
    p.best_success = best_.eval.success;
  }
  return p;
}

void Planner::run(const StopCondition& extra, const Observer& observer, const std::function<bool()>& cancel,
                  const StopRule& rule) {
  const auto check_rule = [&] {
    if (done() || rule.empty()) return;
    if (const auto why = rule.check(progress())) status_ = *why;
  };
  check_end(extra);
  check_rule();
  const double loop0 = clock_s();
  for (int steps = 1; !done(); ++steps) {
    step();
    mean_generation_s_ = (clock_s() - loop0) / steps;
    if (!done()) check_end(extra);
    check_rule();
    if (!done() && cancel && cancel()) status_ = PlanStatus::Cancelled;
    if (observer) observer({state_.generation, state_.evaluations, clock_s(), best_});
  }
}

void Planner::best_path(Path3& control, Path3& waypoints) const {
  problem_->control_points(best_.genes, control);
  problem_->smoother().smooth(control, waypoints);
}

}  // namespace evoprog
