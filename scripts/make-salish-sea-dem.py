#!/usr/bin/env python3
"""Write data/dem/salish-sea-2431m.asc from matplotlib's topobathy sample.

The source is `topobathy.npz` of Debian's python-matplotlib-data package
(/usr/share/matplotlib/mpl-data/sample_data/): heights and depths in metres
(-1437 to 2205) on 120 x 91 points over 126.0-122.0 W, 48.0-50.0 N
(Vancouver Island, the Strait of Georgia, the Coast Mountains). Its latitudes
are spaced as on a Mercator map, so the grid is square in projected metres:
2431.3 m at the map's middle latitude, within 1.5 % across the map. This script
writes it as an ESRI ASCII grid of 2431 m cells, x east and y north in metres
from the south-west point, northern row first, land heights unchanged and
depths set to 0: a UAV flies over the sea's surface, not its floor, and the
3-D view draws heights <= 0 as sea (docs/view.md).

    /usr/bin/python3 scripts/make-salish-sea-dem.py [NPZ] [OUT]
"""
import math
import sys

import numpy as np

src = sys.argv[1] if len(sys.argv) > 1 else "/usr/share/matplotlib/mpl-data/sample_data/topobathy.npz"
out = sys.argv[2] if len(sys.argv) > 2 else "data/dem/salish-sea-2431m.asc"
d = np.load(src)
topo, lon, lat = d["topo"], d["longitude"], d["latitude"]
assert topo.shape == (lat.size, lon.size), topo.shape
assert np.all(np.diff(lat) > 0) and np.all(np.diff(lon) > 0)
# The east-west spacing at the middle latitude (an authalic-radius sphere).
R = 6371008.8
cell = math.radians(float(np.diff(lon).mean())) * R * math.cos(math.radians(float(lat.mean())))
cell = round(cell)
height = np.maximum(topo, 0.0)
rows = [" ".join(f"{v:.0f}" for v in height[j]) for j in range(lat.size - 1, -1, -1)]  # northern row first
text = (f"ncols {lon.size}\nnrows {lat.size}\nxllcenter 0\nyllcenter 0\ncellsize {cell}\n" + "\n".join(rows) + "\n")
open(out, "w").write(text)
print(f"{out}: {lon.size} x {lat.size} cells of {cell} m, land up to {topo.max():.0f}, sea on {(topo <= 0).mean():.1%}")
