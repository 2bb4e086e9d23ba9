#!/usr/bin/env python3
"""Calling overhead of ftsim.run on a trivial 1 s scenario (trivial_1s.xml) versus the same work
in C++ (ftsim._native.time_runs: read the scenario, run it into the in-memory buffer, in the
same process and build), median and minimum of N runs each, wall and thread-CPU time. The
Python figure is the call (the Result with its summary dict); the line after it adds building
the trajectory and events DataFrames (done on first access). Usage: python/bench/bench_overhead.py [N]  (from any folder)."""
import os
import statistics
import sys
import time

import ftsim
from ftsim import _native

here = os.path.dirname(os.path.abspath(__file__))
path = os.path.join(here, "trivial_1s.xml")
n = int(sys.argv[1]) if len(sys.argv) > 1 else 200

ftsim.run(path)  # warm up (file cache, first import of pandas internals)
_native.time_runs(path, 5)
rounds = []
for _ in range(3):  # interleaved rounds: the machine's load drifts
    cpp = _native.time_runs(path, n)
    py, full = [], []
    for _ in range(n):
        t0, c0 = time.perf_counter(), time.thread_time()
        r = ftsim.run(path)
        py.append((time.perf_counter() - t0, time.thread_time() - c0))
    for _ in range(n):
        t0, c0 = time.perf_counter(), time.thread_time()
        r = ftsim.run(path)
        r.trajectory, r.events  # the DataFrames are built on first access
        full.append((time.perf_counter() - t0, time.thread_time() - c0))
    assert len(r.trajectory) > 1 and r.summary["sailed_time_s"] == 1.0
    rounds.append((cpp, py, full))

cpp = [x for c, _, _ in rounds for x in c]
py = [x for _, p, _ in rounds for x in p]
full = [x for _, _, f in rounds for x in f]


def ms(v):
    return f"{1e3 * v:8.3f}"


print(f"ftsim.run({os.path.relpath(path)}): {len(r.trajectory)} rows, {3 * n} runs each")
print(f"{'':24} {'median wall':>12} {'min wall':>9} {'median CPU':>11} {'min CPU':>9}  (ms)")
for name, v in (("C++ (time_runs)", cpp), ("Python (ftsim.run)", py),
                ("  + .trajectory, .events", full)):
    print(f"{name:24} {ms(statistics.median(w for w, _ in v)):>12} {ms(min(w for w, _ in v)):>9} "
          f"{ms(statistics.median(c for _, c in v)):>11} {ms(min(c for _, c in v)):>9}")
d_wall = statistics.median(w for w, _ in py) - statistics.median(w for w, _ in cpp)
d_cpu = statistics.median(c for _, c in py) - statistics.median(c for _, c in cpp)
print(f"overhead of ftsim.run: {1e3 * d_wall:.3f} ms wall, {1e3 * d_cpu:.3f} ms CPU (median; target < 1 ms)")
d_cpu_full = statistics.median(c for _, c in full) - statistics.median(c for _, c in cpp)
print(f"with both DataFrames built: {1e3 * d_cpu_full:.3f} ms CPU")
