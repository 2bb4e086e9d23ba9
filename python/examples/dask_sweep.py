#!/usr/bin/env python3
# %% [markdown]
# # A speed x UKC sweep on a Dask cluster
# Every case is one task; each worker loads the ship once. Locally a LocalCluster; on an HPC
# machine a Slurm cluster of dask-jobqueue (docs/python.md):
#     from dask_jobqueue import SLURMCluster
#     cluster = SLURMCluster(cores=8, processes=8, memory="16GB", walltime="01:00:00")
#     cluster.scale(jobs=4)
# Needs dask[distributed] (pip install "ftsim-ship[dask]", or [examples] for every example).
# Run from the project root:  .venv/bin/python python/examples/dask_sweep.py
# %%
from dask.distributed import Client, LocalCluster

import ftsim

cases = [
    {"kind": "zigzag", "ship": "config/ships/qflex_lng", "speed_kn": v, "rudder": 20,
     "heading": 5, "ukc": u}
    for v in (6, 8, 10) for u in (20, 35, 50)
] + [{"kind": "run", "scenario": "config/scenarios/panama_canal.xml", "speed_kn": v}
     for v in (7, 8)]

if __name__ == "__main__":  # workers are processes: guard the script's body
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        table = ftsim.batch(cases, client=client)
    cols = ["id", "status", "sailed_time [s]", "first_overshoot_deg", "second_overshoot_deg",
            "MTE_m"]
    print(table[[c for c in cols if c in table.columns]].to_string(index=False))
