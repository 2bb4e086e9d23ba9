"""The same runs through Python and through the CLI agree: every KPI and summary value, every
trajectory value (to 1e-12; they are in fact bit-identical: the CSV's numbers are round-trip) and
every event."""
import math

import numpy as np
import pandas as pd
import pytest

import ftsim
from conftest import read_json

TOL = 1e-12


def read_trajectory_csv(path):
    df = pd.read_csv(path)
    names, units = [], {}
    for c in df.columns:
        name, _, unit = c.partition(" [")
        names.append(name)
        units[name] = unit[:-1]
    df.columns = names
    return df, units


def assert_close_json(a, b, where=""):
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), where
        for k in a:
            assert_close_json(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            assert_close_json(x, y, f"{where}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= TOL * max(1.0, abs(a)), f"{where}: {a} vs {b}"
    else:
        assert a == b, f"{where}: {a!r} vs {b!r}"


def assert_trajectory_matches_csv(df, csv_path):
    ref, units = read_trajectory_csv(csv_path)
    assert list(df.columns) == list(ref.columns)
    assert df.attrs["units"] == units
    assert len(df) == len(ref) > 10
    a = df.to_numpy(dtype=float)
    b = ref.to_numpy(dtype=float)
    assert np.array_equal(np.isnan(a), np.isnan(b))
    diff = np.abs(np.nan_to_num(a) - np.nan_to_num(b))
    scale = np.maximum(1.0, np.abs(np.nan_to_num(b)))
    assert (diff <= TOL * scale).all(), f"max difference {diff.max()}"


def assert_events_match_csv(ev, csv_path):
    ref = pd.read_csv(csv_path, keep_default_na=False)
    assert list(ref.columns) == ["t [s]", "kind", "detail", "x [m]", "y [m]"]
    assert len(ev) == len(ref)
    assert list(ev["kind"]) == list(ref["kind"])
    assert [d.replace(",", ";") for d in ev["detail"]] == list(ref["detail"])
    for col, rcol in (("t", "t [s]"), ("x", "x [m]"), ("y", "y [m]")):
        assert np.allclose(ev[col], ref[rcol].astype(float), rtol=TOL, atol=TOL)


def test_zigzag_python_equals_cli(cli, tmp_path):
    out = tmp_path / "zz"
    cli("zigzag", "--ship", "config/ships/qflex_lng", "--speed-kn", 8, "--rudder", 20,
        "--heading", 5, "--ukc", 20, "--out", out)
    summary = read_json(out / "summary.json")
    csv = out / "trajectory.csv"
    ref_traj, _ = read_trajectory_csv(csv)
    ref_events = pd.read_csv(out / "events.csv", keep_default_na=False)
    ref_autopilot = (out / "autopilot.xml").read_text()
    ship = ftsim.Ship.load("config/ships/qflex_lng")

    # In memory: the same numbers; only the autopilot file (not written) differs.
    r = ftsim.zigzag(ship, speed_kn=8, rudder=20, heading=5, ukc=20)
    assert r.ok and r.manoeuvre == "ZIGZAG"
    assert r.summary["autopilot_file"] == ""
    assert_close_json({**r.summary, "autopilot_file": summary["autopilot_file"]}, summary)
    assert r.summary["first_overshoot_deg"] is not None
    for k, v in summary["kpis"].items():
        assert_close_json(r.kpis[k], v, k)
    assert_trajectory_matches_csv(r.trajectory, csv)
    assert_events_match_csv(r.events, out / "events.csv")

    # Written to the same folder as the CLI did: the summary is equal in every field, the
    # files are the CLI's byte for byte.
    files = {n: (out / n).read_bytes() for n in ("trajectory.csv", "summary.json", "events.csv")}
    r2 = ftsim.zigzag("config/ships/qflex_lng", speed_kn=8, rudder=20, heading=5, ukc=20, out=out)
    assert r2.summary == summary
    for n, b in files.items():
        assert (out / n).read_bytes() == b, n
    assert (out / "autopilot.xml").read_text() == ref_autopilot
    pd.testing.assert_frame_equal(r2.trajectory, r.trajectory, check_exact=True)
    assert len(ref_traj) == len(r.trajectory) and len(ref_events) == len(r.events)


@pytest.mark.parametrize("kind,args,kw", [
    ("turn", ["--rudder", 35, "--duration", 400], dict(rudder=35, duration=400)),
    ("step", ["--rudder", 10, "--side", "port", "--duration", 200],
     dict(rudder=10, side="port", duration=200)),
    ("accel", ["--rpm", 60, "--duration", 300], dict(rpm=60, duration=300)),
    ("stop", ["--depth", 40, "--duration", 300], dict(depth=40, duration=300)),
])
def test_other_manoeuvres_equal_cli(cli, tmp_path, kind, args, kw):
    out = tmp_path / kind
    cli(kind, "--ship", "config/ships/kvlcc2", "--speed-kn", 10, *args, "--out", out)
    r = getattr(ftsim, kind)("config/ships/kvlcc2", speed_kn=10, **kw, out=out)
    assert r.summary == read_json(out / "summary.json")
    assert_trajectory_matches_csv(r.trajectory, out / "trajectory.csv")


def test_run_scenario_file_and_dict_equal_cli(cli, tmp_path):
    out = tmp_path / "run"
    cli("run", "config/scenarios/default.xml", "--out", out, "--duration", 600)
    summary = read_json(out / "summary.json")
    r = ftsim.run("config/scenarios/default.xml", duration=600)
    assert r.summary == summary
    assert_trajectory_matches_csv(r.trajectory, out / "trajectory.csv")
    assert_events_match_csv(r.events, out / "events.csv")
    # The same scenario as a dict (paths relative to base_dir).
    d = {
        "@name": "kvlcc2_zigzag_20_20_deep",
        "ship": "../ships/kvlcc2",
        "autopilot": "../autopilots/zigzag_20_20.xml",
        "speed": (15.5, "kn"),
        "heading": (0.0, "deg"),
        "integrator": "rk4",
        "output_period": (1.0, "s"),
        "duration": (600.0, "s"),
        "environment": {},
    }
    rd = ftsim.run(d, base_dir="config/scenarios")
    assert rd.summary == summary
    pd.testing.assert_frame_equal(rd.trajectory, r.trajectory, check_exact=True)


def test_trajectory_is_the_engine_buffer_without_a_copy():
    r = ftsim.turn("config/ships/kvlcc2", speed_kn=10, duration=100)
    raw = r._data
    assert not raw.flags.owndata  # the buffer belongs to the C++ side (freed with the array)
    assert raw.shape == r.trajectory.shape
    for c in ("time", "x", "y"):
        assert np.shares_memory(r.trajectory[c].to_numpy(), raw)
    assert r.trajectory.attrs["units"]["x"] == "m" and r.trajectory.attrs["units"]["time"] == "s"
    assert r.events.attrs["units"]["t"] == "s"


def test_threads_give_the_sequential_results():
    from concurrent.futures import ThreadPoolExecutor
    ship = ftsim.Ship.load("config/ships/kvlcc2")
    speeds = [8, 10, 12, 14]
    seq = [ftsim.zigzag(ship, speed_kn=s, rudder=10, heading=10) for s in speeds]
    with ThreadPoolExecutor(2) as ex:
        par = list(ex.map(lambda s: ftsim.zigzag(ship, speed_kn=s, rudder=10, heading=10), speeds))
    for a, b in zip(seq, par):
        assert a.summary == b.summary
        pd.testing.assert_frame_equal(a.trajectory, b.trajectory, check_exact=True)
