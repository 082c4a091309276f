// Constraint-handling sorts of paper section III.B (Fig. "sorting operators")
// besides the penalty function: non-dominated sorting, α-level comparison and
// the number of unfulfilled constraints. Their So_param variants are listed
// below and in docs/operators-sort-explore.md.
//
// Non-dominated sorting (So = 1), So_param bits (b2 b1 b0):
//   b0: the violation objective V: 0 = total violation g.total(), 1 = number of
//       violated constraints g.violated()
//   b1: 0 = one non-dominated sort over all individuals, 1 = feasible
//       individuals (no violated constraint) in fronts ahead of every infeasible one
//   b2: order within a front: 0 = crowding distance descending (NSGA-II),
//       1 = fitness F ascending (ties: crowding distance descending)
//   param 0 is plain NSGA-II on (F, total violation).
// α-level comparison (So = 2): α(t) as in genome.md, param 0..7 = t/T,
//   sigmoid(t - T/2), (t/T)^2, (t/T)^3, α <- 0.99α + 0.01, α <- 0.95α + 0.05
//   (closed form 1 - 0.99^t, 1 - 0.95^t from α_0 = 0), sigmoid(10t/T - 4),
//   sigmoid(20t/T - 4); α = 1 from t >= T/2 for all.
// Number of unfulfilled constraints (So = 3), So_param bits (b2 b1 b0):
//   b0: tie-break after the count: 0 = F then total violation, 1 = total violation then F
//   b1: a constraint counts as unfulfilled when its violation is 0 = > 0,
//       1 = > 0.1 (the tolerance of the paper's success rule, section V.B)
//   b2: 0 = the count as is (0..5), 1 = the count capped at 1 (feasible before
//       infeasible only: Deb's feasibility rules when b0 = 1)
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>
#include <vector>

#include "operators_internal.hpp"

namespace evoprog::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// F with NaN mapped to +inf, so that every comparison below is a strict weak order.
double fit(const Evaluation& e) { return std::isnan(e.fitness) ? kInf : e.fitness; }
double total_violation(const Evaluation& e) {
  const double v = e.g.total();
  return std::isnan(v) ? kInf : v;
}
bool feasible(const Evaluation& e) { return e.g.violated() == 0; }

/// Fills r from `order` (already sorted best first) and an integer class per
/// individual that is non-decreasing along the order: key = class + (place of
/// the individual's first equivalent within its class) / (class size), so keys
/// grow along the order, stay in [class, class + 1) and tie exactly for equivalents.
template <class Equivalent>
void finish_ranking(const std::vector<int>& cls, Equivalent equivalent, Ranking& r) {
  const int n = static_cast<int>(r.order.size());
  r.rank.resize(n);
  r.key.resize(n);
  for (int i = 0; i < n; ++i) r.rank[r.order[i]] = i;
  int begin = 0;
  while (begin < n) {
    int end = begin;
    while (end < n && cls[r.order[end]] == cls[r.order[begin]]) ++end;
    const double size = end - begin;
    int first = begin;
    for (int p = begin; p < end; ++p) {
      if (!equivalent(r.order[first], r.order[p])) first = p;
      r.key[r.order[p]] = cls[r.order[p]] + (first - begin) / size;
    }
    begin = end;
  }
}

/// Sorts 0..n-1 by `less` (stable on index).
template <class Less>
void sort_order(int n, Less less, Ranking& r) {
  r.order.resize(n);
  std::iota(r.order.begin(), r.order.end(), 0);
  std::stable_sort(r.order.begin(), r.order.end(), less);
}

// ---------------------------------------------------------------------------

/// Non-dominated sorting with crowding distance (Deb et al. 2002, NSGA-II: fast
/// non-dominated sort, crowding distance) on the two objectives (F, V).
class NonDominatedSort final : public Sorter {
 public:
  explicit NonDominatedSort(int param)
      : count_(param & 1), feasible_first_((param >> 1) & 1), by_fitness_((param >> 2) & 1) {}

  void rank(std::span<const Individual> pop, const RunState&, Ranking& r) const override {
    const int n = static_cast<int>(pop.size());
    std::vector<Obj>& obj = obj_;
    std::vector<int>& front = front_;
    obj.resize(n);
    for (int i = 0; i < n; ++i) obj[i] = objectives(pop[i].eval);
    front.assign(n, 0);
    // The individuals to sort: all, or the feasible ones and then the rest.
    ids_.clear();
    for (int i = 0; i < n; ++i)
      if (!feasible_first_ || feasible(pop[i].eval)) ids_.push_back(i);
    const std::size_t feasible_end = ids_.size();
    if (feasible_first_)
      for (int i = 0; i < n; ++i)
        if (!feasible(pop[i].eval)) ids_.push_back(i);
    const std::span<int> ids(ids_);
    const int fronts = nondominated_fronts(obj, ids.first(feasible_end), 0, front);
    nondominated_fronts(obj, ids.subspan(feasible_end), fronts, front);
    crowding(obj, front);
    const std::vector<double>& crowd = crowd_;
    sort_order(
        n,
        [&](int a, int b) {
          if (front[a] != front[b]) return front[a] < front[b];
          if (by_fitness_ && obj[a][0] != obj[b][0]) return obj[a][0] < obj[b][0];
          return crowd[a] > crowd[b];
        },
        r);
    finish_ranking(
        front, [&](int a, int b) { return (!by_fitness_ || obj[a][0] == obj[b][0]) && crowd[a] == crowd[b]; }, r);
  }

  bool better(const Evaluation& a, const Evaluation& b, const RunState&) const override {
    const bool fa = feasible(a), fb = feasible(b);
    if (fa != fb) return fa;
    return dominates(objectives(a), objectives(b));
  }

 private:
  using Obj = std::array<double, 2>;

  Obj objectives(const Evaluation& e) const {
    return {fit(e), count_ ? static_cast<double>(e.g.violated()) : total_violation(e)};
  }
  static bool dominates(const Obj& a, const Obj& b) {
    return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
  }

  /// The non-dominated fronts of the individuals `ids` (those of Deb's fast
  /// non-dominated sort, which compares every pair): front[i] = offset + its
  /// front; returns offset + the number of fronts. With two objectives a sweep
  /// in lexicographic order finds them in O(m log m) (Jensen 2003, "Reducing
  /// the run-time complexity of multiobjective EAs"): a front's members in that
  /// order have a non-increasing V, so only its latest member can dominate
  /// the next point, and the fronts that do form a prefix, found by binary
  /// search. (Deb's O(m^2) sort took 0.88 ms for 400 individuals, this one
  /// 18 µs: docs/speed.md "The sorts' ranks".) Reorders `ids`.
  int nondominated_fronts(const std::vector<Obj>& obj, std::span<int> ids, int offset, std::vector<int>& front) const {
    if (ids.empty()) return offset;
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return obj[a] < obj[b]; });
    latest_.clear();  // the latest member of each front so far
    for (int i : ids) {
      const auto it =
          std::partition_point(latest_.begin(), latest_.end(), [&](const Obj& l) { return dominates(l, obj[i]); });
      front[i] = offset + static_cast<int>(it - latest_.begin());
      if (it == latest_.end())
        latest_.push_back(obj[i]);
      else
        *it = obj[i];
    }
    return offset + static_cast<int>(latest_.size());
  }

  /// Crowding distance of every individual within its front (boundary points:
  /// +inf), into crowd_.
  void crowding(const std::vector<Obj>& obj, const std::vector<int>& front) const {
    const int n = static_cast<int>(obj.size());
    std::vector<double>& d = crowd_;
    d.assign(n, 0.0);
    idx_.resize(n);
    std::iota(idx_.begin(), idx_.end(), 0);
    std::stable_sort(idx_.begin(), idx_.end(), [&](int a, int b) { return front[a] < front[b]; });
    for (int begin = 0; begin < n;) {
      int end = begin;
      while (end < n && front[idx_[end]] == front[idx_[begin]]) ++end;
      mem_.assign(idx_.begin() + begin, idx_.begin() + end);
      for (int k = 0; k < 2; ++k) {
        std::stable_sort(mem_.begin(), mem_.end(), [&](int a, int b) { return obj[a][k] < obj[b][k]; });
        d[mem_.front()] = kInf;
        d[mem_.back()] = kInf;
        const double span = obj[mem_.back()][k] - obj[mem_.front()][k];
        if (!(span > 0) || !std::isfinite(span)) continue;
        for (std::size_t p = 1; p + 1 < mem_.size(); ++p)
          d[mem_[p]] += (obj[mem_[p + 1]][k] - obj[mem_[p - 1]][k]) / span;
      }
      begin = end;
    }
  }

  bool count_, feasible_first_, by_fitness_;
  // Scratch reused by every rank() (a sorter belongs to one planner run, on one thread).
  mutable std::vector<Obj> obj_, latest_;
  mutable std::vector<int> front_, ids_, idx_, mem_;
  mutable std::vector<double> crowd_;
};

// ---------------------------------------------------------------------------

/// α-level comparison (Takahama & Sakai 2005): satisfaction level μ(x) =
/// min_i max(0, 1 - g_i/b_i) (1 when feasible); a <_α b when μ_a, μ_b >= α or
/// μ_a == μ_b and F_a < F_b, otherwise when μ_a > μ_b. The scale b_i is twice
/// the median of the positive violations of constraint i in the population last
/// ranked (1 before any rank(), or when no individual violates constraint i),
/// so that μ does not depend on the units of the five constraints.
class AlphaLevelSort final : public Sorter {
 public:
  explicit AlphaLevelSort(int param) : param_(param) {}

  void rank(std::span<const Individual> pop, const RunState& st, Ranking& r) const override {
    update_scales(pop);
    const double a = alpha_level(param_, st);
    const int n = static_cast<int>(pop.size());
    std::vector<double>& mu = mu_;
    std::vector<double>& f = f_;
    std::vector<int>& cls = cls_;
    mu.resize(n);
    f.resize(n);
    cls.resize(n);
    for (int i = 0; i < n; ++i) {
      mu[i] = satisfaction(pop[i].eval);
      f[i] = fit(pop[i].eval);
      cls[i] = mu[i] >= a ? 0 : 1;
    }
    // (μ < α ? (1, -μ, F) : (0, F)) lexicographically: the α-level order.
    sort_order(
        n,
        [&](int x, int y) {
          if (cls[x] != cls[y]) return cls[x] < cls[y];
          if (cls[x] == 1 && mu[x] != mu[y]) return mu[x] > mu[y];
          return f[x] < f[y];
        },
        r);
    finish_ranking(
        cls, [&](int x, int y) { return (cls[x] == 0 || mu[x] == mu[y]) && f[x] == f[y]; }, r);
  }

  bool better(const Evaluation& a, const Evaluation& b, const RunState& st) const override {
    const double al = alpha_level(param_, st);
    const double ma = satisfaction(a), mb = satisfaction(b);
    if ((ma >= al && mb >= al) || ma == mb) return fit(a) < fit(b);
    return ma > mb;
  }

  /// Satisfaction level μ of `e` under the current scales.
  double satisfaction(const Evaluation& e) const {
    const auto g = e.g.as_array();
    double mu = 1.0;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g[i] > 1e-12) mu = std::min(mu, std::isnan(g[i]) ? 0.0 : std::max(0.0, 1.0 - g[i] / scale_[i]));
    return mu;
  }

 private:
  void update_scales(std::span<const Individual> pop) const {
    std::vector<double>& v = violations_;
    for (std::size_t i = 0; i < scale_.size(); ++i) {
      v.clear();
      for (const Individual& ind : pop) {
        const double g = ind.eval.g.as_array()[i];
        if (g > 1e-12 && std::isfinite(g)) v.push_back(g);
      }
      if (v.empty()) {
        scale_[i] = 1.0;
        continue;
      }
      const std::size_t mid = v.size() / 2;
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
      double med = v[mid];
      if (v.size() % 2 == 0)
        med = 0.5 * (med + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
      scale_[i] = 2.0 * med;
    }
  }

  int param_;
  /// b_i, from the last rank(): better() is called on the population just ranked
  /// (a sorter belongs to one planner run, which runs on one thread).
  mutable std::array<double, 5> scale_{1, 1, 1, 1, 1};
  // Scratch reused by every rank().
  mutable std::vector<double> mu_, f_, violations_;
  mutable std::vector<int> cls_;
};

// ---------------------------------------------------------------------------

/// Number of unfulfilled constraints (paper Fig. "sorting operators" (d)): fewer
/// violated constraints first, then F or the total violation (So_param above).
class UnfulfilledSort final : public Sorter {
 public:
  explicit UnfulfilledSort(int param)
      : by_violation_(param & 1), tolerance_((param >> 1) & 1 ? 0.1 : 1e-12), cap_((param >> 2) & 1) {}

  void rank(std::span<const Individual> pop, const RunState&, Ranking& r) const override {
    const int n = static_cast<int>(pop.size());
    std::vector<int>& cls = cls_;
    cls.resize(n);
    for (int i = 0; i < n; ++i) cls[i] = unfulfilled(pop[i].eval);
    sort_order(
        n,
        [&](int a, int b) {
          if (cls[a] != cls[b]) return cls[a] < cls[b];
          return tie_less(pop[a].eval, pop[b].eval);
        },
        r);
    finish_ranking(
        cls, [&](int a, int b) { return !tie_less(pop[a].eval, pop[b].eval) && !tie_less(pop[b].eval, pop[a].eval); },
        r);
  }

  bool better(const Evaluation& a, const Evaluation& b, const RunState&) const override {
    const int ca = unfulfilled(a), cb = unfulfilled(b);
    if (ca != cb) return ca < cb;
    return tie_less(a, b);
  }

  /// The count the sort uses (after the tolerance and the cap).
  int unfulfilled(const Evaluation& e) const {
    int c = 0;
    for (double g : e.g.as_array()) c += (g > tolerance_ || std::isnan(g)) ? 1 : 0;
    return cap_ ? std::min(c, 1) : c;
  }

 private:
  bool tie_less(const Evaluation& a, const Evaluation& b) const {
    const double fa = fit(a), fb = fit(b), va = total_violation(a), vb = total_violation(b);
    if (by_violation_) return va != vb ? va < vb : fa < fb;
    return fa != fb ? fa < fb : va < vb;
  }

  bool by_violation_;
  double tolerance_;
  bool cap_;
  mutable std::vector<int> cls_;  // scratch reused by every rank()
};

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

double alpha_level(int param, const RunState& st) {
  const double p = std::clamp(st.progress, 0.0, 1.0);
  if (p >= 0.5) return 1.0;
  const double t = st.generation;
  const double T = std::max(1, st.horizon);
  switch (param) {
    case 0:
      return p;
    case 1:
      return sigmoid(t - T / 2);
    case 2:
      return p * p;
    case 3:
      return p * p * p;
    case 4:
      return 1.0 - std::pow(0.99, t);
    case 5:
      return 1.0 - std::pow(0.95, t);
    case 6:
      return sigmoid(10 * p - 4);
    default:
      return sigmoid(20 * p - 4);
  }
}

std::unique_ptr<Sorter> make_nondominated_sort(int param) { return std::make_unique<NonDominatedSort>(param); }
std::unique_ptr<Sorter> make_alpha_level_sort(int param) { return std::make_unique<AlphaLevelSort>(param); }
std::unique_ptr<Sorter> make_unfulfilled_sort(int param) { return std::make_unique<UnfulfilledSort>(param); }

}  // namespace evoprog::detail
