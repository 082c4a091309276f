#pragma once
// The calibrated model (issue 10, docs/speed.md): what one evaluation and one
// unit of operator work cost on this machine, measured at the start of an
// evolution (`evolve --calibrate`) and again at its end (faster_machine()),
// so that the model time a planner is evolved under (docs/programmer.md) is
// this machine's wall time.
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
  double reference_call_s = 0;         ///< the fixed part of that (Problem::reference_call_s)
  int waypoints = 0;                   ///< m of the first mission timed
  std::vector<std::string> scenarios;  ///< the scenarios of the missions timed (the default scenario without missions)
  double planner_s = 0;                ///< the timed planner runs, wall time
  long planner_evaluations = 0;
  double planner_operator_s = 0;  ///< their operator work's reference time (ModelWork::reference_s)
};

/// One timed planner run: its wall time and the parts of its model time at
/// the reference rates: the evaluations' (Planner::evaluation_model_s), the
/// fixed part of it (Planner::call_model_s) and the operators'
/// (ModelWork::reference_s).
struct CalibrationRun {
  double wall, evaluations, calls, operators;
};

/// The scales that make e·(E − C) + c·C + o·O closest to the wall time W in
/// relative error over the runs: min Σ ((e·(E − C) + c·C + o·O) / W − 1)², from
/// the normal equations. Runs that cannot tell the fixed part from the rest
/// (no positive solution) give c = e and the same fit in two scales; runs that
/// cannot tell the evaluations from the operators give one scale for all.
/// Then every scale is multiplied by the median over the runs of W over the
/// fitted model, so that the typical run's wall time is its model time (the
/// least squares alone price spread runs short).
ModelRates fit_scales(const std::vector<CalibrationRun>& runs);

/// Measures on this machine, in about half a second on a Zen 5: planner
/// runs of 16 fixed random genomes, each on one of up to four of `missions`
/// in turn (evenly spaced; the default scenario when none is given), under
/// the model clock to 10 ms of model time at the reference rates; then the
/// evaluation, fixed-part and operator scales that fit their wall times best
/// in relative error (fit_scales). Random genomes take every operator
/// slot, population size and smoother in the proportions EP breeds from;
/// timing the missions that will be evolved matters on a CPU that prices the
/// model's terms in other proportions than the reference (docs/speed.md "On
/// a CPU without AVX-512": one evaluation's wall/reference ran from 0.93 on
/// maps with 30 threats to 1.42 without any). Each scale is at least 0.1.
Calibration calibrate(const std::vector<std::shared_ptr<const CostModel>>& missions = {});

/// The share of a calibration's wall time under which another calibration of
/// the same missions (the same runs: fixed genomes and seeds, 10 ms of model
/// time at the reference rates) says this machine is faster now: 5 %, so that
/// a steady machine keeps the rates its genomes were scored under.
inline constexpr double kRecalibrationFaster = 0.95;

/// True when the calibration runs of `again` took less than
/// kRecalibrationFaster of `first`'s wall time: `first` was measured while
/// the machine was slow, as a shared machine is for minutes at a time
/// (evolve's second calibration, api/evolve.hpp; docs/speed.md "A second
/// calibration").
bool faster_machine(const Calibration& again, const Calibration& first);

}  // namespace evoprog
