#!/usr/bin/env bash
# The CLI's commands, help texts and errors.
set -u
ep="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1"; cat "$tmp/out"; fail=1; fi; }
check_fails() { if eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1 (exit 0)"; fail=1; elif ! grep -q -- "$3" "$tmp/out"; then echo "FAIL $1: no '$3' in: $(cat "$tmp/out")"; fail=1; fi; }
for c in plan scenario render planners "genome explain" calibrate; do check "help $c" "$ep $c --help"; done
check "plan default" "$ep plan --seed 3 --output $tmp/p.json --map $tmp/m.svg"
grep -q "success" "$tmp/out" || { echo "FAIL plan summary"; fail=1; }
[ -s "$tmp/p.json" ] && [ -s "$tmp/m.svg" ] || { echo "FAIL plan outputs"; fail=1; }
check "plan png" "$ep plan -q --map $tmp/m.png"
check "same seed same plan" "$ep plan -q --seed 3 --output $tmp/p2.json && python3 -c \"import json,sys; a=json.load(open('$tmp/p.json')); b=json.load(open('$tmp/p2.json')); sys.exit(a['waypoints']!=b['waypoints'])\""
check "scenario preset" "$ep scenario --preset dense --seed 4 --output $tmp/d.json"
check "plan generated" "$ep plan $tmp/d.json -q --output $tmp/d-plan.json && test -s $tmp/d-plan.json"
check "render two plans" "$ep render --plan $tmp/p.json --plan $tmp/p2.json --output $tmp/r.png"
check "scenario list" "$ep scenario --list"
check "planners" "$ep planners"
check "genome explain" "$ep genome explain 0x0620850534000000"
check "plan by genome" "$ep plan -q --genome 0x0620850534000000"
check_fails "wrong flag" "$ep plan --bogus" "bogus"
check_fails "wrong seed" "$ep plan --seed abc" "seed"
check_fails "unknown planner" "$ep plan --planner nope" "unknown planner 'nope'"
check_fails "bad genome" "$ep plan --genome 0xZZ" "not a hex digit"
check_fails "unknown preset" "$ep scenario --preset nope" "unknown preset"
check_fails "map format" "$ep plan -q --map $tmp/m.jpg" "unknown map format"
check_fails "missing folder" "$ep plan -q --output $tmp/nodir/p.json" "does not exist"
check_fails "missing scenario" "$ep plan $tmp/none.json" "none.json"
[ ! -e "$tmp/m.jpg" ] || { echo "FAIL wrote m.jpg"; fail=1; }
[ $fail -eq 0 ] && echo "all command checks pass"
exit $fail
