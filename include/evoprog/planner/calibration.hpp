#pragma once
// The calibrated model (issue 10, docs/speed.md): what one evaluation and one
// unit of operator work cost on this machine, measured once at the start of
// an evolution (`evolve --calibrate`), so that the model time a planner is
// evolved under (docs/programmer.md) is this machine's wall time.
#include <memory>
#include <string>
#include <vector>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"

namespace evoprog {

/// What calibrate() measured, with the rates it derived.
struct Calibration {
  ModelRates rates;                    ///< this machine's evaluation and operator work over the reference's
  double evaluation_s = 0;             ///< one evaluation (smoother included), over the missions timed
  double reference_evaluation_s = 0;   ///< its reference time (Problem::reference_evaluation_s and path work)
  int waypoints = 0;                   ///< m of the first mission timed
  std::vector<std::string> scenarios;  ///< the scenarios of the missions timed (the default scenario without missions)
  double planner_s = 0;                ///< the reference planner runs, wall time
  long planner_evaluations = 0;
  double planner_operator_s = 0;  ///< their operator work's reference time (ModelWork::reference_s)
};

/// Measures on this machine, in about 0.2 s, in 9 rounds of paired measures:
/// a block of decode + smooth + evaluate calls on each of up to four of
/// `missions` (evenly spaced; the default scenario when none is given), then
/// one run of the on-board GA and of a 200-individual planner on the first
/// of them. evaluation_scale is the median over the rounds of the blocks'
/// wall time over their reference time; operator_scale the planners' wall
/// time beyond their evaluations (at that round's scale) over the reference
/// time of their operator work, the median over the rounds of the dearer
/// planner. Timing the missions that will be evolved matters on a CPU that
/// prices the model's terms in other proportions than the reference
/// (docs/speed.md "On a CPU without AVX-512": one evaluation's
/// wall/reference ran from 0.93 on maps with 30 threats to 1.42 without any);
/// pairing the measures in time, on a VM whose speed moves within a second.
Calibration calibrate(const std::vector<std::shared_ptr<const CostModel>>& missions = {});

}  // namespace evoprog
