#!/usr/bin/env bash
# evoprog bench spso --quick: the SPSO suite writes a report, a CSV of every
# run and a map; the CSV parses, has a row per planner and seed, and every
# cost is finite; bad input fails cleanly.
set -u
ep="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1"; cat "$tmp/out"; fail=1; fi; }
check_fails() {
  if eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1 (exit 0)"; fail=1;
  elif ! grep -q -- "$3" "$tmp/out"; then echo "FAIL $1: no '$3' in: $(cat "$tmp/out")"; fail=1; fi
}
mkdir "$tmp/out1"
check "help" "$ep bench spso --help"
check "quick" "$ep bench spso --scenario $root/data/spso/scenario-1.json --quick --runs 2 --evaluations 1000 --budget 3 --threads 1 --output $tmp/out1 --quiet"
for f in report.md runs.csv best-paths.svg; do
  [ -s "$tmp/out1/$f" ] || { echo "FAIL no $f"; fail=1; }
done
if [ -s "$tmp/out1/runs.csv" ]; then
  python3 - "$tmp/out1/runs.csv" "$tmp/out1/report.md" "$("$ep" planners)" <<'PY' || fail=1
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
planners = sorted({r["planner"] for r in rows})
need = {"ep-evolved", "ga", "cipso", "jade", "cipde", "mwps", "hsgwo", "hhpso"}
need |= {l.split()[0] for l in sys.argv[3].splitlines() if l.startswith("pagmo-")}
missing = need - set(planners)
assert not missing, f"planners missing from runs.csv: {missing}"
for p in planners:
    rs = [r for r in rows if r["planner"] == p]
    assert len(rs) == 2, f"{p}: {len(rs)} runs, expected 2"
    assert sorted(int(r["seed"]) for r in rs) == [1, 2], p
for r in rows:
    assert math.isfinite(float(r["cost"])), r
    # pagmo peers stop at the exact budget; ours at the end of the generation
    # that reaches it (a large initial population alone may pass a tiny budget).
    assert int(r["evaluations"]) > 0, r
    if r["planner"].startswith("pagmo-"):
        assert int(r["evaluations"]) <= 1000, r
    assert r["feasible"] in ("0", "1"), r
report = open(sys.argv[2]).read()
for word in ("4686.25", "4616.65", "| planner |", "evaluations per run", "seeds 1..2"):
    assert word in report, f"report.md lacks {word!r}"
for p in planners:
    assert f"| {p} |" in report, f"report.md lacks {p}"
PY
fi
# --output is created with its parents, as by the other suites; a file in the way fails.
check "new folder" "$ep bench spso --quick --runs 1 --evaluations 500 --budget 1 --no-pagmo --no-evolve --output $tmp/new/deeper --quiet"
[ -s "$tmp/new/deeper/report.md" ] || { echo "FAIL new folder: no report.md"; fail=1; }
touch "$tmp/afile"
check_fails "a file in the way" "$ep bench spso --quick --output $tmp/afile/x" "cannot create the folder"
check_fails "not an SPSO scenario" "$ep bench spso --quick --scenario $root/data/paper/random-1.json --output $tmp/out1" "cost_model"
exit $fail
