#pragma once
// A planner known by name, and the library's own named planners: the paper's
// on-board GA and the comparison set, each as a PlannerSpec (and a genome
// where the genome expresses it). The one registry of every planner, peers
// included, is registry/planners.hpp, a layer above the peers that it lists.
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

/// The named planners of the operator library (no peers), in a stable order;
/// named_planners() (registry/planners.hpp) lists these first.
const std::vector<NamedPlanner>& builtin_planners();

/// The paper's "original planner", the on-board GA (section V).
PlannerSpec onboard_ga_spec();

}  // namespace evoprog
