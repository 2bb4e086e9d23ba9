#!/usr/bin/env python3
"""Run a command; print its CPU time (user + sys, s), wall time (s) and peak RSS (MB) on one line,
for tools/bench.sh (/usr/bin/time resolves only 10 ms). The child is started with posix_spawn and
reaped with wait4, so the numbers are the command's own."""
import os
import sys
import time

devnull = os.open(os.devnull, os.O_WRONLY)
t0 = time.perf_counter()
pid = os.posix_spawnp(sys.argv[1], sys.argv[1:], os.environ,
                      file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1)])
_, status, ru = os.wait4(pid, 0)
wall = time.perf_counter() - t0
print(f"{ru.ru_utime + ru.ru_stime:.4f} {wall:.4f} {ru.ru_maxrss / 1024:.1f}")
sys.exit(os.waitstatus_to_exitcode(status))
