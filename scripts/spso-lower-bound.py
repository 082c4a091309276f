#!/usr/bin/python3
"""How low can the SPSO cost go on a scenario? A relaxation that no path beats.

The SPSO cost (docs/spso.md, ../shared/spec/spso-benchmark.md) is
5·J1 + J2 + 10·J3 + J4 over the start, W free waypoints and the goal. For any path:

- J1 = Σ sqrt(h_k² + dz_k²) ≥ sqrt((Σ h_k)² + (Σ dz_k)²) = sqrt(L_h² + Δz²)
  (Minkowski), L_h the horizontal length and Δz the goal's z minus the start's;
- J2 depends on the horizontal polyline only;
- J3 ≥ 0 and J4 ≥ 0.

So cost ≥ B(P) = 5·sqrt(L_h(P)² + Δz²) + J2(P), P the horizontal polyline, and
min_P B is a lower bound on what any planner can reach, the terrain ignored.

The search for min_P B: a path that costs at most C has L_h ≤ C/5, so it lies in
the ellipse with foci start and goal and major axis C/5. The script first
prints, for each threat, on which sides of it such a path can pass (a side is
closed when going round it there needs a detour longer than the ellipse
allows, measured by its distance from the start-goal line): with one side
open per threat there is one homotopy class, and a local search from many
starts explores it. The minimum is found by simulated annealing from
--restarts random polylines (W free vertices), then the best is polished.
This is a numerical minimum, not a proof: the minimum of a relaxation over one
class, found from many starts (the script prints each start's result).

Usage: scripts/spso-lower-bound.py [SCENARIO.json] [--restarts 16] [--seed 1] [--cap 4650]
"""
import argparse
import json
import math
import random

import numpy as np


def load(path):
    with open(path) as f:
        s = json.load(f)
    cm = s["cost_model"]
    size = cm.get("drone_size", 1)
    danger = cm.get("danger_distance", 10)
    threats = np.array([(t["center"][0], t["center"][1], t["radius"]) for t in cm["threats"]], float)
    return (np.array(s["start"][:2], float), np.array(s["goal"][:2], float), s["goal"][2] - s["start"][2],
            threats, size, danger, cm.get("waypoints", 10), cm["weights"][0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", default="data/spso/scenario-1.json")
    ap.add_argument("--restarts", type=int, default=16)
    ap.add_argument("--iterations", type=int, default=30000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cap", type=float, default=4650, help="cost whose ellipse limits the paths considered")
    a = ap.parse_args()
    S, G, dz, T, size, danger, W, w1 = load(a.scenario)
    d = float(np.linalg.norm(G - S))
    u = (G - S) / d
    print(f"start {S.tolist()} goal {G.tolist()}: horizontal {d:.3f}, dz {dz:.3f}, "
          f"{w1}·3-D distance {w1 * math.hypot(d, dz):.3f}")

    # The ellipse of paths with cost <= cap: L_h <= Lmax (J2 >= 0), half-width b.
    Lmax = math.sqrt(max((a.cap / w1) ** 2 - dz * dz, d * d))
    b = math.sqrt(max(Lmax * Lmax - d * d, 0)) / 2
    print(f"paths of cost <= {a.cap}: L_h <= {Lmax:.3f}, inside an ellipse of half-width {b:.2f}")
    classes = 1
    for k, (cx, cy, R) in enumerate(T):
        v = np.array([cx, cy]) - S
        along, off = float(v @ u), float(u[0] * v[1] - u[1] * v[0])
        r = R + size
        # Every such path stays within |offset| <= b of the line: passing the
        # disk on its far side needs |off| + r, on the line's side r - |off|.
        far = abs(off) + r <= b
        near = r - abs(off) <= b
        if not near and not far:
            print(f"threat {k + 1}: no path of cost <= {a.cap} passes it")
            return
        classes *= 2 if far else 1
        print(f"threat {k + 1} ({cx:g}, {cy:g}, R {R:g}): {abs(off):.1f} {'left' if off > 0 else 'right'} "
              f"of the line at {along:.1f} along; " + ("either side" if far else "the line's side only"))
    print(f"homotopy classes left: at most {classes}")

    def bound(P):
        Q = np.vstack([S, P, G])
        A, B = Q[:-1], Q[1:]
        AB = B - A
        Lh = np.linalg.norm(AB, axis=1).sum()
        C, R = T[:, None, :2], T[:, None, 2]
        t = np.clip(((C - A) * AB).sum(-1) / np.maximum((AB * AB).sum(-1), 1e-12), 0, 1)
        dist = np.linalg.norm(A + t[..., None] * AB - C, axis=-1)
        viol = np.clip(R + size - dist, 0, None).sum()
        j2 = np.where(dist < R + size + danger, R + size + danger - dist, 0).sum()
        return w1 * math.sqrt(Lh * Lh + dz * dz) + j2, viol

    def score(P):
        c, v = bound(P)
        return c + 1e4 * v

    rng = random.Random(a.seed)
    best, bestP = math.inf, None
    ts = np.linspace(0, 1, W + 2)[1:-1]
    for r in range(a.restarts):
        side = S + rng.random() * (G - S) + np.array([rng.gauss(0, b), rng.gauss(0, b)])
        P = np.array([S + 2 * t * (side - S) if t < 0.5 else side + (2 * t - 1) * (G - side) for t in ts])
        c = score(P)
        for it in range(a.iterations):
            sc = 60 * (1 - it / a.iterations) ** 2 + 0.05
            P2 = P.copy()
            i = rng.randrange(W)
            k = 1 if rng.random() < 0.7 else rng.randrange(1, 4)
            P2[i:i + k] += np.array([rng.gauss(0, sc), rng.gauss(0, sc)])
            c2 = score(P2)
            if c2 <= c:
                P, c = P2, c2
        cost, viol = bound(P)
        print(f"start {r + 1}: {cost:.3f}{'' if viol == 0 else f' (infeasible by {viol:.2f})'}", flush=True)
        if viol == 0 and cost < best:
            best, bestP = cost, P
    # Polish the best: small steps, many passes.
    for it in range(a.iterations):
        P2 = bestP.copy()
        P2[rng.randrange(W)] += np.array([rng.gauss(0, 0.2), rng.gauss(0, 0.2)])
        c2 = score(P2)
        if c2 <= best:
            bestP, best = P2, c2
    print(f"lowest relaxed cost found: {best:.3f} (a lower bound on any path's cost, numerically)")
    print("its polyline:", np.round(np.vstack([S, bestP, G]), 2).tolist())


if __name__ == "__main__":
    main()
