#!/usr/bin/python3
"""Which genome fields and maps move a planner's wall time off its model time?

Reads the rows of a wall-versus-model sweep (`EVOPROG_WALL_ROWS=FILE
build/bin/evoprog_bench --benchmark_filter=BM_WallVsModel...`, a CSV or .csv.gz
with genome, map and ratio columns) and fits log(wall/model) by least squares
on one indicator per value of each operator and size field of the genome
(FIELDS, decoded by the Python bindings; the parameter fields left out) and
per map, each against the first value in sorted order. Prints
the share of the variance explained and the largest effects (exp(b) - 1 is
the relative change of the ratio). An instrument for issue 10's item 1
(docs/speed.md), not part of the product.

Usage: PYTHONPATH=build/python scripts/wall-model-regression.py ROWS.csv.gz [--top 25]
"""
import argparse
import csv
import gzip
import math

import numpy as np

import evoprog

FIELDS = ["#CP", "#P", "#I", "Di", "Cv", "So", "Elitism", "Rank", "Se", "Exploit", "Twins", "Explore", "Infer",
          "Case1", "Case2", "Case3", "Cell", "Injc", "Rpar", "Mgrt", "Anti", "Fbcl", "Decy", "PFIH"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rows")
    ap.add_argument("--top", type=int, default=25)
    a = ap.parse_args()
    opener = gzip.open if a.rows.endswith(".gz") else open
    with opener(a.rows, "rt") as f:
        rows = list(csv.DictReader(f))
    decoded = {g: evoprog.decode(int(g, 16)) for g in {r["genome"] for r in rows}}
    y = np.array([math.log(float(r["ratio"])) for r in rows])
    columns, names = [np.ones(len(rows))], ["constant"]
    for field in FIELDS:
        for value in sorted({d[field] for d in decoded.values()})[1:]:
            columns.append(np.array([1.0 if decoded[r["genome"]][field] == value else 0.0 for r in rows]))
            names.append(f"{field} = {value}")
    for m in sorted({r["map"] for r in rows})[1:]:
        columns.append(np.array([1.0 if r["map"] == m else 0.0 for r in rows]))
        names.append(f"map = {m}")
    X = np.array(columns).T
    beta = np.linalg.lstsq(X, y, rcond=None)[0]
    resid = y - X @ beta
    print(f"{len(rows)} rows; variance explained {1 - resid.var() / y.var():.3f}; "
          f"sd of log ratio {y.std():.4f}, of the residual {resid.std():.4f}")
    for i in np.argsort(-np.abs(beta[1:]))[: a.top] + 1:
        print(f"{math.exp(beta[i]) - 1:+7.1%}  {names[i]}")


if __name__ == "__main__":
    main()
