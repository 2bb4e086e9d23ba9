#!/usr/bin/python3
"""The towing-tank grid map of thesis 4.2.3.5 and its full-scale bathymetry.

Thesis 4.2.3.5: a 45 x 450 pixel map at 0.2 m per pixel (9 m x 90 m) with the tank walls and
four obstacles; start (22, 22), end (290, 22) pixels. The thesis shows the obstacles only in a
figure (Fig. 4.12(a), Fig. 6.30) and prints no coordinates, so the four obstacles here are
ftsim's design in the spirit of those figures: discs of radius 1.0 m, alternately 1.2 m to
either side of the tank centreline, 12 m apart (x = 15, 27, 39, 51 m), so that the path weaves
between them as the thesis's curved path does. The tank (thesis Table 6.1,
../shared/data/towing_tank.csv): 7.0 m wide, 87.5 m long; walls of 1 m (5 pixels) on the sides
and at the ends, so the water is 35 x 438 pixels (7.0 m x 87.6 m).

Frame (docs/path_planning.md): x (north) up the image = along the tank, y (east) to the right =
across; origin at the image's lower-left corner. The thesis's "initial heading 90 deg" is along
the tank in its (landscape) figure; here along the tank is x, i.e. heading 0.

Writes
  config/maps/towing_tank.png                 (45 wide x 450 tall, white water, black walls)
  bathymetry/towing_tank_obstacles_full_scale.asc
      the same pixels Froude-scaled x 75 for the 1/75 LNG carrier (15 m cells): water 14.4 m
      deep (20 % UKC of the 12.0 m draft, as bathymetry/towing_tank_full_scale.xml), walls and
      obstacles land (bed 5 m above the datum).
Run: /usr/bin/python3 tools/make_tank_map.py  (from the repository root)
"""
import struct
import zlib

import numpy as np

PX = 0.2          # m per pixel (model scale)
ROWS, COLS = 450, 45
WALL = 5          # pixels
END_WALL_TOP = 443  # rows (x index) >= this are the far end wall: water x in [1.0, 88.6) m
OBSTACLES = [(15.0, 5.7, 1.0), (27.0, 3.3, 1.0), (39.0, 5.7, 1.0), (51.0, 3.3, 1.0)]  # x, y, r (m)
SCALE = 75.0
DEPTH_FULL = 14.4
LAND = -5.0


def water_mask():
    """mask[i, j]: i along x (north, from the bottom), j along y (east)."""
    m = np.ones((ROWS, COLS), dtype=bool)
    m[:, :WALL] = False
    m[:, COLS - WALL:] = False
    m[:WALL, :] = False
    m[END_WALL_TOP:, :] = False
    xc = (np.arange(ROWS) + 0.5) * PX
    yc = (np.arange(COLS) + 0.5) * PX
    X, Y = np.meshgrid(xc, yc, indexing="ij")
    for x, y, r in OBSTACLES:
        m[(X - x) ** 2 + (Y - y) ** 2 <= r * r] = False
    return m


def write_png(path, grey):
    """8-bit greyscale PNG, first row = top of the image."""
    h, w = grey.shape
    raw = b"".join(b"\x00" + grey[r].astype(np.uint8).tobytes() for r in range(h))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(
            ">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def main():
    m = water_mask()
    image = np.where(m, 255, 0)[::-1, :]  # top image row = northernmost
    write_png("config/maps/towing_tank.png", image)
    cell = PX * SCALE
    with open("bathymetry/towing_tank_obstacles_full_scale.asc", "w") as f:
        f.write(f"ncols {COLS}\nnrows {ROWS}\nxllcorner 0\nyllcorner 0\ncellsize {cell:g}\n")
        for i in range(ROWS - 1, -1, -1):  # first row = northernmost
            f.write(" ".join(f"{DEPTH_FULL:g}" if w else f"{LAND:g}" for w in m[i]) + "\n")


if __name__ == "__main__":
    main()
