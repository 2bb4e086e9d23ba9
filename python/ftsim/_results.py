"""The result of one run: trajectory and events as pandas DataFrames, the summary as a dict."""
from __future__ import annotations

import json
import warnings
import difflib
from typing import Any, Optional, Sequence

import numpy as np
import pandas as pd

EVENT_UNITS = {"t": "s", "kind": "", "detail": "", "x": "m", "y": "m"}


class RunWarning(UserWarning):
    """A warning of a run (the CLI prints these as 'ftsim: warning: ...')."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) stopped a run or a batch; what was finished is kept in ``result``.

    A run stops within one tick: ``result`` is its Result (end_reason "interrupted", the rows up
    to the stop). A batch stops its running cases likewise: ``result`` is the table of the cases
    that finished (status "ok" or "failed"), the others left out. A KeyboardInterrupt, so code
    that does not look for it stops as on any Ctrl-C.
    """

    def __init__(self, message: str, result: Any):
        super().__init__(message)
        self.result = result


# Units of trajectory.csv -> CF / UDUNITS spellings (Result.to_xarray).
_CF_UNITS = {"deg": "degree", "deg/s": "degree s-1", "deg/s2": "degree s-2", "rad": "radian",
             "rad/s": "radian s-1", "m/s": "m s-1", "m/s2": "m s-2", "rpm": "min-1",
             "1/s": "s-1", "Nm": "N m", "%": "percent", "kn": "knot", "": "1", "-": "1"}


def cf_units(unit: str) -> str:
    """The CF (UDUNITS) spelling of one of ftsim's column units ("deg/s" -> "degree s-1")."""
    if unit in _CF_UNITS:
        return _CF_UNITS[unit]
    if "/" in unit:
        num, den = unit.split("/", 1)
        return f"{_CF_UNITS.get(num, num)} {_CF_UNITS.get(den, den)}-1"
    return unit


def unwrap_deg(values: np.ndarray) -> np.ndarray:
    """Angles in degrees without the 360-degree jumps (for plots: 359 -> 361, not 359 -> 1)."""
    return np.rad2deg(np.unwrap(np.deg2rad(np.asarray(values, dtype=float))))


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
        """The rows: the columns of trajectory.csv, indexed by time "t" (s).

        Built on first access: the values are a view of the engine's buffer, no copy. Units in
        ``attrs["units"]``. `frame` selects columns and adds the unwrapped heading.
        """
        if self._traj is None:
            cols = self._columns
            names = [c[0] for c in cols]
            df = pd.DataFrame(self._data, columns=names, copy=False)
            if "time" in names:
                df.index = pd.Index(self._data[:, names.index("time")], name="t")
            df.attrs["units"] = {c[0]: c[1] for c in cols}
            self._traj = df
        return self._traj

    def frame(self, columns: Optional[Sequence[str]] = None) -> pd.DataFrame:
        """The trajectory's columns `columns` (default all) with "heading_unwrapped" added.

        Parameters
        ----------
        columns : sequence of str, optional
            Column names of the trajectory (e.g. ``["x", "y", "heading", "ukc"]``), or
            "heading_unwrapped": the heading without its 0/360 jumps (deg; for plots).

        Returns
        -------
        pandas.DataFrame
            A copy, indexed by time "t" (s), units in ``attrs["units"]``.
        """
        traj = self.trajectory
        units = dict(traj.attrs["units"])
        df = traj.copy()
        if "heading" in df.columns:
            df["heading_unwrapped"] = unwrap_deg(df["heading"].to_numpy())
            units["heading_unwrapped"] = units.get("heading", "deg")
        if columns is not None:
            missing = [c for c in columns if c not in df.columns]
            if missing:
                from . import _native
                raise _native.InputError(_unknown("column", missing[0], list(df.columns)))
            df = df[list(columns)]
        df.attrs["units"] = {c: units[c] for c in df.columns}
        return df

    def to_xarray(self, columns: Optional[Sequence[str]] = None):
        """The trajectory as an xarray.Dataset with time as its dimension and CF units.

        Parameters
        ----------
        columns : sequence of str, optional
            The variables (default every column, and "heading_unwrapped"); see `frame`.

        Returns
        -------
        xarray.Dataset
            Dimension "time" (coordinate in s, ``units = "s"``), one variable per column with
            ``attrs["units"]`` in UDUNITS spelling ("degree", "m s-1", ...); the run's summary
            numbers as dataset attributes (``ftsim_*``). Needs xarray (``pip install
            ftsim-ship[xarray]``).
        """
        import xarray as xr
        df = self.frame(columns)
        units = df.attrs["units"]
        time = self.trajectory.index.to_numpy()
        ds = xr.Dataset(
            {c: ("time", df[c].to_numpy(), {"units": cf_units(units.get(c, ""))})
             for c in df.columns if c != "time"},
            coords={"time": ("time", time, {"units": "s", "standard_name": "time",
                                            "long_name": "time since the run's start"})})
        for k, v in self.summary.items():
            if isinstance(v, (int, float, str)) and not isinstance(v, bool):
                ds.attrs[f"ftsim_{k}"] = v
        return ds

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


def _unknown(what: str, name: str, known: Sequence[str]) -> str:
    """"unknown <what> 'name' (did you mean 'x'?; known: ...)"."""
    close = difflib.get_close_matches(name, list(known), n=1, cutoff=0.6)
    hint = f"did you mean '{close[0]}'? " if close else ""
    return f"unknown {what} '{name}' ({hint}known: {', '.join(sorted(known))})"
