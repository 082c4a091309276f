#!/usr/bin/env bash
# Builds the general planner HHPSO as the paper does (section V.B: a planner
# EP evolved over many scenarios, compared "with uniform evolution
# generations and population size"): EP over 100 scenarios (ten presets, the
# comparison cases, the density maps and the relief presets, scenario seeds
# 101-110, which the tests and the bench suites never use) with the uniform
# budget held in every genome: one population of 40 individuals, 100
# generations (--fix). Its genome is the registry's "hhpso"
# (src/planner/named_planner.cpp). Writes general.json and general.csv here
# (committed as examples/general-planner.json and examples/general-convergence.csv). Usage: scripts/build-general-planner.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
ep="${1:-build}/bin/evoprog"
presets=()
for p in case1 case2 case3 case4 sparse moderate more dense base hills; do presets+=(--preset "$p"); done
"$ep" evolve "${presets[@]}" --preset-seeds 101-110 \
  --fix '#P=0' --fix '#I=3' --fix 'End=0' --fix 'End_param=4' \
  --generations 12 --cluster 16 --repeats 1 --final-repeats 1 --final-candidates 8 --seed 2021 \
  --time model --output general.json --log general.csv
