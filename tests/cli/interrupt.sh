#!/usr/bin/env bash
# Interrupted runs keep their work (issue 13, docs/robustness.md), with real
# signals: SIGINT after the first checkpoint ends `evolve` with 130, a
# checkpoint and planner.json marked "interrupted": true; SIGTERM gives 143;
# --resume continues; a truncated checkpoint is refused and the previous one
# (ck.json.1) is used, saying so; a corrupted pair is refused with a message.
set -u
ep="$1"
tmp=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
flags="--cluster 6 --repeats 1 --seed 5 --final-repeats 2 --final-candidates 2 --threads 1 -q"
ck_generation() {
  local g
  g=$(grep -o '"generation":[0-9]*' "$1" 2>/dev/null | head -1 | cut -d: -f2)
  echo "${g:--1}"
}
# Starts a long evolution, waits for a checkpoint of generation >= $2, sends signal $1; sets rc.
interrupt() {
  "$ep" evolve --generations 1000 $flags --checkpoint "$tmp/ck.json" --output "$tmp/planner.json" \
    >"$tmp/run.out" 2>"$tmp/run.err" &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && [ "$(ck_generation "$tmp/ck.json")" -lt "$2" ]; do sleep 0.05; done
  kill -"$1" "$pid"
  wait "$pid"
  rc=$?
  pid=""
}
interrupted_flag() { python3 -c "import json,sys; print(json.load(open(sys.argv[1])).get('interrupted'))" "$1" 2>/dev/null; }

interrupt INT 1
check "SIGINT: exit 130 ($rc)" '[ $rc -eq 130 ]'
check "SIGINT: planner.json marked interrupted" '[ "$(interrupted_flag "$tmp/planner.json")" = True ]'
check "SIGINT: the checkpoint holds a complete generation" '[ "$(ck_generation "$tmp/ck.json")" -ge 1 ]'
check "SIGINT: the message says so" 'grep -q "interrupted  by SIGINT" "$tmp/run.out"'
check "SIGINT: plan with the interrupted planner" '"$ep" plan --planner-file "$tmp/planner.json" -q'

g=$(ck_generation "$tmp/ck.json")
"$ep" evolve --generations $((g + 1)) $flags --checkpoint "$tmp/ck.json" --resume --output "$tmp/resumed.json" \
  >"$tmp/resume.out" 2>&1
rc=$?
check "resume after SIGINT: exit 0 ($rc)" '[ $rc -eq 0 ]'
check "resume after SIGINT: not interrupted" '[ "$(interrupted_flag "$tmp/resumed.json")" = None ]'
check "resume: the previous checkpoint is kept as ck.json.1" '[ -s "$tmp/ck.json.1" ]'

# A truncated checkpoint: refused, the previous one used.
head -c 300 "$tmp/ck.json" >"$tmp/cut" && mv "$tmp/cut" "$tmp/ck.json"
g1=$(ck_generation "$tmp/ck.json.1")
"$ep" evolve --generations $((g1 + 1)) $flags --checkpoint "$tmp/ck.json" --resume >"$tmp/fallback.out" 2>&1
rc=$?
check "truncated checkpoint: falls back to ck.json.1 (exit $rc)" '[ $rc -eq 0 ]'
check "truncated checkpoint: says so" 'grep -q "is refused.*resumed from the previous checkpoint .*ck.json.1" "$tmp/fallback.out"'

# Both corrupted: refused with a message naming the file, exit 1.
echo '{"kind": "evoprog-checkpoint"' >"$tmp/ck.json"
echo 'garbage' >"$tmp/ck.json.1"
"$ep" evolve --generations 3 $flags --checkpoint "$tmp/ck.json" --resume >"$tmp/bad.out" 2>"$tmp/bad.err"
rc=$?
check "corrupted checkpoints: exit 1 ($rc)" '[ $rc -eq 1 ]'
check "corrupted checkpoints: the message names the file" 'grep -q "ck.json: not valid JSON" "$tmp/bad.err"'

# SIGTERM: 143.
rm -f "$tmp"/ck.json*
interrupt TERM 1
check "SIGTERM: exit 143 ($rc)" '[ $rc -eq 143 ]'
check "SIGTERM: planner.json marked interrupted" '[ "$(interrupted_flag "$tmp/planner.json")" = True ]'

# A second signal ends at once.
rm -f "$tmp"/ck.json* "$tmp/planner.json"
"$ep" evolve --generations 1000 $flags --checkpoint "$tmp/ck.json" --output "$tmp/planner.json" >/dev/null 2>&1 &
pid=$!
while kill -0 "$pid" 2>/dev/null && [ "$(ck_generation "$tmp/ck.json")" -lt 1 ]; do sleep 0.05; done
kill -INT "$pid"; kill -INT "$pid"
wait "$pid"
rc=$?
pid=""
check "two signals: exit 130 ($rc)" '[ $rc -eq 130 ]'

# bench: SIGINT during the first map's runs ends with 130 and keeps the
# completed runs in runs.csv (and writes no report that would show a part as the whole).
bench_args="bench terrain --quick --runs 20 --anytime-runs 1 --budget 1 --planner ga --threads 1 --output $tmp/b"
"$ep" $bench_args >"$tmp/bench.out" 2>"$tmp/bench.err" &
pid=$!
while kill -0 "$pid" 2>/dev/null && ! grep -q "runs: native" "$tmp/bench.err"; do sleep 0.05; done
kill -INT "$pid"
wait "$pid"
rc=$?
pid=""
rows=$(($(wc -l <"$tmp/b/terrain/runs.csv" 2>/dev/null || echo 1) - 1))
check "bench SIGINT: exit 130 ($rc)" '[ $rc -eq 130 ]'
check "bench SIGINT: runs.csv keeps the completed runs ($rows)" '[ "$rows" -ge 1 ] && [ "$rows" -lt 80 ]'
check "bench SIGINT: no report.md" '[ ! -e "$tmp/b/terrain/report.md" ]'
check "bench SIGINT: the message says so" 'grep -q "interrupted: $rows completed runs written to .*terrain/runs.csv by SIGINT" "$tmp/bench.err"'
check "bench SIGINT: the evolved planners are kept" 'ls "$tmp"/b/terrain/*-evolved.json >/dev/null 2>&1'

# --resume: the kept runs and planners are taken as they are, the rest runs,
# and the report covers the whole: 4 maps x 2 planners x (20 + 20 + 20 + 6 anytime).
cp "$tmp/b/terrain/runs.csv" "$tmp/kept.csv"
cp "$tmp"/b/terrain/basic-scenario-evolved.json "$tmp/kept.json"
"$ep" $bench_args --resume -q >"$tmp/resume.out" 2>&1
rc=$?
check "bench --resume: exit 0 ($rc)" '[ $rc -eq 0 ]'
check "bench --resume: the whole suite ($(($(wc -l <"$tmp/b/terrain/runs.csv") - 1)) runs)" \
  '[ "$(wc -l <"$tmp/b/terrain/runs.csv")" -eq $((4 * 2 * 66 + 1)) ]'
check "bench --resume: the kept runs are there as they were" \
  '[ "$(grep -c -x -F -f "$tmp/kept.csv" "$tmp/b/terrain/runs.csv")" -eq "$(wc -l <"$tmp/kept.csv")" ]'
check "bench --resume: the kept planner is not evolved again" 'cmp -s "$tmp/kept.json" "$tmp/b/terrain/basic-scenario-evolved.json"'
check "bench --resume: report.md" '[ -s "$tmp/b/terrain/report.md" ]'
"$ep" bench terrain --quick --runs 20 --anytime-runs 1 --budget 1 --planner ga --threads 1 --seed 9 \
  --output "$tmp/b" --resume -q >"$tmp/other.out" 2>&1
rc=$?
check "bench --resume with another seed: refused (exit $rc)" '[ $rc -ne 0 ] && grep -q "written with other settings" "$tmp/other.out"'
exit $fail
