#!/usr/bin/env bash
# evoprog bench: every suite at tiny sizes writes its report, its CSV and its
# figures, and they parse; bad options are refused before any work.
set -u
ep="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1"; cat "$tmp/out"; fail=1; fi; }
check_fails() { if eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1 (exit 0)"; fail=1; elif ! grep -q -- "$3" "$tmp/out"; then echo "FAIL $1: no '$3' in: $(cat "$tmp/out")"; fail=1; fi; }
check "help" "$ep bench --help && $ep bench density --help"
check_fails "unknown planner" "$ep bench density --planner nope --output $tmp/x" "unknown planner 'nope'"
check_fails "no runs" "$ep bench terrain --runs 0 --output $tmp/x" "at least one run"
check_fails "bad budget" "$ep bench terrain --budget 1parsec --output $tmp/x" "--budget"
check_fails "missing maps" "$ep bench terrain --data $tmp/none --output $tmp/x" "not found"
check_fails "missing planner file" "$ep bench terrain --planner $tmp/none.json --output $tmp/x" "none.json"
[ ! -e "$tmp/x/terrain/report.md" ] || { echo "FAIL a refused run wrote a report"; fail=1; }
# A planner file as a row (e.g. evoprog tune's), named by its stem, in every mode.
cp "$(dirname "$0")/../../examples/general-planner.json" "$tmp/tuned.json"
check "planner file row" "$ep bench terrain --quick --runs 1 --anytime-runs 1 --budget 1s --planner $tmp/tuned.json --threads 2 --output $tmp/f -q"
python3 - "$tmp/f/terrain/runs.csv" <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
per = {}
for r in rows: per[(r["scenario"], r["planner"], r["mode"])] = per.get((r["scenario"], r["planner"], r["mode"]), 0) + 1
planners = {p for _, p, _ in per}
modes = {m for _, p, m in per if p == "tuned"}
if planners != {"tuned", "EP"} or modes != {"native", "uniform", "equal-time", "anytime"}:
    print("FAIL planner file row:", planners, modes); sys.exit(1)
PY
# The missions suite: --planner rows fly the missions too (native and at EP's time), and
# --evolve-missions K evolves each map's planner on its own mission and K-1 random ones.
check_fails "no evolve missions" "$ep bench missions --evolve-missions 0 --output $tmp/x" "--evolve-missions 0"
check_fails "missions: no anytime curves" "$ep bench missions --anytime-runs 3 --output $tmp/x" "--anytime-runs"
check_fails "evolve missions outside missions" "$ep bench terrain --evolve-missions 3 --output $tmp/x" "--evolve-missions"
check "missions rows" "$ep bench missions --quick --runs 2 --budget 1s --planner jade --evolve-missions 3 --threads 2 --output $tmp/m -q"
python3 - "$tmp/m/missions" <<'PY' || fail=1
import csv, glob, json, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "runs.csv"))))
got = {(r["planner"], r["mode"]) for r in rows}
want = {(p, m) for p in ("ga", "jade", "EP") for m in ("native", "equal-time")}
if got != want: print("FAIL missions rows:", sorted(got)); sys.exit(1)
files = glob.glob(os.path.join(d, "*-evolved.json"))
if len(files) != 4 or any(json.load(open(f))["missions"] != 3 for f in files):
    print("FAIL --evolve-missions 3: planner files", [(f, json.load(open(f))["missions"]) for f in files]); sys.exit(1)
if "and 2 random ones" not in open(os.path.join(d, "report.md")).read(): print("FAIL report lacks the evolution's missions"); sys.exit(1)
PY
# Every suite, tiny: one run per budget, one anytime run per limit, 1 s of evolution, GA and EP only.
check "bench all" "$ep bench all --quick --runs 1 --anytime-runs 1 --budget 1s --planner ga --threads 2 --view --output $tmp/b -q"
python3 - "$tmp/b" <<'PY' || fail=1
import csv, os, re, sys, xml.dom.minidom
root = sys.argv[1]
ok = True
def fail(msg):
    global ok
    print("FAIL", msg); ok = False
expected = {"density": 4, "terrain": 4, "missions": 4, "comparison": 6}
for suite, maps in expected.items():
    d = os.path.join(root, suite)
    rows = list(csv.DictReader(open(os.path.join(d, "runs.csv"))))
    planners = {r["planner"] for r in rows}
    if planners != {"ga", "EP"}: fail(f"{suite}: planners {planners}")
    if len({r["scenario"] for r in rows}) != maps: fail(f"{suite}: {len({r['scenario'] for r in rows})} maps, not {maps}")
    for r in rows:
        if not r["seed"].isdigit() or float(r["wall_s"]) <= 0 or r["success"] not in "01": fail(f"{suite}: bad row {r}")
    modes = {r["mode"] for r in rows}
    want = {"native", "equal-time"} if suite == "missions" else {"native", "uniform", "equal-time", "anytime"}
    if modes != want: fail(f"{suite}: modes {modes}")
    if suite == "missions":
        # The original at EP's time flies the same missions, under one limit per map: EP's median wall time.
        for m in {r["scenario"] for r in rows}:
            ends = lambda mode: sorted((r["run"], r["start_x"], r["goal_y"]) for r in rows
                                       if r["scenario"] == m and r["planner"] == "ga" and r["mode"] == mode)
            if ends("native") != ends("equal-time"): fail(f"missions {m}: equal-time missions differ from native")
            lim = {float(r["limit_s"]) for r in rows if r["scenario"] == m and r["mode"] == "equal-time"}
            walls = sorted(float(r["wall_s"]) for r in rows if r["scenario"] == m and r["planner"] == "EP" and r["mode"] == "native")
            n = len(walls)
            med = (walls[(n - 1) // 2] + walls[n // 2]) / 2
            if len(lim) != 1 or abs(lim.pop() - med) > 2e-5 * med: fail(f"missions {m}: limit {lim} is not EP's median {med}")
    if suite != "missions":
        # Per map and planner: native + uniform + equal-time (1 run each) + 6 anytime limits.
        per = {}
        for r in rows: per[(r["scenario"], r["planner"])] = per.get((r["scenario"], r["planner"]), 0) + 1
        if set(per.values()) != {9}: fail(f"{suite}: runs per map and planner {set(per.values())}")
        limits = {float(r["limit_s"]) for r in rows if r["mode"] == "anytime"}
        if limits != {0.005, 0.01, 0.02, 0.05, 0.1, 0.2}: fail(f"{suite}: anytime limits {limits}")
    report = open(os.path.join(d, "report.md")).read()
    needles = ["command: `evoprog bench", "master seed 1", "SR % [95 % CI]", "U test p vs EP", "Fisher p vs EP"]
    if suite != "missions": needles.append("Goals (issue 8)")
    for needle in needles:
        if needle not in report: fail(f"{suite}: report lacks {needle!r}")
    if suite != "missions":
        # The goals table: a row per map with the paper's comparisons against the original (ga) and the
        # general planner (hhpso, not among these planners: "-").
        goals = report.split("## Goals (issue 8)")[1].split("\n## ")[0]
        cells = [[c.strip() for c in line.strip("|").split("|")] for line in goals.splitlines() if line.startswith("| ")]
        if len(cells) != maps + 1 or any(len(c) != 8 for c in cells): fail(f"{suite}: goals table {cells}")
        for c in cells[1:]:
            if not re.match(r"^(yes|no): F [0-9.]+ vs [0-9.]+, violation [0-9.e+-]+ vs [0-9.e+-]+$", c[6]) or c[7] != "-":
                fail(f"{suite}: goals row {c}")
    # Every figure and file the report links is in the folder.
    for link in re.findall(r"\]\(([^)#]+)\)", report):
        if "://" not in link and not os.path.exists(os.path.join(d, link)): fail(f"{suite}: report links {link}, not written")
    paper = {"density": "1.38", "terrain": "1.02", "missions": "7.49", "comparison": "96.5"}[suite]
    if paper not in report: fail(f"{suite}: the paper's figure {paper} is not in the report")
    views = [f for f in os.listdir(d) if f.startswith("view-") and f.endswith(".html")]
    if len(views) != maps: fail(f"{suite}: {len(views)} 3-D views, not {maps}")
    if suite == "missions":
        # The paper's figure: the original's and the evolved planner's paths on the first missions of each map;
        # the 3-D view shows mission 1 (run 0), its start in the view's frame (centred on the paper maps' bounds).
        for label in {r["scenario"] for r in rows}:
            m = label.replace(" ", "-")
            for who in ("original", "evolved"):
                if not os.path.exists(os.path.join(d, f"paths-{m}-{who}.svg")): fail(f"missions {m}: no map of the {who} planner")
            r0 = next(r for r in rows if r["scenario"] == label and r["run"] == "0")
            want = (float(r0["start_x"]) - 74.5, float(r0["start_y"]) - 49.5)
            got = re.search(r'"start":\[(-?[0-9.e+-]+),(-?[0-9.e+-]+),', open(os.path.join(d, f"view-{m}.html")).read())
            if not got or max(abs(float(got.group(k + 1)) - want[k]) for k in (0, 1)) > 2e-3:
                fail(f"missions {m}: the view's start {got and got.groups()} is not mission 1's {want}")
            if f"paths-{m}-evolved.svg" not in report: fail(f"missions {m}: the report does not link the paths")
    for f in views:
        if "http://" in open(os.path.join(d, f)).read() or "https://" in open(os.path.join(d, f)).read(): fail(f"{f}: an external URL")
    svgs = [f for f in os.listdir(d) if f.endswith(".svg")]
    if len(svgs) < maps: fail(f"{suite}: {len(svgs)} figures")
    for f in svgs: xml.dom.minidom.parse(os.path.join(d, f))
    for f in [f for f in os.listdir(d) if f.endswith("-uniform.json")]:
        import json
        slots = json.load(open(os.path.join(d, f)))["slots"]
        if "40" not in slots["#I"] or "1" not in slots["#P"]: fail(f"{f}: uniform planner not 1 x 40: {slots['#I']}, {slots['#P']}")
sys.exit(0 if ok else 1)
PY
[ $fail -eq 0 ] && echo "all bench checks pass"
exit $fail
