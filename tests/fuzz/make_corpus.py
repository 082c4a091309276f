#!/usr/bin/env python3
"""Writes the hand-made seeds of the fuzz corpus (tests/fuzz/corpus, docs/robustness.md):
tiny ESRI ASCII grids and GeoTIFFs, trimmed paper maps, broken JSON and genomes.
Seeds written by evoprog itself (plans, planner files, checkpoints) come from
tests/fuzz/make_corpus.sh. Run from the repository root: python3 tests/fuzz/make_corpus.py"""
import json
import os
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def put(target, name, data):
    d = os.path.join(ROOT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def geotiff(cols, rows, values, fmt="f", origin=(0.0, 3.0), cell=1.0, nodata=None):
    """A minimal strip GeoTIFF (little endian): one band, pixel scale and tie point."""
    bits = {"f": 32, "d": 64, "h": 16, "B": 8}[fmt]
    sformat = {"f": 3, "d": 3, "h": 2, "B": 1}[fmt]
    pixels = struct.pack("<%d%s" % (len(values), fmt), *values)
    entries = []  # (tag, type, count, payload bytes)
    S, L, D, A = 3, 4, 12, 2
    entries.append((256, S, 1, struct.pack("<H", cols)))
    entries.append((257, S, 1, struct.pack("<H", rows)))
    entries.append((258, S, 1, struct.pack("<H", bits)))
    entries.append((259, S, 1, struct.pack("<H", 1)))
    entries.append((262, S, 1, struct.pack("<H", 1)))
    entries.append((273, L, 1, None))  # strip offset, patched below
    entries.append((277, S, 1, struct.pack("<H", 1)))
    entries.append((278, S, 1, struct.pack("<H", rows)))
    entries.append((279, L, 1, struct.pack("<I", len(pixels))))
    entries.append((339, S, 1, struct.pack("<H", sformat)))
    entries.append((33550, D, 3, struct.pack("<3d", cell, cell, 0.0)))
    entries.append((33922, D, 6, struct.pack("<6d", 0, 0, 0, origin[0], origin[1], 0)))
    entries.append((34735, S, 8, struct.pack("<8H", 1, 1, 0, 1, 1024, 0, 1, 1)))
    if nodata is not None:
        entries.append((42113, A, len(nodata) + 1, nodata.encode() + b"\0"))
    entries.sort(key=lambda e: e[0])
    ifd_offset = 8
    ifd_size = 2 + 12 * len(entries) + 4
    extra = bytearray()
    extra_base = ifd_offset + ifd_size
    pix_offset = None
    blobs = []
    for tag, typ, count, payload in entries:
        if payload is None:
            blobs.append((tag, typ, count, None))
        elif len(payload) <= 4:
            blobs.append((tag, typ, count, payload.ljust(4, b"\0")))
        else:
            off = extra_base + len(extra)
            extra += payload
            if len(extra) % 2:
                extra += b"\0"
            blobs.append((tag, typ, count, struct.pack("<I", off)))
    pix_offset = extra_base + len(extra)
    out = bytearray(b"II*\0" + struct.pack("<I", ifd_offset))
    out += struct.pack("<H", len(blobs))
    for tag, typ, count, val in blobs:
        if val is None:
            val = struct.pack("<I", pix_offset)
        out += struct.pack("<HHI", tag, typ, count) + val
    out += struct.pack("<I", 0)
    out += extra
    out += pixels
    return bytes(out)


def ascii_grid(cols, rows, values, header_extra="", center=False, nodata=None):
    k = "center" if center else "corner"
    h = f"ncols {cols}\nnrows {rows}\nxll{k} 0\nyll{k} 0\ncellsize 1\n"
    if nodata is not None:
        h += f"NODATA_value {nodata}\n"
    h += header_extra
    lines = [" ".join(str(values[r * cols + c]) for c in range(cols)) for r in range(rows)]
    return h + "\n".join(lines) + "\n"


def trimmed(path, step):
    """A paper map with its grid subsampled every `step` cells (a smaller seed)."""
    d = json.load(open(path))
    t = d["terrain"]
    cols, rows = t["cols"], t["rows"]
    keep_c = list(range(0, cols, step))
    keep_r = list(range(0, rows, step))
    if keep_c[-1] != cols - 1:
        keep_c.append(cols - 1)
    if keep_r[-1] != rows - 1:
        keep_r.append(rows - 1)
    # Uniform spacing: cover the same bounds with len(keep) points.
    n_c = (cols - 1) // step + 2
    n_r = (rows - 1) // step + 2
    heights = []
    for j in range(n_r):
        for i in range(n_c):
            ci = min(i * step, cols - 1)
            rj = min(j * step, rows - 1)
            heights.append(t["heights"][rj * cols + ci])
    t.update(cols=n_c, rows=n_r, spacing=t["spacing"] * step, heights=heights)
    return json.dumps(d)


def main():
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    # DEMs the scenario seeds refer to (terrain kind "file", relative to corpus/dem).
    put("dem", "tiny.asc", ascii_grid(4, 4, list(range(16))))
    put("dem", "tiny.tif", geotiff(4, 4, [float(v) for v in range(16)], origin=(-0.5, 3.5)))

    put("ascii_grid", "tiny.asc", ascii_grid(4, 4, list(range(16))))
    put("ascii_grid", "center-nodata.asc", ascii_grid(3, 3, [1, -9999, 3, 4, 5, 6, 7, 8, 9], center=True, nodata=-9999))
    put("ascii_grid", "dxdy.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ndx 2\ndy 2\n1 2\n3 4\n")
    put("ascii_grid", "short.asc", "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n")
    put("ascii_grid", "huge-header.asc", "ncols 100000000\nnrows 100000000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1\n")
    put("ascii_grid", "overflow.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1e999 2\n3 -1e999\n")

    put("geotiff", "float32.tif", geotiff(4, 4, [float(v) for v in range(16)]))
    put("geotiff", "float64-nodata.tif", geotiff(3, 3, [1, -9999, 3, 4, 5, 6, 7, 8, 9], fmt="d", nodata="-9999"))
    put("geotiff", "int16.tif", geotiff(5, 2, list(range(10)), fmt="h", cell=2.5))
    put("geotiff", "byte.tif", geotiff(2, 2, [1, 2, 3, 4], fmt="B"))
    put("geotiff", "truncated.tif", geotiff(4, 4, [float(v) for v in range(16)])[:-20])

    # Scenarios: the sample and broken cases, trimmed paper maps, and hand-made breakers.
    for sub in ("cases", "cases/bad"):
        for n in sorted(os.listdir(os.path.join(repo, "data", sub))):
            if n.endswith(".json"):
                src = os.path.join(repo, "data", sub, n)
                data = open(src, "rb").read()
                if len(data) > 20000:
                    data = trimmed(src, 10).encode()
                put("scenario", sub.replace("/", "-") + "-" + n, data)
    for n in sorted(os.listdir(os.path.join(repo, "data", "paper"))):
        if n.endswith(".json"):
            put("scenario", "paper-" + n, trimmed(os.path.join(repo, "data", "paper", n), 10))
    base = {"format": 1, "bounds": {"x": [0, 3], "y": [0, 3]}, "start": [0, 0], "goal": [3, 3],
            "radars": [{"center": [1, 1], "radius": 0.5}], "missiles": [{"center": [2, 2], "radius": 0.5}],
            "no_fly_zones": [{"x": [1.5, 2], "y": [0, 0.5]}], "uav": {"safe_height": 1},
            "weights": [0.2, 0.2, 0.2, 0.2, 0.2]}
    for name, terrain in (("file-asc", {"kind": "file", "path": "tiny.asc"}),
                          ("file-tif", {"kind": "file", "path": "tiny.tif"}),
                          ("perlin", {"kind": "perlin", "seed": 3, "layers": [{"period": 1, "amplitude": 2}],
                                      "shape": {"root": 2, "power": 1.5}}),
                          ("grid", {"kind": "grid", "origin": [0, 0], "spacing": 1, "cols": 4, "rows": 4,
                                    "heights": list(range(16))})):
        put("scenario", "hand-" + name + ".json", json.dumps(dict(base, terrain=terrain)))
    grid = {"kind": "grid", "origin": [0, 0], "spacing": 1, "cols": 4, "rows": 4, "heights": list(range(16))}
    put("scenario", "hand-extensions.json", json.dumps(dict(base, terrain=grid, range_margin=0.5,
                                                            no_fly_rule="segments")))
    put("scenario", "hand-bad-no-fly-rule.json", json.dumps(dict(base, terrain=grid, no_fly_rule=["segments"])))
    put("scenario", "deep-nesting.json", "[" * 5000 + "]" * 5000)
    put("scenario", "number-overflow.json", json.dumps(dict(base, terrain={"kind": "perlin", "seed": 1, "layers": [
        {"period": 1, "amplitude": 1}]})).replace('"safe_height": 1', '"safe_height": 1e999'))
    put("scenario", "huge-integer.json", json.dumps(dict(base, terrain={"kind": "grid", "origin": [0, 0],
        "spacing": 1, "cols": 1e300, "rows": 4, "heights": []})))
    put("scenario", "infinite-bounds.json", json.dumps(dict(base, bounds={"x": [-1.7e308, 1.7e308], "y": [0, 3]},
        terrain={"kind": "perlin", "seed": 1, "layers": [{"period": 1, "amplitude": 1}]})))

    put("genome", "ga-bits", "0" * 32 + "1" * 32)
    put("genome", "hex", "0x0123456789abcdef")
    put("genome", "hex-long", "0x0123456789abcdef0")
    put("genome", "bad", "0xzz")
    put("genome", "empty", "")


if __name__ == "__main__":
    main()
