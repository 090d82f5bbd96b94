#!/usr/bin/env python3
"""Writes town.osm: a small made-up town as an OpenStreetMap XML extract (not real
data, nothing downloaded), the input of `coopsim scenario import-osm`.

About 600 x 500 m around 50.9375 N, 6.9603 E: a primary road east-west (4 lanes west of
the centre, 2 east of it), a secondary road north-south, a single-lane roundabout
(junction=roundabout) where they meet, residential streets (30 km/h, one of them
one-way, one dead end), a service lane, a footway and a park that the importer must
drop, and ~60 buildings (some L-shaped) tagged with height (plain, decimal or with a
" m" unit), building:levels, both, or nothing. Deterministic: a fixed seed, fixed
rounding; run `python3 make_osm_extract.py > town.osm`.

Building ways 5001-5006 carry fixed tags that tests/sim_bridge/osm_import_test.cpp
checks; the rest are drawn from the seeded generator.
"""
import math
import random

LAT0, LON0 = 50.9375, 6.9603
M_PER_DEG_LAT = 111320.0
M_PER_DEG_LON = M_PER_DEG_LAT * math.cos(math.radians(LAT0))
ROUNDABOUT_R = 24.0
XS = (-300.0, -150.0, 0.0, 150.0, 300.0)  # vertical streets (x = -300 / 300: town edge)
YS = (-250.0, -120.0, 0.0, 120.0, 250.0)  # horizontal streets (y = +-250: town edge)


def warp(x, y):
    """Bends the straight plan into gently curved streets (continuous, small slope)."""
    return x + 7.0 * math.sin(y / 85.0), y + 5.0 * math.sin(x / 110.0 + 0.5)


class Osm:
    def __init__(self):
        self.nodes = {}  # (x, y) rounded to 0.1 m -> id
        self.node_list = []
        self.ways = []
        self.node_tags = {}  # id -> [(k, v)]
        self.next_node = 1

    def node(self, x, y):
        key = (round(x, 1), round(y, 1))
        if key not in self.nodes:
            nid = self.next_node
            self.next_node += 1
            self.nodes[key] = nid
            wx, wy = warp(x, y)
            self.node_list.append((nid, LAT0 + wy / M_PER_DEG_LAT, LON0 + wx / M_PER_DEG_LON))
        return self.nodes[key]

    def way(self, wid, pts, tags):
        self.ways.append((wid, [self.node(x, y) for x, y in pts], tags))

    def write(self):
        lats = [n[1] for n in self.node_list]
        lons = [n[2] for n in self.node_list]
        out = ["<?xml version='1.0' encoding='UTF-8'?>",
               "<osm version='0.6' generator='coopsim make_osm_extract.py'>",
               f"  <bounds minlat='{min(lats):.7f}' minlon='{min(lons):.7f}' "
               f"maxlat='{max(lats):.7f}' maxlon='{max(lons):.7f}'/>"]
        for nid, lat, lon in sorted(self.node_list):
            head = f"  <node id='{nid}' version='1' visible='true' lat='{lat:.7f}' lon='{lon:.7f}'"
            tags = self.node_tags.get(nid)
            if not tags:
                out.append(head + "/>")
                continue
            out += [head + ">"] + [f"    <tag k='{k}' v='{v}'/>" for k, v in tags] + ["  </node>"]
        for wid, refs, tags in self.ways:
            out.append(f"  <way id='{wid}' version='1' visible='true'>")
            out += [f"    <nd ref='{r}'/>" for r in refs]
            out += [f"    <tag k='{k}' v='{v}'/>" for k, v in tags]
            out.append("  </way>")
        out.append("</osm>")
        return "\n".join(out) + "\n"


def polyline(a, b, step=50.0):
    """Points from a to b (inclusive) every ~step metres, so the warp shows as curves."""
    n = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / step)))
    return [(a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n) for i in range(n + 1)]


def street(start, end, cuts):
    """A straight street through every crossing in `cuts` (shared nodes)."""
    pts = [start]
    for c in sorted(cuts, key=lambda p: math.hypot(p[0] - start[0], p[1] - start[1])) + [end]:
        pts += polyline(pts[-1], c)[1:]
    return pts


def roads(osm):
    r = ROUNDABOUT_R
    ring = [(r * math.cos(2 * math.pi * k / 16), r * math.sin(2 * math.pi * k / 16))
            for k in range(16)]
    osm.way(1000, ring + [ring[0]], [("highway", "secondary"), ("junction", "roundabout"),
                                     ("lanes", "1"), ("maxspeed", "30"), ("name", "Marktkreisel")])
    inner_x, inner_y = (-150.0, 150.0), (-120.0, 120.0)
    primary = [("highway", "primary"), ("maxspeed", "50"), ("name", "Hauptstraße")]
    osm.way(1001, street((-300.0, 0.0), ring[8], [(x, 0.0) for x in inner_x if x < 0]),
            primary + [("lanes", "4")])
    osm.way(1002, street(ring[0], (300.0, 0.0), [(x, 0.0) for x in inner_x if x > 0] + [(225.0, 0.0)]),
            primary + [("lanes", "2")])
    secondary = [("highway", "secondary"), ("lanes", "2"), ("maxspeed", "50"),
                 ("name", "Bahnhofstraße")]
    osm.way(1003, street((0.0, -250.0), ring[12], [(0.0, y) for y in inner_y if y < 0]), secondary)
    osm.way(1004, street(ring[4], (0.0, 250.0), [(0.0, y) for y in inner_y if y > 0]), secondary)
    res = [("highway", "residential"), ("maxspeed", "30")]
    osm.way(1010, street((-300.0, -120.0), (300.0, -120.0), [(x, -120.0) for x in XS[1:4]] + [(-75.0, -120.0)]),
            res + [("name", "Südring")])
    # One-way westbound.
    osm.way(1011, street((300.0, 120.0), (-300.0, 120.0), [(x, 120.0) for x in XS[1:4]]),
            res + [("oneway", "yes"), ("lanes", "1"), ("name", "Nordgasse")])
    for wid, x, name in ((1012, -150.0, "Westweg"), (1013, 150.0, "Ostweg")):
        osm.way(wid, street((x, -250.0), (x, 250.0), [(x, y) for y in (-120.0, 0.0, 120.0)]),
                res + [("name", name)])
    # Town-edge streets close the loops so trips can enter and leave everywhere.
    for wid, x in ((1014, -300.0), (1015, 300.0)):
        osm.way(wid, street((x, -120.0), (x, 120.0), [(x, 0.0)]),
                [("highway", "tertiary"), ("maxspeed", "50"), ("lanes", "2")])
    # A dead end and a service lane into a block, a footway (no cars), all real OSM staples.
    osm.way(1020, polyline((-75.0, -120.0), (-75.0, -190.0)), res + [("name", "Sackgasse")])
    osm.way(1021, polyline((225.0, 0.0), (225.0, 60.0)), [("highway", "service")])
    osm.way(1022, polyline((75.0, 120.0), (75.0, 190.0)), [("highway", "footway")])
    # Signalised crossings of the primary road with the residential streets.
    for x in inner_x:
        osm.node_tags[osm.node(x, 0.0)] = [("highway", "traffic_signals")]
    osm.way(1030, [(40.0, -230.0), (130.0, -230.0), (130.0, -140.0), (40.0, -140.0),
                   (40.0, -230.0)], [("leisure", "park"), ("name", "Stadtpark")])


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]


def l_shape(x0, y0, x1, y1, fx, fy):
    nx, ny = (x1 - x0) * fx, (y1 - y0) * fy  # notch at the upper right corner
    return [(x0, y0), (x1, y0), (x1, y1 - ny), (x1 - nx, y1 - ny), (x1 - nx, y1), (x0, y1), (x0, y0)]


FIXED = {  # tests check these: way id -> tags
    5001: [("building", "yes"), ("height", "12 m")],
    5002: [("building", "apartments"), ("building:levels", "5")],
    5003: [("building", "commercial"), ("height", "23.5")],
    5004: [("building", "yes")],  # no height hint: the importer's default
    5005: [("building", "office"), ("height", "31"), ("building:levels", "8")],  # height wins
    5006: [("building", "house"), ("building:levels", "2")],
}


def buildings(osm, rng):
    setback = 15.0  # from a street's centre line: carriageway + sidewalk
    wid = 5001
    for i in range(len(XS) - 1):
        for j in range(len(YS) - 1):
            bx0, bx1 = XS[i] + setback, XS[i + 1] - setback
            by0, by1 = YS[j] + setback, YS[j + 1] - setback
            lot_w, lot_h = (bx1 - bx0 - 6.0) / 2, (by1 - by0 - 6.0) / 2
            for k in range(4):
                x0 = bx0 + (k % 2) * (lot_w + 6.0)
                y0 = by0 + (k // 2) * (lot_h + 6.0)
                # Lots are 2 x 2 per block; each building fills part of its lot.
                w = lot_w * rng.uniform(0.55, 0.9)
                h = lot_h * rng.uniform(0.55, 0.9)
                bx = x0 if k % 2 == 0 else x0 + lot_w - w  # street front stays flush
                by = y0 if k // 2 == 0 else y0 + lot_h - h
                kind = rng.random()
                cx, cy = bx + w / 2, by + h / 2
                near_centre = math.hypot(cx, cy) < ROUNDABOUT_R + 45.0
                in_park = 30.0 < cx < 140.0 and -240.0 < cy < -130.0
                dead_end = abs(cx + 75.0) < w / 2 + 10.0 and -200.0 < cy < -110.0
                service = abs(cx - 225.0) < w / 2 + 10.0 and 0.0 < cy < 70.0
                footway = abs(cx - 75.0) < w / 2 + 6.0 and 110.0 < cy < 200.0
                if kind < 0.12 or near_centre or in_park or dead_end or service or footway:
                    continue  # a yard, the square, the park or a lane's room
                pts = (l_shape(bx, by, bx + w, by + h, rng.uniform(0.35, 0.55), rng.uniform(0.35, 0.55))
                       if kind < 0.35 else rect(bx, by, bx + w, by + h))
                if wid in FIXED:
                    tags = FIXED[wid]
                else:
                    btype = rng.choice(["yes", "yes", "yes", "house", "apartments", "retail"])
                    hint = rng.random()
                    tags = [("building", btype)]
                    if hint < 0.25:
                        tags.append(("height", str(rng.randint(6, 35))))
                    elif hint < 0.35:
                        tags.append(("height", f"{rng.randint(8, 30)} m"))
                    elif hint < 0.45:
                        tags.append(("height", f"{rng.uniform(5.0, 25.0):.1f}"))
                    elif hint < 0.8:
                        tags.append(("building:levels", str(rng.randint(1, 8))))
                osm.way(wid, [(round(x, 1), round(y, 1)) for x, y in pts],
                        tags + [("addr:housenumber", str(wid - 5000))])
                wid += 1


def main():
    rng = random.Random(20240515)
    osm = Osm()
    roads(osm)
    osm.next_node = max(osm.next_node, 10000)  # building nodes: their own id range
    buildings(osm, rng)
    print(osm.write(), end="")


if __name__ == "__main__":
    main()
