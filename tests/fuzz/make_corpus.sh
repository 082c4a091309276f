#!/usr/bin/env bash
# Writes the corpus seeds evoprog writes itself (plan, planner file, checkpoint)
# into tests/fuzz/corpus, plus truncated copies. Usage: make_corpus.sh build/bin/evoprog
# The checkpoint's settings are the ones tests/fuzz/targets.cpp reads them with.
set -euo pipefail
cli=$(realpath "$1")
corpus=$(cd "$(dirname "$0")" && pwd)/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
"$cli" evolve --cluster 4 --generations 2 --repeats 1 --seed 1 --final-repeats 2 --final-candidates 2 --threads 1 \
  --checkpoint ck.json -o planner.json -q >/dev/null
"$cli" plan --planner-file planner.json -o plan.json -q
"$cli" plan -o plan-ga.json -q
"$cli" calibrate -o rates.json -q
mkdir -p "$corpus"/{plan,planner_file,rates_file,checkpoint}
for f in plan.json plan-ga.json; do
  cp $f "$corpus/plan/$f"
  head -c 500 $f >"$corpus/plan/truncated-$f"
done
cp planner.json "$corpus/planner_file/planner.json"
head -c 1000 planner.json >"$corpus/planner_file/truncated.json"
cp rates.json "$corpus/rates_file/rates.json"
head -c 90 rates.json >"$corpus/rates_file/truncated.json"
cp ck.json "$corpus/checkpoint/ck.json"
head -c 1500 ck.json >"$corpus/checkpoint/truncated.json"
sed 's/"generation":2/"generation":1e300/' ck.json >"$corpus/checkpoint/huge-generation.json"
sed 's/"cluster":\["0x[0-9a-f]*",/"cluster":[/' ck.json >"$corpus/checkpoint/short-cluster.json"
