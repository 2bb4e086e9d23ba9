"""The result of one run: trajectory and events as pandas DataFrames, the summary as a dict."""
from __future__ import annotations

import json
import warnings
from typing import Any, Optional

import numpy as np
import pandas as pd

EVENT_UNITS = {"t": "s", "kind": "", "detail": "", "x": "m", "y": "m"}


class RunWarning(UserWarning):
    """A warning of a run (the CLI prints these as 'ftsim: warning: ...')."""


class Result:
    """One run of the engine.

    trajectory: DataFrame, one row per output time, the columns of trajectory.csv (names without
        the unit; the units in ``trajectory.attrs["units"]``, e.g. ``{"x": "m", "time": "s"}``).
        Its values are the engine's buffer itself (a NumPy view, no copy).
    events: DataFrame of t, kind, detail, x, y (events.csv; units in ``attrs["units"]``).
    summary: dict, equal to summary.json (KPIs at its top level and under "kpis").
    kpis: ``summary["kpis"]``.  ok: False when the run went wrong (``failure`` says why; the CLI
        exits 4 then).  warnings: the run's warnings (also issued as RunWarning).
    """

    __slots__ = ("summary", "warnings", "failure", "_data", "_columns", "_events", "_traj", "_ev")

    def __init__(self, raw: dict[str, Any]):
        self._columns = raw["columns"]
        self._data: np.ndarray = raw["data"]  # the engine's buffer, owned by this array
        self._events = raw["events"]
        self._traj: Optional[pd.DataFrame] = None
        self._ev: Optional[pd.DataFrame] = None
        self.summary: dict[str, Any] = json.loads(raw["summary"])
        self.warnings: list[str] = list(raw["warnings"])
        self.failure: str = raw["failure"]
        for w in self.warnings:
            warnings.warn(w, RunWarning, stacklevel=4)

    @property
    def trajectory(self) -> pd.DataFrame:
        """The rows (built on first access: a view of the engine's buffer, no copy)."""
        if self._traj is None:
            cols = self._columns
            df = pd.DataFrame(self._data, columns=[c[0] for c in cols], copy=False)
            df.attrs["units"] = {c[0]: c[1] for c in cols}
            self._traj = df
        return self._traj

    @property
    def events(self) -> pd.DataFrame:
        if self._ev is None:
            ev = self._events
            df = pd.DataFrame(
                {
                    "t": np.array([e[0] for e in ev], dtype=float),
                    "kind": [e[1] for e in ev],
                    "detail": [e[2] for e in ev],
                    "x": np.array([e[3] for e in ev], dtype=float),
                    "y": np.array([e[4] for e in ev], dtype=float),
                }
            )
            df.attrs["units"] = dict(EVENT_UNITS)
            self._ev = df
        return self._ev

    @property
    def ok(self) -> bool:
        return not self.failure

    @property
    def kpis(self) -> dict[str, Any]:
        return self.summary.get("kpis", {})

    @property
    def manoeuvre(self) -> str:
        return self.summary.get("manoeuvre", "")

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<ftsim.Result {s.get('manoeuvre')} {s.get('status')}: {s.get('end_reason')} after "
            f"{s.get('sailed_time_s')} s, {len(self.trajectory)} rows, {len(self.events)} events>"
        )
