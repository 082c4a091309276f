#pragma once
// Maps like the paper's figures: a top view (shaded relief with contour lines,
// no-fly rectangles, radar circles in orange, missile circles in grey, start and
// goal, paths in distinct colours with a legend) and below it the altitude
// profile of each path (ground and flight height against distance, safe height
// marked). Drawn with Cairo, to SVG or PNG.
#include <string>
#include <vector>

#include "evoprog/path/path.hpp"
#include "evoprog/scenario/scenario.hpp"

namespace evoprog {

/// One path to draw, with its legend label.
struct MapPath {
  std::string label;
  Path3 waypoints;
};

struct MapOptions {
  int width = 1000;     ///< pixels (PNG) or points (SVG)
  bool profile = true;  ///< draw the altitude profile panel below the top view
  std::string title;    ///< "" = the scenario's name
  /// Paths of different missions on one map: each path's own start and goal
  /// (its first and last waypoint) are marked S1, T1, S2, T2, ... in path
  /// order, and the scenario's start and goal are not drawn.
  bool path_ends = false;
};

/// Renders to `path`; the format follows the extension (.svg or .png), written
/// atomically. Throws InputError for another extension or a write failure.
void render_map(const Scenario& s, const std::vector<MapPath>& paths, const MapOptions& opt, const std::string& path);

}  // namespace evoprog
