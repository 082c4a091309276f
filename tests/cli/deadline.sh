#!/usr/bin/env bash
# `plan --deadline`: a planner with no bound of its own (10 populations of 600,
# 500 generations, greedy repair) stops at the deadline and returns a path.
set -u
ep="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
big=$(python3 - <<'PY'
# Bit 0 is the most significant (docs/genome.md): #P = 10 (bits 2-3), #I = 600
# (bits 4-6), End_param = 500 generations (bits 37-39), Rpar = greedy (bits 52-53).
def field(value, first, bits):
    return value << (64 - first - bits)
g = field(3, 2, 2) | field(7, 4, 3) | field(7, 37, 3) | field(1, 52, 2)
print('0x%016x' % g)
PY
)
if ! "$ep" genome explain "$big" | grep -q "600"; then echo "FAIL big genome: $("$ep" genome explain "$big")"; fail=1; fi
if ! timeout 60 "$ep" plan --genome "$big" --deadline 20ms --output "$tmp/p.json" >"$tmp/out" 2>&1; then
  echo "FAIL plan --deadline"; cat "$tmp/out"; fail=1
fi
grep -q "(deadline)" "$tmp/out" || { echo "FAIL no deadline status: $(cat "$tmp/out")"; fail=1; }
python3 -c "import json,sys; p=json.load(open('$tmp/p.json')); sys.exit(len(p['waypoints']) < 2)" ||
  { echo "FAIL no path"; fail=1; }
if "$ep" plan --deadline 5parsecs >"$tmp/out" 2>&1; then echo "FAIL bad deadline accepted"; fail=1; fi
grep -q -- "--deadline" "$tmp/out" || { echo "FAIL bad deadline message: $(cat "$tmp/out")"; fail=1; }
# Targets (planner/stop.hpp): the GA ends at its first successful generation,
# before its own 100, with status "target"; a huge F target ends it at once.
"$ep" plan --stop-on-success >"$tmp/out" 2>&1 || { echo "FAIL --stop-on-success"; cat "$tmp/out"; fail=1; }
grep -q "success      yes" "$tmp/out" && grep -Eq "[0-9]+ generations \(target\)" "$tmp/out" ||
  { echo "FAIL --stop-on-success output: $(cat "$tmp/out")"; fail=1; }
gens=$(sed -n 's/.* \([0-9]*\) generations (target).*/\1/p' "$tmp/out")
[ -n "$gens" ] && [ "$gens" -lt 100 ] || { echo "FAIL --stop-on-success ran $gens generations"; fail=1; }
"$ep" plan --stop-at-fitness 1e9 >"$tmp/out" 2>&1 && grep -q " 0 generations (target)" "$tmp/out" ||
  { echo "FAIL --stop-at-fitness: $(cat "$tmp/out")"; fail=1; }
if "$ep" plan --stop-at-fitness nan >"$tmp/out" 2>&1; then echo "FAIL --stop-at-fitness nan accepted"; fail=1; fi
grep -q -- "--stop-at-fitness" "$tmp/out" || { echo "FAIL nan message: $(cat "$tmp/out")"; fail=1; }
[ $fail -eq 0 ] && echo "deadline checks pass"
exit $fail
