#!/usr/bin/env python3
"""Fits atan(t) = t * P(t^2) on [0, 1], P of degree 9, to the minimax error by
Lawson's iteratively reweighted least squares on Chebyshev nodes, and prints
the coefficients (highest first, as src/evaluation/paper_cost.cpp uses them)
and the largest error on a fine grid. Needs numpy (Debian python3-numpy).

    /usr/bin/python3 scripts/fit-atan.py
"""
import numpy as np

DEGREE = 9
N = 4000
t = np.cos(np.pi * (np.arange(N) + 0.5) / N) * 0.5 + 0.5
A = np.vstack([t * (t * t) ** j for j in range(DEGREE + 1)]).T
w = np.ones(N)
for _ in range(200):
    c, *_ = np.linalg.lstsq(A * np.sqrt(w)[:, None], np.arctan(t) * np.sqrt(w), rcond=None)
    e = A @ c - np.arctan(t)
    w *= np.abs(e) + 1e-300
    w /= w.sum()
grid = np.linspace(0, 1, 200001)
p = sum(c[j] * grid * (grid * grid) ** j for j in range(DEGREE + 1))
print("coefficients of s^9 .. s^0:", ", ".join(repr(float(x)) for x in c[::-1]))
print("max |error| on [0, 1]: %.3g rad" % np.max(np.abs(p - np.arctan(grid))))
