#!/usr/bin/env python3
"""Move local-frame positions made over a ballpark-placed mesh onto the datum-aware frame.

Before issue 23's fix (commit 281a186, src/environment/geo_frame.cpp) a mesh in a projected CRS
went to the local frame by proj_create_crs_to_crs(CRS, "+proj=tmerc +lat_0=.. +lon_0=.. +k=1
+x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs +type=crs"): an ellipsoid but no datum, so PROJ
used a "Ballpark geographic offset" (no datum shift). Now the mesh goes CRS -> EPSG:4326 by
PROJ's best operation, then through the same tmerc with +datum=WGS84. A position planned in
the old frame (x north, y east) over the old mesh is moved to the new frame so that it lies on
the same bathymetric feature: old local -> file CRS (inverse of the old operation) -> new local.

  Run ONCE per track (it rewrites the file in place; a second run shifts it again):
  .venv/bin/python tools/replace_track_datum.py --crs EPSG:28992 --origin 51.4439,3.5976 \
      tracks/western_scheldt_inbound.csv           # rewrites the x,y columns in place
  .venv/bin/python tools/replace_track_datum.py ... --point=-769.6,2893.1   # one point (old frame)
"""

import argparse
import math
import sys

from pyproj import Transformer


def frame(lat, lon, datum):
    return (f"+proj=tmerc +lat_0={lat:.10f} +lon_0={lon:.10f} +k=1 +x_0=0 +y_0=0 "
            f"{datum} +units=m +no_defs +type=crs")


class Mover:
    def __init__(self, crs, lat, lon):
        # Old: one operation from the file CRS straight to the ellipsoid-only frame (ballpark).
        self.old = Transformer.from_crs(crs, frame(lat, lon, "+ellps=WGS84"), always_xy=True)
        # New: file CRS -> WGS 84 (best operation) -> frame on the WGS 84 datum.
        self.to_wgs = Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
        self.to_frame = Transformer.from_crs("EPSG:4326", frame(lat, lon, "+datum=WGS84"),
                                             always_xy=True)
        if "allpark" not in self.old.description:
            sys.exit(f"old operation is not the ballpark one: {self.old.description}")
        if "allpark" in self.to_wgs.description:
            sys.exit(f"new operation is a ballpark one: {self.to_wgs.description}")

    def describe(self):
        return f"old: {self.old.description}; new: {self.to_wgs.description}"

    def move(self, north, east):
        xe, yn = self.old.transform(east, north, direction="INVERSE")  # file CRS (e, n)
        lon, lat = self.to_wgs.transform(xe, yn)
        e2, n2 = self.to_frame.transform(lon, lat)
        return n2, e2


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--crs", required=True)
    ap.add_argument("--origin", required=True, help="LAT,LON of the frame origin (deg)")
    ap.add_argument("--point", action="append", default=[], help="X,Y (north, east) to move")
    ap.add_argument("track", nargs="?", help="track CSV (x [m],y [m],...) rewritten in place")
    a = ap.parse_args()
    lat, lon = (float(v) for v in a.origin.split(","))
    m = Mover(a.crs, lat, lon)
    print(m.describe(), file=sys.stderr)
    for p in a.point:
        x, y = (float(v) for v in p.split(","))
        nx, ny = m.move(x, y)
        print(f"{x},{y} -> {nx:.1f},{ny:.1f} (dx {nx - x:+.2f} m, dy {ny - y:+.2f} m)")
    if a.track:
        with open(a.track) as f:
            lines = f.read().splitlines()
        out, shifts = [], []
        for line in lines:
            cols = line.split(",")
            try:
                x, y = float(cols[0]), float(cols[1])
            except (ValueError, IndexError):
                out.append(line)  # header, column names
                continue
            nx, ny = m.move(x, y)
            shifts.append((nx - x, ny - y))
            out.append(",".join([f"{nx:.4f}", f"{ny:.4f}"] + cols[2:]))
        with open(a.track, "w") as f:
            f.write("\n".join(out) + "\n")
        dx = [s[0] for s in shifts]
        dy = [s[1] for s in shifts]
        d = [math.hypot(*s) for s in shifts]
        print(f"{len(shifts)} waypoints: dx {min(dx):+.2f}..{max(dx):+.2f} m, "
              f"dy {min(dy):+.2f}..{max(dy):+.2f} m, |d| {min(d):.2f}..{max(d):.2f} m")


if __name__ == "__main__":
    main()
