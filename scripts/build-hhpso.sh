#!/usr/bin/env bash
# Rebuilds the general planner HHPSO (paper section V.B): one planner evolved
# over many scenarios (case1..case4 presets, scenario seeds 101-105, which the
# comparison tests never use), instead of one. Its genome is the registry's
# "hhpso" (src/planner/named_planner.cpp). Writes hhpso.json and hhpso.csv here
# (examples/ holds the committed copies). Usage: scripts/build-hhpso.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
ep="${1:-build}/bin/evoprog"
"$ep" evolve --preset case1 --preset case2 --preset case3 --preset case4 --preset-seeds 101-105 \
  --generations 12 --cluster 16 --repeats 1 --final-repeats 3 --seed 2021 \
  --time model --output hhpso.json --log hhpso.csv
