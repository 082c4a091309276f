#pragma once
// Named planners, listed in one registry: the paper's on-board GA and the
// comparison set, each as a PlannerSpec (and a genome where the genome
// expresses it).
#include <string>
#include <vector>

#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/path_planner.hpp"
#include "evoprog/search/spec.hpp"

namespace evoprog {

/// A planner known by name.
struct NamedPlanner {
  std::string name;
  std::string description;  ///< one line, with the publication it follows
  PlannerSpec spec;
  /// How it runs: evolved planners keep the run limit and clock they were
  /// evolved under (docs/programmer.md); the others run to their own end.
  StopCondition limit{};
  ClockKind clock = ClockKind::Wall;
  /// Set for a peer planner (pagmo2, OMPL: not a PlannerSpec); `spec` is then unused.
  std::shared_ptr<const PathPlanner> peer{};
  bool is_peer() const { return peer != nullptr; }
};

/// The planner to run for a registry entry: the peer itself, or a
/// GenomePlanner with the entry's spec, run limit and clock.
std::shared_ptr<const PathPlanner> make_path_planner(const NamedPlanner& p);

/// All named planners, in a stable order.
const std::vector<NamedPlanner>& named_planners();
/// The planner called `name`; throws ConfigError listing the known names.
const NamedPlanner& find_planner(const std::string& name);

}  // namespace evoprog
