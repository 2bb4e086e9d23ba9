"""ftsim.batch: the table of `ftsim batch`, one row per case in order, from a thread pool and
from a Dask LocalCluster(n_workers=2) (each worker loading a ship once)."""
import csv
import math

import numpy as np
import pandas as pd
import pytest

import ftsim
from ftsim import _batch

SPEEDS, UKCS = (8, 12), (20, 50)
SCENARIO = "config/scenarios/default.xml"


def cases():
    return [{"kind": "run", "scenario": SCENARIO, "speed_kn": s, "ukc": u}
            for s in SPEEDS for u in UKCS]


def cell(v):
    """A value as batch.csv prints it (C++ ostream, precision 8 = printf %.8g; empty = NaN)."""
    if isinstance(v, str):
        return v
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return "" if math.isnan(v) else f"{v:.8g}"


def assert_table_is_cli_csv(df, path):
    df = df.drop(columns=df.attrs["inputs"])  # the inputs: columns the CLI's table lacks
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert list(df.columns) == rows[0]
    assert len(df) == len(rows) - 1
    for i, ref in enumerate(rows[1:]):
        got = [cell(v) for v in df.iloc[i].tolist()]
        assert got == ref, f"row {i}"


@pytest.fixture(scope="module")
def cli_table(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("batch")
    cli("batch", SCENARIO, "--speed-kn", ",".join(map(str, SPEEDS)), "--ukc",
        ",".join(map(str, UKCS)), "--out", out, "--jobs", 2)
    return out / "batch.csv"


@pytest.fixture(scope="module")
def threaded():
    return ftsim.batch(cases(), jobs=2)


def test_threaded_batch_is_the_cli_table(threaded, cli_table):
    assert list(threaded["status"]) == ["ok"] * 4
    assert list(threaded["id"]) == ["kvlcc2_zigzag_20_20_deep_8kn_ukc20",
                                    "kvlcc2_zigzag_20_20_deep_8kn_ukc50",
                                    "kvlcc2_zigzag_20_20_deep_12kn_ukc20",
                                    "kvlcc2_zigzag_20_20_deep_12kn_ukc50"]
    assert_table_is_cli_csv(threaded, cli_table)


def test_dask_local_cluster_batch_is_the_cli_table(threaded, cli_table):
    import distributed
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        seen = []
        df = ftsim.batch(cases(), client=client, progress=lambda d, n: seen.append((d, n)))
        loads = client.run(_batch.ship_loads)
        # The futures themselves, for distributed's progress / as_completed.
        futures = ftsim.batch(cases(), client=client, as_completed=True)
        assert len(futures) == 4 and all(isinstance(f, distributed.Future) for f in futures)
        distributed.wait(futures)
        from_futures = _batch.futures_table(futures, cases())
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]
    pd.testing.assert_frame_equal(from_futures, threaded, check_exact=True)
    assert_table_is_cli_csv(df, cli_table)
    pd.testing.assert_frame_equal(df, threaded, check_exact=True)  # full precision too
    assert len(loads) == 2
    for worker, counts in loads.items():
        assert all(n == 1 for n in counts.values()), (worker, counts)  # a ship once per worker


def test_manoeuvre_cases_and_failures_keep_their_rows():
    ship = "config/ships/kvlcc2"
    df = ftsim.batch([
        {"kind": "zigzag", "ship": ship, "speed_kn": 12, "rudder": 20, "heading": 20},
        {"kind": "zigzag", "ship": "config/ships/nope", "speed_kn": 12, "rudder": 20,
         "heading": 20},
        {"kind": "turn", "ship": ship, "speed_kn": 12, "duration": 300, "id": "t300"},
        {"kind": "run", "scenario": "config/scenarios/nope.xml"},
        {"kind": "zigzag", "ship": ship, "speed_kn": 12, "rudder": 20, "heading": 20},
    ], jobs=2)
    assert list(df["id"]) == ["zigzag_12kn", "zigzag_12kn_2", "t300", "nope", "zigzag_12kn_3"]
    assert list(df["status"]) == ["ok", "failed", "ok", "failed", "ok"]
    assert "does not exist" in df["error"][1] and "not found" in df["error"][3]
    single = ftsim.zigzag(ship, speed_kn=12, rudder=20, heading=20)
    for k, v in single.kpis.items():
        if isinstance(v, float):
            assert df[k][0] == v and df[k][4] == v
    assert df["sailed_time [s]"][0] == single.summary["sailed_time_s"]
    assert math.isnan(df["sailed_time [s]"][1])
