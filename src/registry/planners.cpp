#include "evoprog/registry/planners.hpp"

#include <fmt/format.h>

#include "evoprog/core/error.hpp"
#if EVOPROG_HAVE_PAGMO
#include "evoprog/peers/pagmo_planners.hpp"
#endif
#if EVOPROG_HAVE_OMPL
#include "evoprog/peers/ompl_planners.hpp"
#endif

namespace evoprog {

const std::vector<NamedPlanner>& named_planners() {
  static const std::vector<NamedPlanner> list = [] {
    std::vector<NamedPlanner> v = builtin_planners();
#if EVOPROG_HAVE_PAGMO
    for (auto& p : pagmo_planners()) v.push_back(std::move(p));
#endif
#if EVOPROG_HAVE_OMPL
    for (auto& p : ompl_planners()) v.push_back(std::move(p));
#endif
    return v;
  }();
  return list;
}

const NamedPlanner& find_planner(const std::string& name) {
  std::string known;
  for (const auto& p : named_planners()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw ConfigError(fmt::format("unknown planner '{}' (known: {})", name, known));
}

}  // namespace evoprog
