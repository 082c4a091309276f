#pragma once
// The maps of the bench targets (bench_wall_model.cpp and bench/tools): the
// paper's maps in data/paper and the scenarios they are named by. Each target
// defines EVOPROG_SOURCE_DIR (bench/CMakeLists.txt).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog::bench_maps {

/// The names of the paper's maps (data/paper/NAME.json), sorted.
inline std::vector<std::string> paper_map_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(EVOPROG_SOURCE_DIR) / "data/paper"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// "default" (the built-in scenario), "case1".."case4" (preset seed 1) or a
/// paper map's name.
inline Scenario scenario_named(const std::string& name) {
  if (name == "default") return default_scenario();
  if (name.starts_with("case")) return generate_preset(name, 1);
  return load_scenario(fmt::format("{}/data/paper/{}.json", EVOPROG_SOURCE_DIR, name));
}

/// Cases 1-4 and every paper map: the wall-versus-model sweep's maps.
inline std::vector<std::string> sweep_map_names() {
  std::vector<std::string> names = {"case1", "case2", "case3", "case4"};
  const auto paper = paper_map_names();
  names.insert(names.end(), paper.begin(), paper.end());
  return names;
}

}  // namespace evoprog::bench_maps
