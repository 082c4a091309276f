#!/usr/bin/python3
"""Turns the rows of build/bin/evoprog_operator_rates into the per-operator
table of model time (src/planner/model_rates.cpp; docs/speed.md "The
operators' work, slot by slot").

Each row is the on-board GA or a variant of it that changes one slot, at 14
or 63 control points and 40 or 200 individuals, with evaluations made nearly
free: its wall time per individual and generation. The model of one
individual's work in one generation:

  base_a + base_b * genes + sum over the four slots (a_v + b_v * genes + c_v * N)

plus, for a repair (Rpar), its own work counted in genes and moves
(RepairWork, include/evoprog/planner/engine.hpp), and for the antibody
(Anti), its distances and the genes they read (ModelWork), fitted apart.

base_a + base_b * genes is the GA's own line through its two gene counts (at
40 individuals); a_v and b_v are a variant's difference from that line; c_v
(per individual of the population) is the difference between 200 and 40
individuals, kept for the slots whose work grows with the population (the
non-dominated sort, roulette selection), 0 elsewhere. It prints the C++
initialisers.

  build/bin/evoprog_operator_rates 9 > operators.csv
  /usr/bin/python3 scripts/fit-operator-rates.py operators.csv
"""
import collections
import csv
import sys

# Work per individual that grows with the population by more than this share
# between 40 and 200 individuals gets its c_v; below it is noise.
POPULATION_SHARE = 0.08


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    t = collections.defaultdict(dict)
    genes = sorted({int(r["genes"]) for r in rows})
    sizes = sorted({int(r["population"]) for r in rows})
    if len(genes) != 2 or len(sizes) != 2:
        sys.exit(f"{path}: expected two gene counts and two population sizes")
    g1, g2 = genes
    n1, n2 = sizes
    for r in rows:
        t[(r["slot"], int(r["value"]))][(int(r["genes"]), int(r["population"]))] = float(r["individual_s"])

    def line(key):
        v1, v2 = t[key][(g1, n1)], t[key][(g2, n1)]
        b = (v2 - v1) / (g2 - g1)
        return v1 - b * g1, b

    base_a, base_b = line(("base", 0))
    print(f"// base: {base_a:.3g} s + {base_b:.3g} s per gene")
    print(f"inline constexpr double kIndividualBase = {base_a:.3g}, kIndividualPerGene = {base_b:.3g};")
    default = {"Exploit": 0, "Explore": 2, "So": 0, "Se": 1}  # the GA's own values
    counts = {"Exploit": 9, "Explore": 8, "So": 4, "Se": 4}
    for slot, count in counts.items():
        entries = []
        for v in range(count):
            key = (slot, v) if (slot, v) in t else ("base", 0)
            a, b = line(key)
            da, db = a - base_a, b - base_b
            # Growth with the population, per extra individual, at both gene counts.
            grow = [(t[key][(g, n2)] - t[key][(g, n1)]) / (n2 - n1) for g in (g1, g2)]
            base_grow = [(t[("base", 0)][(g, n2)] - t[("base", 0)][(g, n1)]) / (n2 - n1) for g in (g1, g2)]
            c = sum(x - y for x, y in zip(grow, base_grow)) / 2
            if abs(c) * (n2 - n1) < POPULATION_SHARE * t[key][(g1, n1)]:
                c = 0.0
            entries.append(f"{{{da:.3g}, {db:.3g}, {c:.3g}}}")
            if key == ("base", 0) and v != default[slot]:
                sys.exit(f"{path}: no row for {slot}={v}")
        print(f"// {slot}: {{a, b, c}} per value")
        print(f"inline constexpr SlotRate k{slot}[] = {{{', '.join(entries)}}};")
    fit_counted(rows, t, "Rpar", ("repair_genes", "repair_moves"), ("kModelSecondsPerRepairGene",
                                                                    "kModelSecondsPerRepairMove"))
    fit_counted(rows, t, "Anti", ("antibody_pairs", "pair_genes"), ("kModelSecondsPerAntibodyPair",
                                                                   "kModelSecondsPerPairGene"))


def fit_counted(rows, t, slot, columns, names):
    """A slot's own counted work (Rpar: genes and moves, RepairWork; Anti:
    distances and the genes they read): a variant's excess over the GA, per
    individual, as r1 * count1 + r2 * count2 (least squares through 0 over
    the slot's variants, both gene counts and both population sizes)."""
    xs, ys = [], []
    for r in rows:
        if r["slot"] != slot or columns[0] not in r:
            continue
        key = (int(r["genes"]), int(r["population"]))
        xs.append((float(r[columns[0]]), float(r[columns[1]])))
        ys.append(float(r["individual_s"]) - t[("base", 0)][key])
    if not xs:
        return
    # Normal equations of the 2-parameter fit.
    s_gg = sum(g * g for g, _ in xs)
    s_gm = sum(g * m for g, m in xs)
    s_mm = sum(m * m for _, m in xs)
    s_gy = sum(g * y for (g, _), y in zip(xs, ys))
    s_my = sum(m * y for (_, m), y in zip(xs, ys))
    det = s_gg * s_mm - s_gm * s_gm
    r1 = (s_gy * s_mm - s_my * s_gm) / det
    r2 = (s_my * s_gg - s_gy * s_gm) / det
    print(f"// {slot}: {len(xs)} rows; residuals (s per individual): "
          + ", ".join(f"{y - r1 * g - r2 * m:.2g}" for (g, m), y in zip(xs, ys)))
    print(f"inline constexpr double {names[0]} = {r1:.3g};")
    print(f"inline constexpr double {names[1]} = {r2:.3g};")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
