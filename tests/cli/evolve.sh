#!/usr/bin/env bash
# evoprog evolve / plan --planner-file / adapt: the evolved genome does not
# depend on the number of threads (model time), the evolved planner plans (and
# the independent checker accepts the path when it is there: $3), bad flags fail
# cleanly without output.
set -u
ep="$1"; checker="${3:-}"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1"; cat "$tmp/out"; fail=1; fi; }
check_fails() {
  if eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1 (exit 0)"; fail=1;
  elif ! grep -q -- "$3" "$tmp/out"; then echo "FAIL $1: no '$3' in: $(cat "$tmp/out")"; fail=1; fi
}
genome_of() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['genome'])" "$1"; }
small="--generations 3 --cluster 6 --repeats 1 --time model --seed 3 --final-repeats 2"

check "help evolve" "$ep evolve --help"
check "help adapt" "$ep adapt --help"
check "evolve 1 thread" "$ep evolve $small --threads 1 --output $tmp/t1.json --log $tmp/conv.csv --plot $tmp/conv.svg --map $tmp/map.png"
check "evolve 2 threads" "$ep evolve $small --threads 2 --output $tmp/t2.json --log $tmp/conv2.csv --plot $tmp/conv.png"
# Not only the genome: every generation's best and median F_EP and the evaluations are the same.
cut -d, -f1-4,8 "$tmp/conv.csv" >"$tmp/c1" 2>/dev/null; cut -d, -f1-4,8 "$tmp/conv2.csv" >"$tmp/c2" 2>/dev/null
cmp -s "$tmp/c1" "$tmp/c2" || { echo "FAIL threads change the convergence:"; diff "$tmp/c1" "$tmp/c2"; fail=1; }
if [ -s "$tmp/t1.json" ] && [ -s "$tmp/t2.json" ]; then
  g1=$(genome_of "$tmp/t1.json"); g2=$(genome_of "$tmp/t2.json")
  [ "$g1" = "$g2" ] && [ ${#g1} -eq 64 ] || { echo "FAIL threads change the genome: $g1 vs $g2"; fail=1; }
  python3 - "$tmp/t1.json" "$tmp/conv.csv" <<'PY' || fail=1
import csv, json, sys
p = json.load(open(sys.argv[1]))
for k in ("format", "kind", "genome", "genome_hex", "slots", "scores", "seeds", "scenarios", "missions", "options",
          "onboard", "version", "time_mode"):
    if k not in p: print("FAIL planner.json lacks", k); sys.exit(1)
if p["kind"] != "evoprog-planner" or p["missions"] != 1 or p["seeds"]["master"] != 3 or p["time_mode"] != "model":
    print("FAIL planner.json fields", p["kind"], p["missions"], p["seeds"], p["time_mode"]); sys.exit(1)
if not {"evolution", "rescored"} <= set(p["scores"]) or len(p["slots"]) != 32:
    print("FAIL planner.json scores/slots"); sys.exit(1)
rows = list(csv.DictReader(open(sys.argv[2])))
if [int(r["generation"]) for r in rows] != [0, 1, 2, 3] or float(rows[-1]["best_f_ep"]) < float(rows[0]["best_f_ep"]):
    print("FAIL convergence log", rows); sys.exit(1)
PY
else
  echo "FAIL evolve outputs missing"; fail=1
fi
for f in conv.csv conv.svg conv.png map.png; do [ -s "$tmp/$f" ] || { echo "FAIL no $f"; fail=1; }; done

# The evolved planner plans, and the checker accepts the result.
check "scenario for plan" "$ep scenario --preset default --seed 1 --output $tmp/default.json"
check "plan --planner-file" "$ep plan $tmp/default.json --planner-file $tmp/t1.json --seed 2 --output $tmp/plan.json -q"
if [ -f "$checker" ]; then
  check "plan checked" "python3 $checker $tmp/default.json $tmp/plan.json"
else
  echo "note: no independent checker at '$checker': the evolved plan is not checked here"
fi
grep -q '"evolved"' "$tmp/plan.json" || { echo "FAIL plan result is not named evolved"; fail=1; }
check_fails "planner-file excludes genome" "$ep plan --planner-file $tmp/t1.json --genome 0x1" "excludes"
echo '{"format": 1, "kind": "evoprog-planner"}' >"$tmp/broken.json"
check_fails "broken planner file" "$ep plan --planner-file $tmp/broken.json" "broken.json: genome: missing"

# Bad flags: a clear message naming the flag, non-zero exit, no output file.
bad() {
  rm -f "$tmp/bad.json"
  check_fails "$1" "$ep evolve --generations 3 --repeats 1 --seed 3 $2 --output $tmp/bad.json" "$3"
  [ ! -e "$tmp/bad.json" ] || { echo "FAIL $1 wrote an output"; fail=1; }
}
bad "budget abc" "--budget abc" "--budget abc"
bad "budget unit" "--budget 5parsecs" "unknown unit"
bad "expected time" "--expected-time 0ms" "--expected-time 0ms"
bad "weights" "--w1 0.5 --w2 0.2" "sum to 1"
bad "time mode" "--time wall" "--time wall"
bad "cluster" "--cluster 1" "--cluster 1"
bad "onboard" "--onboard nope" "unknown planner 'nope'"
bad "missing scenario" "$tmp/none.json" "none.json"
bad "plot format" "--plot $tmp/c.jpg" "unknown plot format"
bad "resume without checkpoint" "--resume" "--checkpoint"
bad "resume missing file" "--resume --checkpoint $tmp/none-ck.json" "none-ck.json"
bad "preset seeds" "--preset dense --preset-seeds 5-2" "--preset-seeds 5-2"
bad "final candidates" "--final-candidates 0" "--final-candidates 0"
bad "resample top" "--resample-top -1" "--resample-top -1"
bad "final race" "--final-race -1" "--final-race -1"
bad "final race repeats" "--final-race-repeats 0" "--final-race-repeats 0"
[ ! -e "$tmp/c.jpg" ] || { echo "FAIL wrote c.jpg"; fail=1; }

# Several presets: every preset with every seed of the range, in that order.
check "evolve two presets" "$ep evolve --preset case1 --preset case2 --preset-seeds 7-8 --generations 1 --cluster 2 --repeats 1 --final-repeats 1 --final-candidates 1 --resample-top 0 -q --output $tmp/presets.json"
python3 - "$tmp/presets.json" <<'PY' || fail=1
import json, sys
p = json.load(open(sys.argv[1]))
src = [s["source"] for s in p["scenarios"]]
want = ["preset case1 seed 7", "preset case1 seed 8", "preset case2 seed 7", "preset case2 seed 8"]
if src != want or p["missions"] != 4 or p["options"]["resample_top"] != 0 or p["options"]["final_candidates"] != 1:
    print("FAIL presets planner.json", src, p["missions"], p["options"]); sys.exit(1)
PY

# --generations: 30 by default, until the budget when --budget is given alone;
# the race adds its runs to the reported planner's fresh score.
tiny="--cluster 2 --repeats 1 --resample-top 0 --final-repeats 2 --final-candidates 3 -q"
check "evolve default generations" "$ep evolve $tiny --final-race 2 --final-race-repeats 3 --output $tmp/g30.json"
check "evolve budget alone" "$ep evolve $tiny --final-race 0 --budget 1s --output $tmp/gbudget.json"
python3 - "$tmp/g30.json" "$tmp/gbudget.json" <<'PY' || fail=1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
if a["options"]["generations"] != 30 or a["generations"] != 30 or b["options"]["generations"] != 0:
    print("FAIL generations", a["options"]["generations"], a["generations"], b["options"]["generations"]); sys.exit(1)
if (a["options"]["final_race"], a["options"]["final_race_repeats"], a["scores"]["rescored"]["runs"]) != (2, 3, 5):
    print("FAIL race", a["options"], a["scores"]["rescored"]); sys.exit(1)
if b["options"]["final_race"] != 0 or b["scores"]["rescored"]["runs"] != 2:
    print("FAIL no race", b["options"], b["scores"]["rescored"]); sys.exit(1)
PY

# calibrate writes a rates file; evolve --model-rates evolves under it, the
# same genome from the same seed and rates, and records the rates it used.
check "calibrate" "$ep calibrate --preset case1 -o $tmp/rates.json"
grep -q "^calibrated   evaluations x" "$tmp/out" || { echo "FAIL calibrate output"; cat "$tmp/out"; fail=1; }
python3 - "$tmp/rates.json" "$tmp/rates-fixed.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
if r.get("format") != "evoprog-model-rates-1" or r.get("scenarios") != ["case1-1"] or not all(
        r[k] > 0 for k in ("evaluation_scale", "operator_scale", "call_scale")):
    print("FAIL rates file", r); sys.exit(1)
# Fixed rates, so that the two evolutions below are the same whatever the machine measured.
json.dump({"format": "evoprog-model-rates-1", "evaluation_scale": 2.0, "operator_scale": 3.0, "call_scale": 5.0},
          open(sys.argv[2], "w"))
PY
check "evolve --model-rates" "$ep evolve $tiny --generations 2 --final-race 0 --seed 4 --model-rates $tmp/rates-fixed.json --output $tmp/mr1.json"
check "evolve --model-rates again" "$ep evolve $tiny --generations 2 --final-race 0 --seed 4 --model-rates $tmp/rates-fixed.json --output $tmp/mr2.json"
python3 - "$tmp/mr1.json" "$tmp/mr2.json" <<'PY' || fail=1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
if a["options"]["model_rates"] != {"evaluation_scale": 2.0, "operator_scale": 3.0, "call_scale": 5.0}:
    print("FAIL recorded rates", a["options"]["model_rates"]); sys.exit(1)
if a["genome"] != b["genome"] or a["scores"] != b["scores"]:
    print("FAIL the same rates and seed gave", a["genome"], b["genome"]); sys.exit(1)
PY
echo '{"format": "evoprog-model-rates-1", "evaluation_scale": 1, "operator_scale": 1, "call_scale": 0}' >"$tmp/rates-bad.json"
check_fails "bad rates file" "$ep evolve $tiny --model-rates $tmp/rates-bad.json --output $tmp/no.json" "rates-bad.json: call_scale"
check_fails "missing rates file" "$ep evolve $tiny --model-rates $tmp/none.json --output $tmp/no.json" "none.json"
check_fails "rates and calibrate" "$ep evolve $tiny --model-rates $tmp/rates-fixed.json --calibrate" "excludes"
[ ! -e "$tmp/no.json" ] || { echo "FAIL wrote a planner from a bad rates file"; fail=1; }
# --calibrate measures twice, at the start and when the generations end, and
# says which rates the planner file took (docs/speed.md "A second calibration").
check "evolve --calibrate" "$ep evolve $tiny --generations 1 --final-race 0 --calibrate --output $tmp/cal.json"
grep -q "^recalibrated evaluations x.*the first calibration's .* ms, evaluations x" "$tmp/out" ||
  { echo "FAIL recalibration output"; cat "$tmp/out"; fail=1; }

# adapt: the comparison table.
check "adapt" "$ep adapt --generations 2 --cluster 4 --repeats 1 --final-repeats 2 --seed 5 --output $tmp/adapt.json --map $tmp/adapt.svg"
for w in "constraints \[g1, g2, g3, h1, h2\]" "^original " "^evolved " "SR" "mean F"; do
  grep -q -- "$w" "$tmp/out" || { echo "FAIL adapt table lacks '$w'"; cat "$tmp/out"; fail=1; }
done
[ -s "$tmp/adapt.json" ] && [ -s "$tmp/adapt.svg" ] || { echo "FAIL adapt outputs"; fail=1; }

[ $fail -eq 0 ] && echo "all evolve checks pass"
exit $fail
