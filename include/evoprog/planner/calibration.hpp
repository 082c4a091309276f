#pragma once
// The calibrated model (issue 10, docs/speed.md): what one evaluation and one
// unit of operator work cost on this machine, measured once at the start of
// an evolution (`evolve --calibrate`), so that the model time a planner is
// evolved under (docs/programmer.md) is this machine's wall time.
#include "evoprog/planner/engine.hpp"

namespace evoprog {

/// What calibrate() measured, with the rates it derived.
struct Calibration {
  ModelRates rates;                   ///< this machine's evaluation and operator work over the reference's
  double evaluation_s = 0;            ///< one evaluation of the benchmark mission (smoother included)
  double reference_evaluation_s = 0;  ///< its reference time (Problem::reference_evaluation_s and path work)
  int waypoints = 0;                  ///< its waypoints m
  double planner_s = 0;               ///< the reference planner runs, wall time
  long planner_evaluations = 0;
  double planner_operator_s = 0;  ///< their operator work's reference time (ModelWork::reference_s)
};

/// Measures on this machine, in about 0.2 s: the median of repeated timings of
/// decode + smooth + evaluate on the default scenario over its reference time
/// (evaluation_scale), then the on-board GA and a 200-individual planner,
/// whose wall time beyond their evaluations over the reference time of their
/// operator work gives operator_scale.
Calibration calibrate();

}  // namespace evoprog
