#!/usr/bin/env python3
"""Draw a track along the deepest channel of a mesh (ftsim's local frame, x north, y east).

Input: the node and triangle CSVs written by `ftsim mesh FILE --nodes NODES.csv` (NODES.csv and
NODES.csv.triangles.csv). The path is the least-cost route over the mesh edges from the node
nearest START to the node nearest END, an edge costing its length times (1 + K * shortfall^2),
shortfall = max(0, DEPTH - bed depth) in metres: the route keeps to water deeper than DEPTH
wherever it can and otherwise to the deepest water there is. The node path is then simplified
(Douglas-Peucker, tolerance TOL m) into waypoints and written as an ftsim track CSV.

usage: channel_track.py NODES.csv START_X,START_Y END_X,END_Y OUT.csv [--depth 16] [--tol 150]
"""
import argparse
import csv
import heapq
import math


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("nodes")
    ap.add_argument("start")
    ap.add_argument("end")
    ap.add_argument("out")
    ap.add_argument("--depth", type=float, default=16.0)
    ap.add_argument("--k", type=float, default=2.0)
    ap.add_argument("--tol", type=float, default=150.0)
    ap.add_argument("--smooth", type=float, default=0.0,
                    help="moving-average window (m) over the path resampled every 25 m (0 = none)")
    ap.add_argument("--comment", default="")
    a = ap.parse_args()
    xs, ys, ds, used = [], [], [], []
    with open(a.nodes) as f:
        r = csv.reader(f)
        next(r)
        for row in r:
            xs.append(float(row[0])); ys.append(float(row[1])); ds.append(float(row[2]))
            used.append(int(row[3]) > 0)
    adj = [[] for _ in xs]
    with open(a.nodes + ".triangles.csv") as f:
        r = csv.reader(f)
        next(r)
        for row in r:
            n = [int(v) for v in row]
            for i in range(3):
                p, q = n[i], n[(i + 1) % 3]
                adj[p].append(q); adj[q].append(p)

    def nearest(pt):
        x, y = (float(v) for v in pt.split(","))
        return min((i for i in range(len(xs)) if used[i]),
                   key=lambda i: (xs[i] - x) ** 2 + (ys[i] - y) ** 2)

    s, e = nearest(a.start), nearest(a.end)

    def cost(p, q):
        L = math.hypot(xs[p] - xs[q], ys[p] - ys[q])
        d = 0.5 * (ds[p] + ds[q])
        short = max(0.0, a.depth - d)
        return L * (1.0 + a.k * short * short)

    dist = {s: 0.0}
    prev = {}
    h = [(0.0, s)]
    while h:
        c, p = heapq.heappop(h)
        if p == e:
            break
        if c > dist.get(p, 1e300):
            continue
        for q in adj[p]:
            nc = c + cost(p, q)
            if nc < dist.get(q, 1e300):
                dist[q] = nc
                prev[q] = p
                heapq.heappush(h, (nc, q))
    path = [e]
    while path[-1] != s:
        path.append(prev[path[-1]])
    path.reverse()
    pts = [(xs[i], ys[i]) for i in path]
    if a.smooth > 0:
        # Resample every 25 m, then a centred moving average over the window (ends kept).
        res = [pts[0]]
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            L = math.hypot(x1 - x0, y1 - y0)
            k = max(1, int(L / 25.0))
            for j in range(1, k + 1):
                res.append((x0 + (x1 - x0) * j / k, y0 + (y1 - y0) * j / k))
        h = max(1, int(a.smooth / 50.0))
        sm = []
        for i in range(len(res)):
            lo, hi = max(0, i - h), min(len(res), i + h + 1)
            w = min(i - lo, hi - 1 - i)  # symmetric window near the ends
            seg = res[i - w:i + w + 1]
            sm.append((sum(p[0] for p in seg) / len(seg), sum(p[1] for p in seg) / len(seg)))
        # The window shrinks towards the ends, which leaves a kink there: start and end on
        # straight legs to the smoothed line half a window away.
        def far(i0, step):
            i = i0
            while 0 <= i + step < len(sm) and math.hypot(sm[i][0] - sm[i0][0], sm[i][1] - sm[i0][1]) < 0.5 * a.smooth:
                i += step
            return i
        i0, i1 = far(0, 1), far(len(sm) - 1, -1)
        pts = [sm[0]] + sm[i0:i1 + 1] + [sm[-1]]

    def dp(pts):
        if len(pts) < 3:
            return pts
        (x0, y0), (x1, y1) = pts[0], pts[-1]
        L = math.hypot(x1 - x0, y1 - y0) or 1e-9
        far, fi = -1.0, 0
        for i in range(1, len(pts) - 1):
            d = abs((x1 - x0) * (y0 - pts[i][1]) - (x0 - pts[i][0]) * (y1 - y0)) / L
            if d > far:
                far, fi = d, i
        if far <= a.tol:
            return [pts[0], pts[-1]]
        return dp(pts[: fi + 1])[:-1] + dp(pts[fi:])

    wp = dp(pts)
    length = sum(math.hypot(wp[i + 1][0] - wp[i][0], wp[i + 1][1] - wp[i][1]) for i in range(len(wp) - 1))
    with open(a.out, "w") as f:
        f.write("# " + a.comment + " Drawn by tools/channel_track.py along the deepest channel "
                "(least-cost path over the mesh edges, cost = length x (1 + %g x shortfall^2) below "
                "%g m), moving average over %g m, Douglas-Peucker %g m: %d waypoints, %.0f m.\n" % (a.k, a.depth, a.smooth, a.tol, len(wp), length))
        f.write("x [m],y [m],radius [m]\n")
        for x, y in wp:
            f.write("%.1f,%.1f,0\n" % (x, y))
    print("%d waypoints, %.0f m, min bed depth on the node path %.2f m" % (len(wp), length, min(ds[i] for i in path)))


if __name__ == "__main__":
    main()
