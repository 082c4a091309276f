#!/usr/bin/python3
"""Can a scenario be flown inside EP's path model, and how sharply must it turn?

A dynamic programme over the mission corridor in the rotated frame (docs/model.md:
x_R from the start to the goal, |y_R| within the mission range Δd when the map has
no threats: the scenario's range_margin, or d/10), with x_R monotone as in the genome of a path. A state is
(x_R column, y_R, z); a step of DX along x_R may move y_R by at most DY (the
steepest heading off the start-goal line, atan(DY/DX)) and z by slopes between
the glide limit beta (minus a tolerance: the success rule forgives one violation
of at most 0.1) and the climb limit alpha; z keeps the safe height over the
ground, with the take-off and landing funnel of docs/model.md. The answer is
whether the goal is reached on the ground, and one path that does it, for each
DY asked. The limits are the constants of the paper's heights (beta = -0.3257,
alpha = 0.4211 near the ground); the ground is interpolated bilinearly as in
Terrain::height. An approximation for a question (docs/results-bench.md, "The
high mountain"), not part of the product: a grid terrain, no threats, no
no-fly zones; conservative, since every step of DX must keep the clearance
where the model checks waypoints only (near the take-off a small DY can
fail where real paths succeed); y_R moves in steps of 1.

Usage: scripts/corridor-feasibility.py SCENARIO.json [--dy 2 4 6 24] [--tolerance 0.1]
"""
import argparse
import json
import math
import sys

import numpy as np

ALPHA, BETA = 0.4211, -0.3257


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--dx", type=float, default=2.0, help="step along x_R (map units)")
    ap.add_argument("--dy", type=float, nargs="+", default=[2, 3, 4, 6, 24],
                    help="largest y_R change per step (the heading limit)")
    ap.add_argument("--tolerance", type=float, default=0.0,
                    help="glide violation allowed (0.1: the success rule's tolerance)")
    ap.add_argument("--path", action="store_true", help="print one feasible path per DY")
    a = ap.parse_args()
    sc = json.load(open(a.scenario))
    t = sc["terrain"]
    if t.get("kind") != "grid" or sc.get("radars") or sc.get("missiles") or sc.get("no_fly_zones"):
        sys.exit(f"{a.scenario}: terrain.kind must be \"grid\" and the map free of threats for this script")
    cols, rows, sp = t["cols"], t["rows"], t["spacing"]
    x0, y0 = t["origin"]
    H = np.array(t["heights"], float).reshape(rows, cols)
    hs = sc.get("uav", {}).get("safe_height", 2.0)

    def ground(x, y):
        gx = np.clip((np.asarray(x) - x0) / sp, 0, cols - 1)
        gy = np.clip((np.asarray(y) - y0) / sp, 0, rows - 1)
        i = np.minimum(np.floor(gx).astype(int), cols - 2)
        j = np.minimum(np.floor(gy).astype(int), rows - 2)
        fx, fy = gx - i, gy - j
        return (H[j, i] * (1 - fx) * (1 - fy) + H[j, i + 1] * fx * (1 - fy) + H[j + 1, i] * (1 - fx) * fy +
                H[j + 1, i + 1] * fx * fy)

    (sx, sy), (gx_, gy_) = sc["start"][:2], sc["goal"][:2]
    d = math.hypot(gx_ - sx, gy_ - sy)
    c, s = (gx_ - sx) / d, (gy_ - sy) / d
    world = lambda xr, yr: (sx + xr * c - yr * s, sy + xr * s + yr * c)
    margin = sc.get("range_margin", d / 10)
    xs = np.append(np.arange(0, d - a.dx / 2, a.dx), d)
    ys = np.arange(-math.floor(margin), math.floor(margin) + 1e-9, 1.0)
    top = float(H.max()) + 4 * hs
    zs = np.arange(0, top, 0.25)
    beta = BETA - a.tolerance
    z_start, z_goal = float(ground(sx, sy)), float(ground(gx_, gy_))
    l_to, l_ld = hs / (ALPHA / 2), hs / (abs(BETA) / 2)
    print(f"{a.scenario}: d = {d:.1f}, corridor |y_R| <= {ys[-1]:.0f}, start z {z_start:.2f}, goal z {z_goal:.2f}, "
          f"glide limit {beta:.3f}")
    for dy in a.dy:
        reach = [np.zeros((len(ys), len(zs)), bool)]
        iy0 = int(np.argmin(abs(ys)))
        reach[0][iy0, int(np.argmin(abs(zs - z_start)))] = True
        ok = True
        for k in range(1, len(xs)):
            hx = xs[k] - xs[k - 1]
            wx, wy = world(xs[k], ys)
            req = hs * min(1.0, xs[k] / l_to, (d - xs[k]) / l_ld)
            floor_z = ground(wx, wy) + req
            prev, nxt = reach[-1], np.zeros_like(reach[-1])
            for jy2 in np.nonzero(prev.any(axis=1))[0]:
                zsrc = zs[prev[jy2]]
                for jy in range(len(ys)):
                    if abs(ys[jy] - ys[jy2]) > dy:
                        continue
                    hd = math.hypot(hx, ys[jy] - ys[jy2])
                    lo, hi = zsrc[:, None] + beta * hd - 1e-9, zsrc[:, None] + ALPHA * hd + 1e-9
                    nxt[jy] |= ((zs[None, :] >= lo) & (zs[None, :] <= hi)).any(axis=0)
            nxt &= zs[None, :] >= floor_z[:, None] - 1e-9
            reach.append(nxt)
            if not nxt.any():
                ok = False
                break
        at_goal = ok and reach[-1][iy0][np.abs(zs - z_goal) <= 0.3].any()
        print(f"DY {dy:g} per DX {a.dx:g} (heading <= {math.degrees(math.atan2(dy, a.dx)):.0f} deg): "
              f"{'flyable' if at_goal else 'not flyable'}" +
              ("" if ok else f" (no state left at x_R = {xs[len(reach) - 1]:.1f})"))
        if at_goal and a.path:
            jy = iy0
            iz = int(np.nonzero(reach[-1][iy0] & (np.abs(zs - z_goal) <= 0.3))[0][0])
            path = [(xs[-1], ys[jy], zs[iz])]
            for k in range(len(xs) - 1, 0, -1):
                hx, best = xs[k] - xs[k - 1], None
                for jy2 in range(len(ys)):
                    if abs(ys[jy2] - ys[jy]) > dy:
                        continue
                    hd = math.hypot(hx, ys[jy] - ys[jy2])
                    for iz2 in np.nonzero(reach[k - 1][jy2])[0]:
                        if beta * hd - 1e-9 <= zs[iz] - zs[iz2] <= ALPHA * hd + 1e-9:
                            cand = (abs(ys[jy2] - ys[jy]), jy2, iz2)
                            best = cand if best is None or cand < best else best
                _, jy, iz = best
                path.append((xs[k - 1], ys[jy], zs[iz]))
            for xr, yr, z in reversed(path):
                wx, wy = world(xr, yr)
                print(f"  x_R {xr:6.1f}  y_R {yr:5.1f}  z {z:6.2f}  ground {float(ground(wx, wy)):6.2f}")


if __name__ == "__main__":
    main()
