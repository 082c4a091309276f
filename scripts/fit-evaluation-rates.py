#!/usr/bin/python3
"""Fits the reference rates of one evaluation to planner runs (docs/speed.md
"The evaluation's rates fitted to planner runs"): the fixed part of a call
and its part per control point (Problem::reference_call_s), each smoother's
(reference_smooth_s), and the cost model's per waypoint, per waypoint and
threat site, per waypoint and no-fly zone, per waypoint tested against a
threat and per radar term (PaperCost::reference_evaluation_s and
reference_work_s).

RUNS is the CSV of `build/bin/evoprog_model_rows GENOMES DRAW ALL`: random
genomes on Cases 1-4 and every paper map, each run to 10 ms of model time.
Each run's wall time, corrected for the machine's drift (its probe_ratio
against the median probe), is fitted by least squares of the relative error
to, with E evaluations of N = n + 2 points and m waypoints,

  E (c0 + c1 n + [Bezier, RTS: s N m | B-spline: s m | tangent circle: t + s m]
     + m (a + b sites + c zones)) + d threat_pairs + e radar_terms
  + o operator_s

where operator_s is the run's operator work at the reference rates
(ModelWork::reference_s, fitted slot by slot by fit-operator-rates.py) and o
its scale on this machine. The rates come out in this machine's nanoseconds;
the reference rates are those divided by one scale, chosen so that the
on-board GA's evaluation on the default scenario keeps the reference time it
had: LAYOUTS, the CSV of `build/bin/evoprog_layout_rates default`, gives that
evaluation's counts and reference time (its row default-1,bspline,10,
heuristic). With LAYOUTS the script also prints how the fitted rates price
the fresh heuristic paths of every layout there.

Fit on another draw than BM_WallVsModel's (DRAW = 1), which then checks the
rates on genomes the fit has not seen:

  build/bin/evoprog_model_rows 100 2 ALL > runs.csv
  build/bin/evoprog_layout_rates default > layouts.csv
  /usr/bin/python3 scripts/fit-evaluation-rates.py runs.csv layouts.csv
"""
import collections
import csv
import sys

import numpy as np

NAMES = [
    ("call", "fixed part of a call"),
    ("call_n", "per control point"),
    ("bezier_Nm", "Bezier, per point and waypoint"),
    ("rts_Nm", "RTS, per point and waypoint"),
    ("bspline_m", "B-spline, per waypoint"),
    ("tangent_m", "tangent circle, per waypoint"),
    ("tangent_call", "tangent circle, per call"),
    ("cost_m", "cost model, per waypoint"),
    ("cost_site_m", "per waypoint and site"),
    ("cost_zone_m", "per waypoint and zone"),
    ("threat_pair", "per waypoint tested against a threat"),
    ("radar_term", "per radar term"),
]


def evaluation_features(n, m, sites, zones, smoother, evaluations, threat_pairs, radar_terms):
    """The counts the rates multiply, for `evaluations` evaluations of one layout."""
    N = n + 2
    per = [1.0, n, N * m * (smoother == "bezier"), N * m * (smoother == "rts"), m * (smoother == "bspline"),
           m * (smoother == "tangent-circle"), 1.0 * (smoother == "tangent-circle"), m, sites * m, zones * m]
    return [evaluations * v for v in per] + [threat_pairs, radar_terms]


def main(runs_path, layouts_path=None):
    rows = list(csv.DictReader(open(runs_path, newline="")))
    if not rows or "operator_s" not in rows[0]:
        sys.exit(f"{runs_path}: no rows with operator_s (the output of evoprog_model_rows GENOMES DRAW ALL)")
    probe = np.array([float(r["probe_ratio"]) for r in rows])
    wall = np.array([float(r["wall_s"]) for r in rows]) * np.median(probe) / probe
    X = np.array([
        evaluation_features(int(r["n"]), int(r["m"]), int(r["sites"]), int(r["zones"]), r["smoother"],
                            float(r["evaluations"]), float(r["threat_pairs"]), float(r["radar_terms"])) +
        [float(r["operator_s"])] for r in rows
    ]) / wall[:, None]
    c, *_ = np.linalg.lstsq(X, np.ones(len(rows)), rcond=None)
    rates, op_scale = c[:-1] * 1e9, c[-1]  # ns, and the operators' scale

    def shares(ratios):
        ratios = np.asarray(ratios)
        return np.mean((ratios <= 1.2) & (ratios >= 1 / 1.2))

    fitted, built = collections.defaultdict(list), collections.defaultdict(list)
    for r, p, w in zip(rows, X @ c, wall):
        fitted[(r["genome"], r["map"])].append(1 / p)
        built[(r["genome"], r["map"])].append(w / float(r["model_s"]))
    fit_ratio = [np.median(v) for v in fitted.values()]
    built_ratio = np.array([np.median(v) for v in built.values()])
    print(f"{len(rows)} runs, {len(fitted)} genome-map pairs; operators' scale {op_scale:.3f}")
    print(f"wall / model within 20 %: fitted {shares(fit_ratio):.1%} (p10 {np.percentile(fit_ratio, 10):.3f}, "
          f"p90 {np.percentile(fit_ratio, 90):.3f}); as built, centred on its median "
          f"{shares(built_ratio / np.median(built_ratio)):.1%}")

    scale = 1.0
    if layouts_path:
        lay = [r for r in csv.DictReader(open(layouts_path, newline="")) if r.get("kind") == "heuristic"]

        def predicted(r):
            return float(np.dot(evaluation_features(int(r["n"]), int(r["m"]), int(r["sites"]), int(r["zones"]),
                                                    r["smoother"], 1, float(r["threat_pairs"]),
                                                    float(r["radar_terms"])), rates))

        ga = [r for r in lay if r["map"].startswith("default") and r["smoother"] == "bspline" and r["per"] == "10"]
        if ga:
            scale = predicted(ga[0]) / float(ga[0]["reference_ns"])
            print(f"scale: the on-board GA's evaluation on the default scenario, {predicted(ga[0]):.1f} ns fitted "
                  f"over {float(ga[0]['reference_ns']):.1f} ns reference = {scale:.4f}")
        q = np.array([predicted(r) / float(r["wall_ns"]) for r in lay])
        if len(q):
            print(f"fresh heuristic paths ({len(q)} layouts): fitted / wall median {np.median(q):.3f}, "
                  f"min {q.min():.3f}, max {q.max():.3f}")
    print(f"{'rate':12s} {'this machine':>14s} {'reference':>12s}")
    for (name, what), v in zip(NAMES, rates):
        print(f"{name:12s} {v:11.4f} ns {v / scale:9.4f} ns   {what}")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(*sys.argv[1:])
