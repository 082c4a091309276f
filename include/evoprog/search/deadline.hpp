#pragma once
// A hard wall-clock deadline for one planner run (PlanBudget::deadline_s,
// `evoprog plan --deadline`; docs/speed.md). The engine polls it inside a
// generation, every few evaluations and between operators, so that a run of
// any planner stops within a fraction of a millisecond of it. The same
// mechanism caps a run's model time (EP's runs under the model clock,
// docs/programmer.md "The run limit").
#include <chrono>
#include <functional>
#include <utility>

#include "evoprog/evaluation/evaluation.hpp"

namespace evoprog {

/// A steady-clock instant after which a run stops, and/or a model time after
/// which it stops; default-constructed = none.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  /// Evaluations between two readings of the clock by poll() (about 10 µs of work).
  static constexpr int kPollEvery = 8;

  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at), set_(true) {}
  /// A deadline `seconds` after `start` (none when seconds <= 0).
  static Deadline after(Clock::time_point start, double seconds) {
    if (!(seconds > 0)) return {};
    return Deadline(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }
  /// This deadline, and also expired once the run's model time passes
  /// `seconds` (none when seconds <= 0): a cap on the work, the same on every
  /// machine. The run binds its model clock with bind_model_clock().
  Deadline with_model_cap(double seconds) const {
    Deadline d = *this;
    d.model_cap_s_ = seconds > 0 ? seconds : 0;
    return d;
  }
  /// The model clock that a model cap reads (the planner's model_time_s).
  void bind_model_clock(std::function<double()> model_now) { model_now_ = std::move(model_now); }

  bool set() const { return set_ || model_cap_s_ > 0; }
  /// True once the deadline has passed (as last read; never true when unset).
  bool expired() const { return expired_; }
  /// Reads the clocks now; true once the deadline has passed.
  bool check() {
    if (!expired_ && ((set_ && Clock::now() >= at_) || (model_cap_s_ > 0 && model_now_ && model_now_() > model_cap_s_)))
      expired_ = true;
    return expired_;
  }
  /// Reads the clocks every kPollEvery calls (evaluations); true once the deadline has passed.
  bool poll() {
    if (!set() || expired_) return expired_;
    if (++calls_ < kPollEvery) return false;
    calls_ = 0;
    return check();
  }

 private:
  Clock::time_point at_{};
  bool set_ = false;
  bool expired_ = false;
  int calls_ = 0;
  double model_cap_s_ = 0;
  std::function<double()> model_now_;
};

/// The score of a candidate that the deadline left unevaluated: every
/// objective and the range violation, so that it is worse than any evaluated
/// path under every sort (finite, so that no sort divides infinities).
inline constexpr double kSkippedScore = 1e30;
/// Marks `e` as left unevaluated by the deadline.
inline void mark_skipped(Evaluation& e) {
  e = Evaluation{};
  e.f = {kSkippedScore, kSkippedScore, kSkippedScore, kSkippedScore, kSkippedScore};
  e.fitness = kSkippedScore;
  e.g.range = kSkippedScore;
  e.success = false;
}
/// True for an evaluation set by mark_skipped.
inline bool is_skipped(const Evaluation& e) { return e.fitness == kSkippedScore; }

}  // namespace evoprog
