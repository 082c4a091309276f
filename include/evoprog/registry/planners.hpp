#pragma once
// The one registry of path planners: the operator library's named planners
// (planner/named_planner.hpp) and, when the build has them, the pagmo2 and
// OMPL peers (peers/). It sits above both so that neither reaches up to it.
#include <string>
#include <vector>

#include "evoprog/planner/named_planner.hpp"

namespace evoprog {

/// All named planners, in a stable order: builtin_planners(), then the
/// pagmo-* and the ompl-* peers the build has.
const std::vector<NamedPlanner>& named_planners();
/// The planner called `name`; throws ConfigError listing the known names.
const NamedPlanner& find_planner(const std::string& name);

}  // namespace evoprog
