#!/usr/bin/python3
"""Peers against EP's evolved planners at full size (issue 12, docs/peers-ompl-irace.md).

Runs every planner on every map for the given seeds through the Python
bindings (`evoprog.plan`, as `evoprog plan` does), appends one JSON line per run
to --runs-file (a run already in the file is not run again, so an interrupted
measure resumes), then prints per map a table: SR with its Wilson 95 %
interval, mean and median F, mean threat (f3 + f4), mean wall time, the
two-sided Fisher exact p of SR and the Mann-Whitney p of F against the map's
EP planner (evoprog.stats, the reports' own statistics).

  PYTHONPATH=build/python scripts/peers-full.py --seeds 1-100 --runs-file runs.jsonl \\
      --map case1 preset:case1:1 docs/results/comparison-2026-12-16/case-1-evolved.json \\
      --map terrain-1 data/paper/terrain-1.json docs/results/terrain-2026-12-15/basic-scenario-evolved.json \\
      --peer ompl-prmstar --peer-seconds 0.3

Peers run to --peer-seconds of wall time (their budget; 0 for a planner file
of EP's kind, e.g. irace's, which has its own ending); EP's planners to their
own ending (model time). Only /usr/bin/python3 has numpy, which the
bindings need.
"""
import argparse
import json
import os
import statistics
import sys

import evoprog


def seeds_arg(text):
    a, _, b = text.partition("-")
    lo, hi = int(a), int(b or a)
    if lo < 1 or hi < lo:
        raise argparse.ArgumentTypeError(f"--seeds: want FIRST-LAST with 1 <= FIRST <= LAST, got {text!r}")
    return list(range(lo, hi + 1))


def scenario_arg(text):
    """A scenario file, or preset:NAME:SEED (evoprog.preset)."""
    if text.startswith("preset:"):
        _, name, seed = (text.split(":") + ["1"])[:3]
        return evoprog.preset(name, int(seed))
    return evoprog.load_scenario(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--map", nargs=3, action="append", required=True, metavar=("LABEL", "SCENARIO", "EP_PLANNER"),
                    help="a map: its label, scenario file and EP's planner file for it")
    ap.add_argument("--peer", action="append", default=[],
                    help="a planner to compare: a registry name or a planner file (repeatable)")
    ap.add_argument("--peer-seconds", type=float, default=0.3,
                    help="the peers' wall-time budget per run (0: each peer's own ending)")
    ap.add_argument("--seeds", type=seeds_arg, default=seeds_arg("1-100"), help="user seeds FIRST-LAST")
    ap.add_argument("--runs-file", required=True, help="JSON lines of every run (appended; resumes)")
    ap.add_argument("--report-only", action="store_true", help="run nothing; print the tables of --runs-file")
    args = ap.parse_args()
    if not args.peer_seconds >= 0:
        ap.error(f"--peer-seconds: must be 0 or more, got {args.peer_seconds}")
    for p in args.peer:
        if p.endswith(".json") and not os.path.isfile(p):
            ap.error(f"--peer: planner file {p!r} does not exist")
    for label, scn, epf in args.map:
        for f, what in ((scn, "scenario"), (epf, "EP planner")):
            if not f.startswith("preset:") and not os.path.isfile(f):
                ap.error(f"--map {label}: {what} file {f!r} does not exist")

    done = set()
    runs = []
    if os.path.exists(args.runs_file):
        with open(args.runs_file) as fh:
            text = fh.read()
        lines = text.split("\n")
        if lines and lines[-1] and not args.report_only:
            # A run cut off while it was written (the process was killed): dropped, and run again.
            print(f"{args.runs_file}: dropping an unfinished last line ({len(lines[-1])} characters)", file=sys.stderr)
            with open(args.runs_file, "w") as fh:
                fh.write(text[: len(text) - len(lines[-1])])
            lines[-1] = ""
        for k, line in enumerate(lines, 1):
            if not line:
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                sys.exit(f"{args.runs_file}:{k}: not a JSON line ({e})")
            runs.append(r)
            done.add((r["map"], r["planner"], r["seed"]))

    if not args.report_only:
        rows = [("EP", None)] + [(p, p) for p in args.peer]
        total = len(args.map) * len(rows) * len(args.seeds)
        with open(args.runs_file, "a") as out:
            n = 0
            for label, scn, epf in args.map:
                scenario = scenario_arg(scn)
                for name, reg in rows:
                    for s in args.seeds:
                        n += 1
                        if (label, name, s) in done:
                            continue
                        if reg is None:
                            res = evoprog.plan(scenario, epf, seed=s)
                        else:
                            res = evoprog.plan(scenario, reg, seed=s, max_seconds=args.peer_seconds)
                        obj = res.objectives
                        r = {"map": label, "planner": name, "seed": s, "success": bool(res.success),
                             "fitness": res.fitness, "threat": obj["radar"] + obj["missile"],
                             "time_s": res.time_s, "model_time_s": res.model_time_s,
                             "constraints": dict(res.constraints)}
                        out.write(json.dumps(r) + "\n")
                        out.flush()
                        runs.append(r)
                        print(f"\r[{n}/{total}] {label} {name} seed {s}   ", end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)

    report(runs, [m[0] for m in args.map])


def report(runs, maps):
    st = evoprog.stats
    for label in maps:
        by = {}
        for r in runs:
            if r["map"] == label:
                by.setdefault(r["planner"], []).append(r)
        if not by:
            continue
        ep_runs = by.get("EP", [])
        print(f"\n### {label}\n")
        print("| planner | runs | SR % [Wilson 95 %] | mean F | median F | threat | mean time (ms) | Fisher p (SR vs EP) | MWU p (F vs EP) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for name in ["EP"] + sorted(k for k in by if k != "EP"):
            rs = by.get(name)
            if not rs:
                continue
            k, n = sum(r["success"] for r in rs), len(rs)
            rate, lo, hi = st.wilson(k, n)
            f = [r["fitness"] for r in rs]
            if name != "EP" and ep_runs:
                ke = sum(r["success"] for r in ep_runs)
                fp = f"{st.fisher_exact_p(ke, len(ep_runs), k, n):.3g}"
                mp = f"{st.mann_whitney_p([r['fitness'] for r in ep_runs], f):.3g}"
            else:
                fp = mp = ""
            print(f"| {name} | {n} | {100 * rate:.0f} [{100 * lo:.0f}, {100 * hi:.0f}] | {statistics.fmean(f):.4f} | "
                  f"{statistics.median(f):.4f} | {statistics.fmean(r['threat'] for r in rs):.3f} | "
                  f"{1000 * statistics.fmean(r['time_s'] for r in rs):.1f} | {fp} | {mp} |")


if __name__ == "__main__":
    main()
