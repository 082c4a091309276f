#!/usr/bin/python3
"""Fits the rates of model time to measured wall times.

Reads the CSV of build/bin/evoprog_model_rows (docs/speed.md "Wall time
against model time"). The evaluations keep the per-waypoint part of their
reference time (Problem::reference_evaluation_s without its fixed part, from
microbenchmarks); the rest of each run's wall time is fitted, by least squares
on the relative error, to

  evaluations        the fixed part of an evaluation (kEvaluationOverheadS)
  threat_pairs       waypoint-threat pairs the cost model tested (PaperCost::reference_work_s)
  radar_terms        radar terms it computed
  individuals x individual_s + ranked x rank_s   the operator table (a scale on kTableScale)
  heuristic_genes, antibody_pairs, pair_genes, clone_pairs   (kModelSecondsPer* in engine.hpp)
  repair             Rpar's own work at its measured rates (a scale on them)

on the first half of the genomes, and checked on the second half; then on
all. Each row's wall time is first corrected for the machine's drift (its
probe_ratio against the median probe, bench/latency.hpp wall_model_probe).
It prints the rates, and for the model as built (the CSV's model_s) and the
fitted one the median ratio of wall to model time per genome and map, the
share within 20 % and the extremes.

  build/bin/evoprog_model_rows 200 > rows.csv
  /usr/bin/python3 scripts/fit-model-time.py rows.csv
"""
import collections
import csv
import statistics
import sys

import numpy as np

# The fixed part of an evaluation in rows without call_s: those of
# evoprog_model_rows before 2026-12-22, built with a fixed part of 40 ns (newer
# rows give each run's fixed part, call_s, include/evoprog/search/problem.hpp).
EVALUATION_OVERHEAD_S = 40e-9
COUNTS = ["evaluations", "threat_pairs", "radar_terms", "table", "heuristic_genes", "antibody_pairs", "pair_genes",
          "clone_pairs", "repair"]
# Rpar's rates as built (include/evoprog/planner/engine.hpp), which "repair" scales.
REPAIR_GENE_S, REPAIR_MOVE_S = 0.88e-9, 33e-9


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    if not rows:
        sys.exit(f"{path}: no rows")
    order = list(dict.fromkeys(r["genome"] for r in rows))
    train = {g for g in order[: len(order) // 2]}
    col = lambda c: np.array([float(r[c]) for r in rows])
    probe = col("probe_ratio")
    wall = col("wall_s") * np.median(probe) / probe
    evals = col("evaluations")
    static = (evals * col("reference_evaluation_s") - col("call_s") if "call_s" in rows[0] else
              evals * (col("reference_evaluation_s") - EVALUATION_OVERHEAD_S))
    counts = {c: col(c) for c in COUNTS if c not in ("table", "repair")}
    counts["table"] = col("individuals") * col("individual_s")
    if "ranked" in rows[0]:  # the ranks beyond a generation's own cost the table's scale too (since 2026-12-22)
        counts["table"] = counts["table"] + col("ranked") * col("rank_s")
    counts["repair"] = (col("repair_genes") * REPAIR_GENE_S + col("repair_moves") * REPAIR_MOVE_S
                        if "repair_genes" in rows[0] else np.zeros(len(rows)))
    X = np.column_stack([counts[c] for c in COUNTS])
    in_train = np.array([r["genome"] in train for r in rows])
    w = 1 / wall

    def fit(mask):
        rates, *_ = np.linalg.lstsq(X[mask] * w[mask, None], (wall - static)[mask] * w[mask], rcond=None)
        return rates

    def summary(label, model, mask):
        runs = collections.defaultdict(list)
        for r, a, m, keep in zip(rows, wall, model, mask):
            if keep:
                runs[(r["genome"], r["map"])].append((a, m))
        ratio = sorted(
            statistics.median(a for a, _ in v) / statistics.median(b for _, b in v) for v in runs.values()
        )
        within = sum(1 / 1.2 <= x <= 1.2 for x in ratio) / len(ratio)
        print(
            f"{label:22s} {len(ratio):4d} genome-maps: median {statistics.median(ratio):.3f}, "
            f"p90 {ratio[int(0.9 * len(ratio))]:.2f}, within 20 % {within:.1%}, "
            f"min {ratio[0]:.2f}, max {ratio[-1]:.2f}"
        )

    everything = np.ones(len(rows), bool)
    summary("as built", col("model_s"), everything)
    half = fit(in_train)
    summary("fitted on half: fit", static + X @ half, in_train)
    summary("fitted on half: check", static + X @ half, ~in_train)
    rates = fit(everything)
    summary("fitted on all", static + X @ rates, everything)
    for c, v in zip(COUNTS, rates):
        unit = "x the table" if c == "table" else "x the rates" if c == "repair" else "s"
        print(f"  {c:16s} {v:.3g} {unit}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
