#!/usr/bin/python3
"""Would a better height profile have saved the failed runs of a planner?

For each run of PLANNER (a registry name, a genome or a planner file) on
SCENARIO, this plans once through the Python bindings and keeps the path's
horizontal track (the waypoints' x, y). Over that track it then asks the best
the heights alone could do: the least glide excess v such that some height
per waypoint keeps the clearance of the cost model (the safe height over the
ground, ramped from 0 over the take-off and landing lengths, docs/model.md),
never climbs faster than the climb limit and never descends faster than the
glide limit plus v, with start and goal at their own heights. A run whose
bound is at most 0.1 could pass the success rule by its heights alone; one
above it needs another track. The bound is optimistic: every waypoint's height
is free here, where the genome sets only the control points' and the smoother
averages them. Bisection on v over the lowest profile (forward passes for the
glide limit, backward for the climb limit, to a fixed point).

An instrument for a question (docs/results-bench.md, "The high mountain"),
not part of the product.

Usage: PYTHONPATH=build/python scripts/vertical-bound.py SCENARIO PLANNER [--runs 100] [--seed 1]
"""
import argparse
import math

import evoprog


def climb_limit(z):
    return -1.5377e-10 * z * z - 2.6997e-5 * z + 0.4211


def glide_drop(z):  # the steepest descent allowed, as a positive slope
    return -(2.5063e-9 * z * z - 6.3014e-6 * z - 0.3257)


def lowest_profile(floor, d, z0, z1, v):
    """True when heights >= floor exist with the slopes allowed (glide + v) and both ends fixed."""
    m = len(floor)
    z = floor[:]
    z[0] = z0
    z[-1] = max(z[-1], z1)
    for _ in range(100):
        changed = False
        for k in range(1, m):
            b = z[k - 1] - (glide_drop(z[k - 1]) + v) * d[k - 1]
            if b > z[k] + 1e-12:
                z[k], changed = b, True
        for k in range(m - 2, -1, -1):
            b = z[k + 1] - climb_limit(z[k]) * d[k]
            if b > z[k] + 1e-12:
                z[k], changed = b, True
        if z[0] > z0 + 1e-9 or z[-1] > z1 + 1e-9:
            return False
        if not changed:
            return True
    return False


def bound(sc, w):
    """The least glide excess over the track of waypoints w (None: not even at 1)."""
    H = sc.safe_height
    m = len(w)
    d = [math.hypot(w[k + 1][0] - w[k][0], w[k + 1][1] - w[k][1]) for k in range(m - 1)]
    seg = [math.dist(w[k], w[k + 1]) for k in range(m - 1)]
    total = sum(seg)
    take_off = min(H / (0.5 * climb_limit(w[0][2])), 0.1 * total)
    landing = min(H / (0.5 * glide_drop(w[-1][2])), 0.1 * total)
    floor, along = [], 0.0
    for k in range(m):
        req = max(0.0, min(H, along * H / max(take_off, 1e-12), (total - along) * H / max(landing, 1e-12)))
        floor.append(sc.height(w[k][0], w[k][1]) + req)
        if k + 1 < m:
            along += seg[k]
    z0, z1 = w[0][2], w[-1][2]
    if lowest_profile(floor, d, z0, z1, 0.0):
        return 0.0
    lo, hi = 0.0, 1.0
    if not lowest_profile(floor, d, z0, z1, hi):
        return None
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        if lowest_profile(floor, d, z0, z1, mid):
            hi = mid
        else:
            lo = mid
    return hi


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("planner")
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    sc = evoprog.load_scenario(a.scenario)
    planner = int(a.planner, 16) if a.planner.startswith("0x") else a.planner
    failed, saved, unknown = 0, 0, 0
    for seed in range(a.seed, a.seed + a.runs):
        r = evoprog.plan(sc, planner, seed)
        b = bound(sc, r.waypoints)
        violated = {k: round(v, 3) for k, v in r.constraints.items() if v}
        print(seed, "success" if r.success else "failed", violated, "bound", None if b is None else round(b, 3))
        if not r.success:
            failed += 1
            saved += b is not None and b <= 0.1
            unknown += b is None
    print(f"{a.runs} runs, {failed} failed; of those, {saved} have a height profile over their own track "
          f"within the success rule's 0.1 (bound <= 0.1), {unknown} none even at a glide excess of 1")


if __name__ == "__main__":
    main()
