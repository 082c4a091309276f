#!/usr/bin/env bash
# The Evolutionary Programmer's thread speed-up (docs/programmer.md, "Measured
# speed-up"): the same evolution with --threads 1 and --threads 2, R times each
# (alternating), prints every wall time, the medians and their ratio, and
# checks that every run evolved the same genome.
# Usage: scripts/bench-threads.sh [BUILD_DIR] [R]   (default build, 3; ~50 s per pair)
set -euo pipefail
cd "$(dirname "$0")/.."
ep="${1:-build}/bin/evoprog"
reps="${2:-3}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((i = 1; i <= reps; i++)); do
  for t in 1 2; do
    start=$(date +%s.%N)
    "$ep" evolve --generations 5 --cluster 20 --repeats 2 --seed 5 --threads "$t" --final-repeats 2 -q \
      -o "$work/p-$t-$i.json" >/dev/null
    end=$(date +%s.%N)
    echo "$t $start $end" >>"$work/times"
  done
done
python3 - "$work" <<'PY'
import glob, json, statistics, sys
work = sys.argv[1]
times = {1: [], 2: []}
for line in open(f"{work}/times"):
    t, start, end = line.split()
    times[int(t)].append(float(end) - float(start))
genomes = {json.load(open(f))["genome_hex"] for f in glob.glob(f"{work}/p-*.json")}
for t in (1, 2):
    print(f"--threads {t}: " + ", ".join(f"{s:.2f} s" for s in times[t]) + f"  (median {statistics.median(times[t]):.2f} s)")
print(f"speed-up (median / median): {statistics.median(times[1]) / statistics.median(times[2]):.2f}x")
print("evolved genome:", ", ".join(sorted(genomes)))
if len(genomes) != 1:
    print("FAIL: the genome depends on the number of threads"); sys.exit(1)
PY
