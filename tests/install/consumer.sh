#!/usr/bin/env bash
# Installs the built evoprog ($1: its build folder) into an empty temporary
# prefix and builds and runs examples/consumer ($2: the source folder) against
# it with find_package(evoprog): the package files, the imported target and the
# umbrella header work outside the source tree.
set -euo pipefail
build="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
for f in include/evoprog/evoprog.hpp lib/cmake/evoprog/evoprogConfig.cmake lib/cmake/evoprog/evoprogConfigVersion.cmake \
         lib/cmake/evoprog/evoprogTargets.cmake bin/evoprog share/doc/evoprog/LICENSE share/doc/evoprog/library.md; do
  [ -e "$tmp/prefix/$f" ] || { echo "FAIL install lacks $f"; ls -R "$tmp/prefix" | head -50; exit 1; }
done
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src/examples/consumer" -B "$tmp/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" "${launcher[@]}" >"$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
out=$("$tmp/build/evoprog_consumer")
echo "$out"
grep -q "^fitness [0-9]" <<<"$out" || { echo "FAIL the consumer printed no fitness"; exit 1; }
# The same scenario file as the CLI reads, and its error naming the file.
"$tmp/build/evoprog_consumer" "$src/data/cases/p-two-walls.json" | grep -q "^fitness" || { echo "FAIL consumer on a file"; exit 1; }
if "$tmp/build/evoprog_consumer" "$src/data/cases/bad/missing-bounds.json" 2>"$tmp/err"; then
  echo "FAIL the consumer accepted a broken scenario"; exit 1
fi
grep -q "missing-bounds.json: bounds" "$tmp/err" || { echo "FAIL error: $(cat "$tmp/err")"; exit 1; }
# The installed CLI runs from the prefix.
"$tmp/prefix/bin/evoprog" --version
# The installed Python module (when the build has one) imports from the prefix
# alone, with Debian's interpreter, and plans.
if [ -d "$build/python" ] && ls "$build"/python/evoprog*.so >/dev/null 2>&1; then
  mod=$(find "$tmp/prefix" -name 'evoprog*.so' -path '*dist-packages*' | head -1)
  [ -n "$mod" ] || { echo "FAIL the Python module is not installed"; find "$tmp/prefix" | head -40; exit 1; }
  (cd "$tmp" && PYTHONPATH="$(dirname "$mod")" /usr/bin/python3 -c \
    'import evoprog, sys; r = evoprog.plan(planner="ga", seed=1); print("python module", evoprog.__file__, r.status); sys.exit(0 if r.waypoints.shape[1] == 3 else 1)') \
    || { echo "FAIL the installed Python module"; exit 1; }
  case "$mod" in "$tmp/prefix/lib/python3."*"/dist-packages/"*) ;; *) echo "FAIL module installed at $mod"; exit 1 ;; esac
fi
echo "the consumer builds and runs against the installed evoprog"
