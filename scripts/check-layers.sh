#!/usr/bin/env bash
# The library's layers read top-down: a folder of include/evoprog/ and src/
# includes only folders listed before it (docs/library.md, "Layers"). Prints
# every include that reaches up and exits 1 if there is one.
# Usage: bash scripts/check-layers.sh [REPO]
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
layers="core scenario path evaluation search operators planner peers registry programmer report tuning api bench"
cd "$root"
# file:line:#include "evoprog/LAYER/..." or "../LAYER/..." (a library-internal header)
grep -rnE '#include "(evoprog|\.\.)/[a-z_]+/' include/evoprog src | awk -v layers="$layers" '
  BEGIN { n = split(layers, L, " "); for (i = 1; i <= n; ++i) rank[L[i]] = i }
  {
    split($0, parts, ":"); file = parts[1]; line = parts[2]
    np = split(file, p, "/"); from = (p[1] == "include") ? p[3] : p[2]
    if ((p[1] == "include" && np < 4) || (p[1] == "src" && np < 3)) next  # the umbrella header sits above every layer
    if (!(from in rank)) { if (!(from in noted)) print "note: " from "/ is not in the layer list of scripts/check-layers.sh: not checked"; noted[from] = 1; next }
    match($0, /#include "(evoprog|\.\.)\/[a-z_]+\//); inc = substr($0, RSTART, RLENGTH)
    sub(/#include "(evoprog|\.\.)\//, "", inc); sub(/\/$/, "", inc)
    if ((inc in rank) && rank[inc] > rank[from]) { print "FAIL " file ":" line ": " from "/ includes " inc "/, a layer above it"; bad = 1 }
  }
  END { if (!bad) print "layers read top-down: " layers; exit bad }'
