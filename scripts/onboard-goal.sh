#!/usr/bin/env bash
# The goal of issue 10 on Cases 1-4 and the paper's ten maps: for each map,
# `evolve --budget 60s --expected-time 4ms --threads 2` (the issue's command),
# then `bench latency --runs 100` of the evolved planner, plain and with
# `--deadline 19ms`. Writes OUT/MAP.json (planner files), OUT/MAP.latency.txt,
# and prints one table row per map (docs/speed.md), with the deadline runs'
# strict SR and what their failures violate. About 16 minutes on 2 cores.
#   scripts/onboard-goal.sh build/bin/evoprog OUT [MAP...]   (MAP: case1..case4 or a paper map name)
# E_T=3.5ms (environment) evolves for another expected time than the issue's 4 ms,
# DEADLINE=49ms runs the second latency with another deadline than 19 ms;
# CALIBRATE=1 evolves with --calibrate (model time = this machine's wall time).
set -euo pipefail
ep=$1 out=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
maps=("$@")
[ ${#maps[@]} -gt 0 ] || maps=(case1 case2 case3 case4 density-sparse density-moderate density-more density-dense
  random-1 random-2 terrain-1 terrain-2 terrain-3 terrain-4)
mkdir -p "$out"
deadline=${DEADLINE:-19ms}
echo "| map | genome | wall p50 / p99 (ms) | model p99 (ms) | wall/model | SR | mean F | with --deadline $deadline: wall p99, SR | strict SR, failed runs by climb/glide/min_height/no_fly/range (deadline) |"
echo "|---|---|---|---|---|---|---|---|---|"
for m in "${maps[@]}"; do
  case $m in
    case*) scn=(--preset "$m") ;;
    *) scn=("$root/data/paper/$m.json") ;;
  esac
  calibrate=()
  [ "${CALIBRATE:-0}" = 1 ] && calibrate=(--calibrate)
  "$ep" evolve "${scn[@]}" --budget 60s --expected-time "${E_T:-4ms}" --threads 2 "${calibrate[@]}" -q -o "$out/$m.json" > "$out/$m.evolve.txt"
  "$ep" bench latency "${scn[@]}" --planner-file "$out/$m.json" --runs 100 > "$out/$m.latency.txt"
  "$ep" bench latency "${scn[@]}" --planner-file "$out/$m.json" --runs 100 --deadline "$deadline" > "$out/$m.deadline.txt"
  python3 - "$m" "$out/$m.latency.txt" "$out/$m.deadline.txt" <<'PY'
import re, sys
def read(path):
    t = open(path).read()
    wall = re.search(r"^wall\s+p50 ([\d.]+) ms\s+p90 [\d.]+ ms\s+p99 ([\d.]+) ms", t, re.M)
    model = re.search(r"^model\s+p50 [\d.]+ ms\s+p90 [\d.]+ ms\s+p99 ([\d.]+) ms", t, re.M)
    ratio = re.search(r"^wall/model ([\d.]+)", t, re.M)
    sr = re.search(r"^success\s+([\d.]+) %", t, re.M)
    genome = re.search(r"genome (0x[0-9a-f]+)", t)
    strict = re.search(r"^strict\s+([\d.]+) %", t, re.M)
    fit = re.search(r"^fitness\s+mean ([\d.]+)", t, re.M)
    failed = re.search(r"^failed\s+(\d+) runs, violating climb (\d+), glide (\d+), min_height (\d+), no_fly (\d+), range (\d+)", t, re.M)
    why = f"{failed.group(1)}: " + "/".join(failed.groups()[1:]) if failed else "none failed"
    return (genome.group(1), float(wall.group(1)), float(wall.group(2)), float(model.group(1)), float(ratio.group(1)),
            float(sr.group(1)), float(strict.group(1)), why, float(fit.group(1)))
g, p50, p99, mp99, r, sr, _, _, f = read(sys.argv[2])
_, _, dp99, _, _, dsr, dstrict, dwhy, _ = read(sys.argv[3])
print(f"| {sys.argv[1]} | `{g}` | {p50:.1f} / {p99:.1f} | {mp99:.2f} | {r:.2f} | {sr:.0f} % | {f:.3f} | {dp99:.1f} ms, {dsr:.0f} % | {dstrict:.0f} %, {dwhy} |")
PY
done
