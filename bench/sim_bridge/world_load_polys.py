#!/usr/bin/env python3
"""Buildings for the world-load benchmark, written deterministically from the blocks of
a netgenerate grid (nodes every LENGTH m from 0 to (N-1) * LENGTH on both axes), the way
polyconvert writes OSM footprints: per block four buildings (rectangles and L shapes,
with `building:levels` or `height` params like OSM) and one ignored landuse polygon.

  usage: world_load_polys.py <grid.number> <grid.length m> <out.poly.xml>
"""
import sys

n, length, out = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
MARGIN_M = 25.0  # clear of three 3.2 m lanes each way plus the junction
with open(out, "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n<additional>\n')
    k = 0
    for i in range(n - 1):
        for j in range(n - 1):
            x0, y0 = i * length + MARGIN_M, j * length + MARGIN_M
            side = (length - 2 * MARGIN_M) / 2.0  # four lots per block
            f.write(f'    <poly id="landuse_{i}_{j}" type="landuse.residential" color="200,200,200" '
                    f'fill="1" layer="-1" shape="{x0:.2f},{y0:.2f} {x0 + 2 * side:.2f},{y0:.2f} '
                    f'{x0 + 2 * side:.2f},{y0 + 2 * side:.2f} {x0:.2f},{y0 + 2 * side:.2f}"/>\n')
            for a in range(2):
                for b in range(2):
                    lx, ly, s = x0 + a * side + 5.0, y0 + b * side + 5.0, side - 10.0
                    if k % 3 == 0:  # L shape, closed like polyconvert writes it
                        pts = [(lx, ly), (lx + s, ly), (lx + s, ly + s / 2), (lx + s / 2, ly + s / 2),
                               (lx + s / 2, ly + s), (lx, ly + s), (lx, ly)]
                    else:
                        pts = [(lx, ly), (lx + s, ly), (lx + s, ly + s), (lx, ly + s), (lx, ly)]
                    shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)
                    kind = "building.house" if k % 2 else "building.apartments"
                    f.write(f'    <poly id="b{k}" type="{kind}" color="255,230,230" fill="1" '
                            f'layer="-1" shape="{shape}">\n')
                    if k % 4 == 1:
                        f.write(f'        <param key="height" value="{8 + k % 20}"/>\n')
                    elif k % 4 == 2:
                        f.write(f'        <param key="building:levels" value="{1 + k % 8}"/>\n')
                    f.write("    </poly>\n")
                    k += 1
    f.write("</additional>\n")
