"""What a user of the package sees beyond the numbers: errors in Python's terms under one base
class, case dicts checked before anything runs, batch tables with their inputs and units,
trajectories with a time index, column selection, the unwrapped heading and xarray with CF
units, Ship pickles that load in another working directory, Ctrl-C that stops a run or a batch
within a tick and keeps what was finished, and documented parameters."""
import inspect
import os
import pickle
import re
import signal
import threading
import time

import numpy as np
import pandas as pd
import pytest

import ftsim
from ftsim._errors import python_terms

KVLCC2 = "config/ships/kvlcc2"
PANAMA = "config/scenarios/panama_canal.xml"


def test_one_base_class_and_the_builtins_kept():
    for e, builtin in ((ftsim.InputError, ValueError), (ftsim.OutputError, OSError),
                       (ftsim.SimulationError, RuntimeError)):
        assert issubclass(e, ftsim.Error) and issubclass(e, builtin)
    with pytest.raises(ftsim.Error):
        ftsim.Ship.load("config/ships/nope")


def test_errors_name_the_keywords_not_the_cli_options():
    with pytest.raises(ftsim.InputError, match=r"^speed_kn must be >= 0"):
        ftsim.zigzag(KVLCC2, speed_kn=-3, rudder=20, heading=5)
    with pytest.raises(ftsim.InputError, match=r"^rudder must be a finite number$"):
        ftsim.zigzag(KVLCC2, speed_kn=8, rudder=float("nan"), heading=5)
    with pytest.raises(ftsim.InputError, match=r"^duration must be positive$"):
        ftsim.run("config/scenarios/default.xml", duration=-1)
    with pytest.raises(ftsim.InputError, match=r"omega_n or omega_b"):
        ftsim.tune("fossen", K=0.01, T=30, omega_n=0.1, omega_b=0.1)


def test_temporary_output_folders_are_named_as_the_folder_they_become():
    # record/output_folder.cpp's temporary sibling, as an OutputError would quote it.
    assert python_terms("out/.zz.part-4242-0/trajectory.csv: cannot write") == \
        "out/zz/trajectory.csv: cannot write"
    assert python_terms(".zz.part-1-12: cannot create folder") == "zz: cannot create folder"


def test_unknown_case_keys_are_refused_before_anything_runs():
    calls = []
    good = {"kind": "zigzag", "ship": KVLCC2, "speed_kn": 12, "rudder": 20, "heading": 20}
    bad = dict(good, rudderr=20)
    with pytest.raises(ftsim.InputError, match=r"case 1 \(zigzag\): unknown key 'rudderr' "
                                                r"\(did you mean 'rudder'\?"):
        ftsim.batch([good, bad], progress=lambda d, n: calls.append(d))
    assert calls == []  # not even the good case ran
    with pytest.raises(ftsim.InputError, match=r"unknown kind 'zigzig' \(did you mean 'zigzag'"):
        ftsim.batch([dict(good, kind="zigzig")])
    with pytest.raises(ftsim.InputError, match=r"unknown key 'speed'.*did you mean 'speed_kn'"):
        ftsim.batch([{"kind": "run", "scenario": PANAMA, "speed": 8}])


def test_batch_table_has_the_inputs_units_and_trajectories():
    ship = ftsim.Ship.load(KVLCC2)
    cases = [{"kind": "zigzag", "ship": ship, "speed_kn": v, "rudder": 20, "heading": 10,
              "ukc": u} for v in (8, 12) for u in (30, 100)]
    seen = []
    t, trajs = ftsim.batch(cases, jobs=2, trajectories=True,
                           progress=lambda d, n: seen.append((d, n)))
    assert list(t.columns[:7]) == ["id", "kind", "ship", "speed_kn", "rudder", "heading", "ukc"]
    assert t.attrs["inputs"] == ["kind", "ship", "speed_kn", "rudder", "heading", "ukc"]
    assert list(t["speed_kn"]) == [8, 8, 12, 12] and list(t["ukc"]) == [30, 100, 30, 100]
    assert set(t["ship"]) == {KVLCC2}
    u = t.attrs["units"]
    assert (u["speed_kn"], u["rudder"], u["ukc"], u["first_overshoot_deg"]) == (
        "kn", "deg", "%", "deg")
    assert seen[-1] == (4, 4) and [d for d, _ in seen] == sorted(d for d, _ in seen)
    # Each trajectory is the single run's, bit for bit, and its KPIs are the row's.
    single = ftsim.zigzag(ship, speed_kn=12, rudder=20, heading=10, ukc=30)
    row = t[t["id"] == t["id"][2]].iloc[0]
    pd.testing.assert_frame_equal(trajs[row["id"]], single.trajectory, check_exact=True)
    assert row["first_overshoot_deg"] == single.kpis["first_overshoot_deg"]


def test_time_index_columns_unwrapped_heading_and_xarray():
    # A port turn from heading 10 deg: the heading crosses 0 and wraps to 360.
    r = ftsim.turn(KVLCC2, speed_kn=10, rudder=35, side="port", initial_heading=10,
                   duration=400)
    traj = r.trajectory
    assert traj.index.name == "t"
    np.testing.assert_array_equal(traj.index.to_numpy(), traj["time"].to_numpy())
    h = traj["heading"].to_numpy()
    assert np.abs(np.diff(h)).max() > 300  # the jump of the wrapped column
    f = r.frame(["x", "y", "heading_unwrapped"])
    assert list(f.columns) == ["x", "y", "heading_unwrapped"]
    assert f.attrs["units"] == {"x": "m", "y": "m", "heading_unwrapped": "deg"}
    hu = f["heading_unwrapped"].to_numpy()
    assert np.abs(np.diff(hu)).max() < 10 and hu[-1] < -100  # through 0, > 110 deg to port
    np.testing.assert_allclose(np.mod(hu, 360), h, atol=1e-9)
    with pytest.raises(ftsim.InputError, match=r"unknown column 'heding' \(did you mean "
                                                r"'heading'"):
        r.frame(["heding"])
    xr = pytest.importorskip("xarray")
    ds = r.to_xarray(["x", "u", "r", "heading", "rudder1"])
    assert isinstance(ds, xr.Dataset) and ds["x"].dims == ("time",)
    assert ds["time"].attrs["units"] == "s"
    assert [ds[v].attrs["units"] for v in ("x", "u", "r", "heading")] == [
        "m", "m s-1", "degree s-1", "degree"]
    np.testing.assert_array_equal(ds["u"].to_numpy(), traj["u"].to_numpy())
    assert ds.attrs["ftsim_end_reason"] == r.summary["end_reason"]


def test_ship_pickles_by_content_and_loads_elsewhere(tmp_path):
    ship = ftsim.Ship.load(KVLCC2)  # a relative folder
    blob = pickle.dumps(ship)
    here = os.getcwd()
    os.chdir(tmp_path)  # where config/ships/kvlcc2 does not exist
    try:
        other = pickle.loads(blob)
        r = ftsim.zigzag(other, speed_kn=12, rudder=20, heading=20)
    finally:
        os.chdir(here)
    assert (other.name, other.lpp, other.draft) == (ship.name, ship.lpp, ship.draft)
    ref = ftsim.zigzag(ship, speed_kn=12, rudder=20, heading=20)
    assert r.kpis == ref.kpis


class _interrupt_after:
    """SIGINT to this process `delay` s after `event` is set (`sent`: [time sent]); a context
    manager that, on leaving, stops the signal that was not sent yet, so that a run which ended
    before it cannot be hit by it later (a failing test, not an interrupted pytest)."""

    def __init__(self, event, delay):
        self.sent, self._done = [], threading.Event()

        def go():
            event.wait(60)
            if not self._done.wait(delay):
                self.sent.append(time.monotonic())
                os.kill(os.getpid(), signal.SIGINT)

        self._thread = threading.Thread(target=go, daemon=True)

    def __enter__(self):
        self._thread.start()
        return self.sent

    def __exit__(self, *exc):
        self._done.set()
        self._thread.join()
        return False


def test_ctrl_c_stops_a_run_within_half_a_second_and_keeps_its_rows():
    started = threading.Event()
    started.set()
    # 0.25 s into the run: the transit takes 0.6-6 s of work (fast quiet host to loaded one; with
    # 1 s the run ended first on a quiet host).
    with _interrupt_after(started, 0.25) as sent, pytest.raises(ftsim.Interrupted) as e:
        ftsim.run(PANAMA)
    stopped = time.monotonic()
    assert stopped - sent[0] < 0.5
    r = e.value.result
    assert r.summary["end_reason"] == "interrupted" and not r.ok
    assert 0 < len(r.trajectory) < 1288  # the rows up to the stop (the whole run has 1288)
    assert isinstance(e.value, KeyboardInterrupt)


def test_ctrl_c_stops_a_two_thread_batch_and_returns_the_finished_cases():
    cases = [{"kind": "run", "scenario": PANAMA, "speed_kn": v} for v in (6, 7, 8, 9, 10, 11)]
    first = threading.Event()
    with _interrupt_after(first, 0.1) as sent, pytest.raises(ftsim.Interrupted) as e:
        ftsim.batch(cases, jobs=2, progress=lambda done, n: first.set() if done else None)
    stopped = time.monotonic()
    assert stopped - sent[0] < 0.5
    part = e.value.result
    assert 1 <= len(part) < len(cases)
    assert set(part["status"]) == {"ok"} and set(part["end_reason"]) == {"end of track"}
    # The kept rows are those of complete runs: equal to the same cases run alone.
    ref = ftsim.batch([c for c in cases if c["speed_kn"] in set(part["speed_kn"])], jobs=2)
    pd.testing.assert_frame_equal(part.reset_index(drop=True), ref, check_exact=True)
