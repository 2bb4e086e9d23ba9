#!/usr/bin/env python3
"""Threads scale: 8 cases run from Python threads (ThreadPoolExecutor calling ftsim.run, which
releases the GIL) on 1 and on 2 threads, and the same through ftsim.batch(jobs=1|2). Prints wall
time, process CPU time (user + sys of all threads) and the speed-up. On a shared, loaded machine
the wall times vary with the load: CPU time shows that the work is the same, the wall ratio is
what the threads gain. Usage: python/bench/bench_threads.py [repeats]  (from the project root)."""
import os
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor

# NumPy's OpenBLAS starts a pool of threads that spin while idle; they take CPU from ftsim's
# threads (measured: CPU time 10-15 % higher on 2 threads, speed-up 1.63-1.73x instead of
# 1.90-1.96x). ftsim makes no BLAS calls; set it before NumPy is imported (docs/python.md).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import ftsim  # noqa: E402

SCENARIO = "config/scenarios/panama_canal.xml"
# Longest first (the usual batch order): two threads then finish together. In the ascending
# order the last case starts late and the makespan alone bounds the speed-up at 1.93x.
CASES = [dict(duration=d) for d in (4250, 4000, 3750, 3500, 3250, 3000, 2750, 2500)]
repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 10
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
    runs = {1: [], 2: []}
    for _ in range(repeats):  # 1 and 2 threads interleaved: both see the same machine
        for k in (1, 2):
            runs[k].append(timed(lambda: f(k)))
    res = {k: min(v) for k, v in runs.items()}
    for k in (1, 2):
        print(f"{name:15} {k} thread{'s' if k > 1 else ' '}: wall {res[k][0]:7.3f}  CPU {res[k][1]:7.3f}")
    # The machine's speed drifts (a shared VM: the same 1-thread work varies by up to 40 % over
    # seconds), so the ratio of each adjacent 1-thread/2-thread pair is the robust figure.
    paired = statistics.median(a[0] / b[0] for a, b in zip(runs[1], runs[2]))
    print(f"{name:15} speed-up 2 vs 1 thread: {paired:.2f}x wall (median of {repeats} adjacent "
          f"pairs; best-of ratio {res[1][0] / res[2][0]:.2f}x; CPU 2/1: {res[2][1] / res[1][1]:.2f})")
