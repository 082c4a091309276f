#pragma once
// The umbrella header: every public header of the evoprog library, from the
// bottom layer (core) to the top (api). `#include <evoprog/evoprog.hpp>`
// and link evoprog::evoprog (docs/library.md).

#include "evoprog/core/error.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/core/vec.hpp"

#include "evoprog/scenario/dem.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"
#include "evoprog/scenario/perlin.hpp"
#include "evoprog/scenario/scenario.hpp"
#include "evoprog/scenario/terrain.hpp"

#include "evoprog/path/frame.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/path/path.hpp"
#include "evoprog/path/smoother.hpp"

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/evaluation/evaluation.hpp"
#include "evoprog/evaluation/paper_cost.hpp"

#include "evoprog/search/population.hpp"
#include "evoprog/search/problem.hpp"
#include "evoprog/search/spec.hpp"

#include "evoprog/operators/context.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/operators/select.hpp"
#include "evoprog/operators/sort.hpp"
#include "evoprog/operators/variation.hpp"

#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/planner/path_planner.hpp"

#include "evoprog/registry/planners.hpp"

#include "evoprog/programmer/cluster.hpp"
#include "evoprog/programmer/programmer.hpp"

#include "evoprog/report/map.hpp"
#include "evoprog/report/plan_io.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/report/plot.hpp"

#include "evoprog/api/plan.hpp"
