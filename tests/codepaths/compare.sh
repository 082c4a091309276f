#!/bin/bash
# The hot loops give the same bits on every code path (src/core/vector_clones.hpp):
# the model dump of the library as built (the loader's choice of clone for this
# CPU) against builds of the same loops for one instruction set each, every one
# this CPU can run. $1 the directory of the dump binaries, $2 the data directory.
set -euo pipefail
bin=$1 data=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/evoprog_model_dump" "$data" > "$out/dispatch.txt"
lines=$(wc -l < "$out/dispatch.txt")
[ "$lines" -gt 1000 ] || { echo "model dump has only $lines lines"; exit 1; }
ran=0
for isa in x86-64 x86-64-v3 x86-64-v4; do
  exe="$bin/evoprog_model_dump_$isa"
  [ -x "$exe" ] || continue
  # The CPU flags each level needs beyond the one before (the x86-64 psABI).
  case $isa in
    x86-64-v3) need="avx avx2 bmi1 bmi2 f16c fma movbe" ;;
    x86-64-v4) need="avx avx2 bmi1 bmi2 f16c fma movbe avx512f avx512bw avx512cd avx512dq avx512vl" ;;
    *) need="" ;;
  esac
  missing=""
  for flag in $need; do grep -qw "$flag" /proc/cpuinfo || missing="$missing $flag"; done
  [ -z "$missing" ] || { echo "skip $isa: this CPU lacks$missing"; continue; }
  "$exe" "$data" > "$out/$isa.txt"
  if ! cmp -s "$out/dispatch.txt" "$out/$isa.txt"; then
    echo "FAIL: $isa differs from the dispatched build:"
    diff "$out/dispatch.txt" "$out/$isa.txt" | head -6
    exit 1
  fi
  echo "$isa: $lines evaluations, the same bits"
  ran=$((ran + 1))
done
[ "$ran" -gt 0 ] || { echo "no single-ISA build to compare"; exit 77; }
