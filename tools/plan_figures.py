#!/usr/bin/python3
"""Pictures of docs/path_planning.md: runs `ftsim plan` on synthetic maps and draws the tracks.

Run from the repository root after building (build/ftsim):  /usr/bin/python3 tools/plan_figures.py
Writes docs/img/plan_methods.png, docs/img/plan_atfms.png, docs/img/plan_towing_tank.png,
docs/img/plan_panama.png (numpy only; the PNG writer of tools/make_tank_map.py).
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from make_tank_map import write_png  # noqa: E402

FTSIM = "build/ftsim"


def disc_map(rows, cols, discs):
    """free[i, j] (i north from the bottom), cell 1 m."""
    xc = np.arange(rows)[:, None] + 0.5
    yc = np.arange(cols)[None, :] + 0.5
    free = np.ones((rows, cols), dtype=bool)
    for x, y, r in discs:
        free &= (xc - x) ** 2 + (yc - y) ** 2 > r * r
    return free


def plan(map_png, start, goal, out, *args):
    subprocess.run([FTSIM, "plan", "--map", map_png, "--resolution", "1", "--start",
                    "%g,%g" % start, "--goal", "%g,%g" % goal, "--out", out, *args],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "track.csv")) as f:
        rows = [r for r in csv.reader(l for l in f if not l.startswith("#"))][1:]
    return [(float(r[0]), float(r[1])) for r in rows]


def canvas(free, scale):
    img = np.where(free[::-1, :, None], np.array([245, 245, 240]), np.array([40, 40, 40]))
    img = np.repeat(np.repeat(img, scale, axis=0), scale, axis=1).astype(np.uint8)
    return img


def draw(img, pts, colour, scale, rows, width=3):
    """Polyline of (x north, y east) metres (cell 1 m) onto an RGB image, x up."""
    h, w = img.shape[:2]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        n = int(max(abs(x1 - x0), abs(y1 - y0)) * scale * 2) + 2
        for t in np.linspace(0, 1, n):
            x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            r, c = int((rows - x) * scale), int(y * scale)
            if 0 <= r < h and 0 <= c < w:
                img[max(0, r - width // 2):min(h, r + width // 2 + 1),
                    max(0, c - width // 2):min(w, c + width // 2 + 1)] = colour
    for x, y in pts:  # waypoints
        r, c = int((rows - x) * scale), int(y * scale)
        if not (0 <= r < h and 0 <= c < w):
            continue
        img[max(0, r - 3):min(h, r + 4), max(0, c - 3):min(w, c + 4)] = colour


def save_rgb(path, img):
    """8-bit RGB PNG."""
    import struct
    import zlib
    hgt, wid = img.shape[:2]
    raw = b"".join(b"\x00" + img[r].astype(np.uint8).tobytes() for r in range(hgt))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(
            ">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", wid, hgt, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def main():
    tmp = tempfile.mkdtemp(prefix="ftsim_planfig_")
    try:
        # 1. FMM, FMS and TFMS at saturations 0.2 / 0.5 on the three-disc map of the tests.
        free = disc_map(100, 200, [(50, 70, 12), (25, 120, 10), (75, 140, 10)])
        m = os.path.join(tmp, "discs.png")
        write_png(m, np.where(free[::-1], 255, 0))
        s, g = (50, 10), (50, 190)
        img = canvas(free, 4)
        for method, extra, colour in [("fmm", [], (220, 30, 30)),
                                      ("tfms", ["--saturation", "0.2"], (250, 160, 0)),
                                      ("tfms", ["--saturation", "0.5"], (60, 120, 255)),
                                      ("fms", [], (0, 160, 60))]:
            pts = plan(m, s, g, os.path.join(tmp, method + "".join(extra)), "--method", method,
                       *extra)
            draw(img, pts, colour, 4, 100)
        save_rgb("docs/img/plan_methods.png", img)

        # 2. Fig. 4.11: TFMS vs ATFMS with the initial heading 180 deg (south).
        free = disc_map(100, 200, [(48, 90, 10)])
        m = os.path.join(tmp, "disc.png")
        write_png(m, np.where(free[::-1], 255, 0))
        s, g = (50, 20), (50, 180)
        img = canvas(free, 4)
        # the guidance range: 25 m disc, cone +- 30 deg about south, drawn as a light wedge
        xs = np.arange(100)[:, None] + 0.5 - s[0]
        ys = np.arange(200)[None, :] + 0.5 - s[1]
        rr = np.hypot(xs, ys)
        bearing = np.arctan2(ys, xs)
        off = np.abs((bearing - np.pi + np.pi) % (2 * np.pi) - np.pi)
        closed = (rr > 1.5) & (rr <= 25) & (off > np.radians(30))
        shade = np.repeat(np.repeat(closed[::-1], 4, axis=0), 4, axis=1)
        img[shade] = (200, 200, 215)
        tf = plan(m, s, g, os.path.join(tmp, "tfms"), "--method", "tfms")
        at = plan(m, s, g, os.path.join(tmp, "atfms"), "--method", "atfms", "--heading", "180",
                  "--turning-angle", "30", "--range", "25")
        draw(img, tf, (150, 40, 200), 4, 100)
        draw(img, at, (0, 160, 60), 4, 100)
        save_rgb("docs/img/plan_atfms.png", img)

        # 3. The towing tank (4.2.3.5, model scale) and 4. the Panama Canal plan: ftsim's plan.png.
        subprocess.run([FTSIM, "plan", "--map", "config/maps/towing_tank.png", "--resolution",
                        "0.2", "--start", "4.5,4.5", "--goal", "58.1,4.5", "--method", "atfms",
                        "--heading", "0", "--turning-angle", "30", "--range", "4", "--out",
                        os.path.join(tmp, "tank")], check=True, stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(tmp, "tank", "plan.png"), "docs/img/plan_towing_tank.png")
        subprocess.run([FTSIM, "plan", "--bathymetry", "bathymetry/panama_canal_section.xml",
                        "--draft", "12", "--ukc-min", "10", "--start", "20261,6038.6", "--goal",
                        "177,-7515", "--method", "tfms", "--out", os.path.join(tmp, "panama")],
                       check=True, stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(tmp, "panama", "plan.png"), "docs/img/plan_panama.png")
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
