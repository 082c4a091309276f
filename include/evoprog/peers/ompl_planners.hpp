#pragma once
// Sampling-based peers from OMPL (Şucan, Moll & Kavraki 2012, the Open Motion
// Planning Library): RRT*, Informed RRT*, BIT*, PRM* and FMT* in the 3-D space
// above the terrain, their paths smoothed by our cubic B-spline and scored by
// our cost model (docs/peers-ompl-irace.md). Built only with OMPL.
#include <memory>
#include <string>
#include <vector>

#include "evoprog/planner/named_planner.hpp"
#include "evoprog/planner/path_planner.hpp"

namespace evoprog {

/// Which OMPL geometric planner.
enum class OmplKind { RrtStar, InformedRrtStar, BitStar, PrmStar, Fmt };

/// The time an OMPL planner gets when its budget sets none: the on-board GA's
/// typical running time (docs/peers-ompl-irace.md).
inline constexpr double kOmplDefaultSeconds = 0.015;

/// One OMPL planner behind the PathPlanner interface. Immutable: every plan()
/// builds its own OMPL objects, so threads may share it.
class OmplPlanner final : public PathPlanner {
 public:
  explicit OmplPlanner(OmplKind kind);
  std::string name() const override;
  PlanOutcome plan(const std::shared_ptr<const CostModel>& cost, std::uint64_t seed,
                   const PlanBudget& budget) const override;
  OmplKind kind() const { return kind_; }

 private:
  OmplKind kind_;
};

/// The OMPL peers as registry entries: ompl-rrtstar, ompl-informedrrtstar,
/// ompl-bitstar, ompl-prmstar, ompl-fmt.
std::vector<NamedPlanner> ompl_planners();

}  // namespace evoprog
