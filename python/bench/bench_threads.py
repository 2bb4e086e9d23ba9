#!/usr/bin/env python3
"""Threads scale: 8 cases run from Python threads (ThreadPoolExecutor calling ftsim.run, which
releases the GIL) on 1 and on 2 threads, and the same through ftsim.batch(jobs=1|2). Prints wall
time, process CPU time (user + sys of all threads) and the speed-up. On a shared, loaded machine
the wall times vary with the load: CPU time shows that the work is the same, the wall ratio is
what the threads gain. Usage: python/bench/bench_threads.py [repeats]  (from the project root)."""
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import ftsim

SCENARIO = "config/scenarios/panama_canal.xml"
CASES = [dict(duration=d) for d in (2500, 2750, 3000, 3250, 3500, 3750, 4000, 4250)]
repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
ship = ftsim.Ship.load("config/ships/qflex_lng")


def one(kw):
    return ftsim.run(SCENARIO, ship=ship, **kw).summary["sailed_time_s"]


def timed(f):
    t0, c0 = time.perf_counter(), os.times()
    f()
    c1 = os.times()
    return time.perf_counter() - t0, (c1.user - c0.user) + (c1.system - c0.system)


def threads(k):
    with ThreadPoolExecutor(k) as ex:
        return list(ex.map(one, CASES))


def batch(k):
    return ftsim.batch([{"kind": "run", "scenario": SCENARIO, **c} for c in CASES], jobs=k)


assert threads(1) == threads(2)  # warm-up, and the same results
print(f"8 cases of {SCENARIO} (2500-4250 s each), best of {repeats}; wall / CPU in s")
for name, f in (("Python threads", threads), ("ftsim.batch", batch)):
    res = {}
    for k in (1, 2):
        runs = [timed(lambda: f(k)) for _ in range(repeats)]
        res[k] = min(runs)
        print(f"{name:15} {k} thread{'s' if k > 1 else ' '}: wall {res[k][0]:7.3f}  CPU {res[k][1]:7.3f}")
    print(f"{name:15} speed-up 2 vs 1 thread: {res[1][0] / res[2][0]:.2f}x wall "
          f"(CPU 2/1: {res[2][1] / res[1][1]:.2f})")
