#!/usr/bin/env bash
# The 3-D view (docs/view.md): `evoprog view` and `plan --view` write one
# self-contained HTML file, bad outputs are refused; then headless Chromium
# loads the view of the default scenario with two planners' paths from disk,
# with the network off: the page reports its first frame and no error, nothing
# is on the console, and a screenshot shows a drawn canvas with both path
# colours. Without chromium the browser part is skipped (exit 77).
set -u
ep="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1"; cat "$tmp/out"; fail=1; fi; }
check_fails() { if eval "$2" >"$tmp/out" 2>&1; then echo "FAIL $1 (exit 0)"; fail=1; elif ! grep -q -- "$3" "$tmp/out"; then echo "FAIL $1: no '$3' in: $(cat "$tmp/out")"; fail=1; fi; }

check "help view" "$ep view --help"
check "plan ga" "$ep plan -q --seed 2 --output $tmp/ga.json --view $tmp/ga.html"
check "plan mwps" "$ep plan -q --seed 2 --planner mwps --output $tmp/mwps.json"
check "view two plans" "$ep view --plan $tmp/ga.json --plan $tmp/mwps.json --output $tmp/view.html"
[ -s "$tmp/ga.html" ] && [ -s "$tmp/view.html" ] || { echo "FAIL view outputs"; fail=1; }
for bad in 'http://' 'https://' '//cdn' '<script src' '<link'; do
  ! grep -qF -- "$bad" "$tmp/view.html" || { echo "FAIL view.html contains '$bad'"; fail=1; }
done
check_fails "view format" "$ep view --output $tmp/v.htm" "unknown view format '.htm' (use .html)"
check_fails "plan view format" "$ep plan -q --view $tmp/v.png" "unknown view format"
check_fails "view missing folder" "$ep view --output $tmp/nodir/v.html" "folder '$tmp/nodir' does not exist"
check_fails "plan view missing folder" "$ep plan -q --view $tmp/nodir/v.html" "does not exist"
[ ! -e "$tmp/v.htm" ] && [ ! -e "$tmp/v.png" ] || { echo "FAIL wrote a refused output"; fail=1; }
[ $fail -eq 0 ] || exit $fail

chromium=${EVOPROG_CHROMIUM:-$(command -v chromium || true)}
if [ -z "$chromium" ] || [ ! -x "$chromium" ]; then
  echo "SKIP browser checks: chromium not found (apt-get install chromium)"
  exit 77
fi
# One fresh profile per run, no network (the proxy and resolver lead nowhere),
# WebGL on the CPU (SwiftShader).
browse() {
  local profile
  profile=$(mktemp -d "$tmp/profile.XXXX")
  timeout 180 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" \
    --proxy-server=127.0.0.1:9 --host-resolver-rules='MAP * ~NOTFOUND' \
    --use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr --v=0 "$@"
}
# The page's status (<body data-status="...">) and its console messages other
# than the GL driver's performance notes.
status_of() { grep -o '<body data-status="[^"]*"' "$1" | head -1 | sed 's/.*data-status="//; s/"$//'; }
console_of() { grep ':CONSOLE' "$1" | grep -v 'GL Driver Message' || true; }

browse --dump-dom "file://$tmp/view.html" >"$tmp/dom.html" 2>"$tmp/dom.log"
status=$(status_of "$tmp/dom.html")
echo "page status: $status"
case "$status" in ready*) ;; *) echo "FAIL page status '$status'"; fail=1 ;; esac
if [ -n "$(console_of "$tmp/dom.log")" ]; then echo "FAIL console:"; console_of "$tmp/dom.log"; fail=1; fi

# A click on a path shows its waypoint, also after the exaggeration changed (the page's #selftest).
browse --dump-dom "file://$tmp/view.html#selftest" >"$tmp/self.html" 2>"$tmp/self.log"
selftest=$(grep -o 'data-selftest="[^"]*"' "$tmp/self.html" | head -1)
echo "page selftest: $selftest"
[ "$(grep -o 'waypoint [0-9]* of [0-9]*' <<<"$selftest" | wc -l)" -eq 2 ] && grep -q 'clearance: .*required' <<<"$selftest" ||
  { echo "FAIL click on a path: '$selftest'"; fail=1; }
case "$(status_of "$tmp/self.html")" in ready*) ;; *) echo "FAIL selftest status"; fail=1 ;; esac
if [ -n "$(console_of "$tmp/self.log")" ]; then echo "FAIL console (selftest):"; console_of "$tmp/self.log"; fail=1; fi

# The checks can fail: a page with a script error is reported as such.
sed 's/const DATA = /const DATA = no_such_name || /' "$tmp/view.html" >"$tmp/broken.html"
browse --dump-dom "file://$tmp/broken.html" >"$tmp/broken-dom.html" 2>"$tmp/broken.log"
case "$(status_of "$tmp/broken-dom.html")" in error*no_such_name*) ;; *) echo "FAIL broken page not reported"; fail=1 ;; esac
console_of "$tmp/broken.log" | grep -q "Uncaught ReferenceError: no_such_name" || { echo "FAIL broken page: no console error"; fail=1; }

# The canvas alone ("#bare" hides the panels, whose swatches hold the path colours too).
browse --screenshot="$tmp/shot.png" --window-size=1200,800 --hide-scrollbars --virtual-time-budget=5000 \
  "file://$tmp/view.html#bare" >/dev/null 2>"$tmp/shot.log"
[ -z "${EVOPROG_VIEW_SHOT:-}" ] || cp "$tmp/shot.png" "$EVOPROG_VIEW_SHOT"
# The PNG decoded with the standard library only (zlib and the five row filters).
cat >"$tmp/check_png.py" <<'EOF'
import colorsys, re, struct, sys, zlib

def read_png(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat, w = 8, b'', 0
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and ctype in (2, 6), f'PNG depth {depth} type {ctype}'
            bpp = 3 if ctype == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), w * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], prev[x - bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, [(r[x], r[x + 1], r[x + 2]) for r in rows for x in range(0, stride, bpp)]

w, h, px = read_png(sys.argv[1])
page = open(sys.argv[2]).read()
background = max(set(px[::97]), key=px[::97].count)
drawn = sum(1 for p in px if max(abs(p[k] - background[k]) for k in range(3)) > 24)
distinct = len(set(px))
print(f'screenshot {w}x{h}: {100 * drawn / len(px):.0f}% drawn, {distinct} colours')
assert drawn > 0.2 * len(px), 'the canvas is (nearly) blank'
assert distinct > 500, 'too few colours for a shaded terrain'
if len(sys.argv) > 3:
    # check_png.py SHOT PAGE LO HI: the share of the canvas in the sea colour (a flat sea, lit
    # at 0.99 of its colour) lies in [LO, HI].
    sea = re.search(r'"sea":"(#[0-9a-f]{6})"', page).group(1)
    rgb = [int(sea[k:k + 2], 16) for k in (1, 3, 5)]
    share = sum(1 for p in px if max(abs(p[k] - rgb[k]) for k in range(3)) <= 12) / len(px)
    print(f'sea colour {sea}: {100 * share:.1f}% of the canvas')
    assert float(sys.argv[3]) <= share <= float(sys.argv[4]), f'sea share {share:.3f}'
    sys.exit(0)
colours = re.findall(r'"colour":"(#[0-9a-f]{6})"', page)
assert len(colours) == 2, colours
hsv = [colorsys.rgb_to_hsv(*(v / 255 for v in p)) for p in px]
for c in colours:
    th, ts, tv = colorsys.rgb_to_hsv(*(int(c[k:k + 2], 16) / 255 for k in (1, 3, 5)))
    n = sum(1 for hh, ss, vv in hsv if min(abs(hh - th), 1 - abs(hh - th)) < 0.035 and ss > 0.45 and vv > 0.25)
    print(f'path colour {c}: {n} pixels')
    assert n > 400, f'path colour {c} is missing'
EOF
check "screenshot shows terrain and both paths" "python3 $tmp/check_png.py $tmp/shot.png $tmp/view.html"
sed "s/^/  /" "$tmp/out"
if [ -n "$(console_of "$tmp/shot.log")" ]; then echo "FAIL console (screenshot):"; console_of "$tmp/shot.log"; fail=1; fi

# A real DEM with sea (examples/salish-sea.json) shows its coastline: the sea
# colour covers at least 2 % of the canvas (5 % measured); on the default scenario (no sea) it
# covers none, so the check can fail.
examples="$(cd "${2:-.}/.." && pwd)/examples"
check "view salish sea" "$ep view $examples/salish-sea.json --output $tmp/sea.html"
browse --screenshot="$tmp/sea.png" --window-size=1200,800 --hide-scrollbars --virtual-time-budget=5000 \
  "file://$tmp/sea.html#bare" >/dev/null 2>"$tmp/sea.log"
check "screenshot shows the sea" "python3 $tmp/check_png.py $tmp/sea.png $tmp/sea.html 0.02 1"
sed "s/^/  /" "$tmp/out"
check "default scenario shows no sea" "python3 $tmp/check_png.py $tmp/shot.png $tmp/view.html 0 0.01"
sed "s/^/  /" "$tmp/out"
if [ -n "$(console_of "$tmp/sea.log")" ]; then echo "FAIL console (sea):"; console_of "$tmp/sea.log"; fail=1; fi
[ $fail -eq 0 ] && echo "all view checks pass"
exit $fail
