#!/usr/bin/python3
"""Fits the operator rates of model time to measured wall times.

Reads the CSV of build/bin/evoprog_model_rows (docs/speed.md "Wall time
against model time"). The evaluations keep their reference time
(Problem::reference_evaluation_s, from microbenchmarks); the rest of each run's
wall time is fitted, by least squares on the relative error, to the counts of
ModelWork (individuals, heuristic genes, antibody pair genes, forbid-clones
pairs) on the first half of the genomes, and checked on the second half. It
prints the rates, and for the model as built (the CSV's model_s) and for the
fitted rates the median ratio of wall to model time per genome and map, the
share within 20 % and the extremes.

  build/bin/evoprog_model_rows 160 > rows.csv
  /usr/bin/python3 scripts/fit-model-time.py rows.csv
"""
import collections
import csv
import statistics
import sys

import numpy as np

COUNTS = ["individuals", "heuristic_genes", "pair_genes", "clone_pairs"]


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    if not rows:
        sys.exit(f"{path}: no rows")
    order = list(dict.fromkeys(r["genome"] for r in rows))
    train = set(order[: len(order) // 2])
    wall = np.array([float(r["wall_s"]) for r in rows])
    evals = np.array([float(r["evaluations"]) * float(r["reference_evaluation_s"]) for r in rows])
    X = np.array([[float(r[c]) for c in COUNTS] for r in rows])
    in_train = np.array([r["genome"] in train for r in rows])
    w = 1 / wall
    rates, *_ = np.linalg.lstsq(X[in_train] * w[in_train, None], (wall - evals)[in_train] * w[in_train], rcond=None)
    for c, v in zip(COUNTS, rates):
        print(f"{c:16s} {v:.3g} s")

    def summary(label, model, mask):
        runs = collections.defaultdict(list)
        for r, m, keep in zip(rows, model, mask):
            if keep:
                runs[(r["genome"], r["map"])].append((float(r["wall_s"]), m))
        ratio = sorted(
            statistics.median(a for a, _ in v) / statistics.median(b for _, b in v) for v in runs.values()
        )
        within = sum(1 / 1.2 <= x <= 1.2 for x in ratio) / len(ratio)
        print(
            f"{label:24s} {len(ratio):4d} genome-maps: median {statistics.median(ratio):.3f}, "
            f"within 20 % {within:.1%}, min {ratio[0]:.2f}, max {ratio[-1]:.2f}"
        )

    built = np.array([float(r["model_s"]) for r in rows])
    fitted = evals + X @ rates
    for label, model in [("as built", built), ("fitted", fitted)]:
        summary(f"{label}, fit half", model, in_train)
        summary(f"{label}, check half", model, ~in_train)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
