"""Batches of runs: ftsim.batch(cases) -> the table of `ftsim batch`, one row per case in order.

Without a client the cases run on a pool of threads in this process (ftsim::run_batch, the code of
`ftsim batch`, each ship loaded once and shared read-only). With a dask.distributed Client every
case is a task on the cluster; each worker process loads a ship once and keeps it for the tasks
that need it (a per-worker cache), and each task runs its case through the same ftsim::run_batch.
"""
from __future__ import annotations

import math
import os
import threading
from typing import Any, Iterable, Mapping, Optional, Sequence

import inspect
import json

import numpy as np
import pandas as pd

from . import _api, _native
from ._api import _request
from ._docs import doc
from ._errors import in_python_terms, python_terms
from ._results import Interrupted, _unknown

MANOEUVRES = ("zigzag", "turn", "step", "accel", "stop")
_FIELDS = {"first": "side"}  # keyword of ftsim.zigzag() -> ManoeuvreRequest field


def _fmt(v: float) -> str:
    return f"{v:g}"


def _prepare(case: Mapping[str, Any]):
    """(id, scenario or None, load error, ship key, Ship or None) of one case."""
    case = dict(case)
    kind = case.pop("kind", None)
    given_id = case.pop("id", None)
    if kind == "run":
        path = case.pop("scenario", None)
        speed = case.pop("speed_kn", None)
        ukc = case.pop("ukc", None)
        duration = case.pop("duration", None)
        if path is None:
            return given_id or "run", None, "run case: missing 'scenario' (a scenario file)", "", None
        if case:
            return (given_id or str(path), None,
                    f"run case: unknown keys {sorted(case)} (scenario, speed_kn, ukc, duration)",
                    "", None)
        try:
            ((cid, sc, err),) = _native.make_batch(
                [os.fspath(path)], [] if speed is None else [float(speed)],
                [] if ukc is None else [float(ukc)])
            if not err and duration is not None:
                sc = sc.with_duration(float(duration))
        except _native.InputError as e:
            return given_id or str(path), None, str(e), "", None
        return given_id or cid, sc, err, sc.ship, None
    if kind in MANOEUVRES:
        ship = case.pop("ship", None)
        speed = case.pop("speed_kn", None)
        cid = given_id or f"{kind}_{_fmt(round(float(speed or 0) * 100) / 100)}kn" + (
            f"_ukc{_fmt(float(case['ukc']))}" if case.get("ukc") is not None else "")
        if ship is None or speed is None:
            return cid, None, f"{kind} case: needs 'ship' and 'speed_kn'", "", None
        ship_obj = ship if isinstance(ship, _native.Ship) else None
        folder = ship.folder if ship_obj else os.fspath(ship)
        kw = {_FIELDS.get(k, k): v for k, v in case.items()}
        try:
            req = _request(kind, folder, speed, **kw)
            sc = _native.manoeuvre_scenario(req, "")
        except (_native.InputError, TypeError) as e:
            return cid, None, str(e), folder, ship_obj
        return cid, sc, "", folder, ship_obj
    return (given_id or str(kind), None,
            f"unknown case kind '{kind}' (run, {', '.join(MANOEUVRES)})", "", None)


def _failed(cid: str, error: str) -> dict[str, Any]:
    # The row ftsim::run_batch gives a case that could not be set up.
    return {"id": cid, "ok": False, "error": error, "end_reason": "", "sailed_time": 0.0,
            "events": 0, "kpis": "{}"}


# -------------------------------------------------------------- per-worker ship cache (Dask)
_SHIPS: dict[str, _native.Ship] = {}
_SHIP_LOADS: dict[str, int] = {}
_LOCK = threading.Lock()


def _cached_ship(folder: str) -> Optional[_native.Ship]:
    """The ship of `folder`, loaded once per process (a worker's cache); None if it does not load
    (run_batch then reports the load error on the case, in the CLI's words)."""
    with _LOCK:
        if folder not in _SHIPS:
            try:
                _SHIPS[folder] = _native.Ship.load(folder)
            except Exception:
                return None
            _SHIP_LOADS[folder] = _SHIP_LOADS.get(folder, 0) + 1
        return _SHIPS[folder]


def ship_loads() -> dict[str, int]:
    """How often this process loaded each ship for batch tasks (tests: once per worker)."""
    with _LOCK:
        return dict(_SHIP_LOADS)


def _run_case(case: Mapping[str, Any], cwd: str) -> dict[str, Any]:
    """One case on a worker (a Dask task): relative paths resolve against the client's cwd."""
    if os.getcwd() != cwd:  # workers of a remote cluster may start elsewhere
        os.chdir(cwd)
    cid, sc, err, key, ship_obj = _prepare(case)
    if sc is None or err:
        return _failed(cid, err)
    ship = ship_obj or _cached_ship(key)
    ships = {key: ship} if ship is not None else {}
    (row,) = _native.run_batch([(cid, sc, err)], ships, 1)
    return row


# ------------------------------------------------------------------------------ the table
def _dedup(ids: Iterable[str]) -> list[str]:
    out, seen = [], set()
    for base in ids:  # as make_batch: distinct folder names
        i, k = base, 2
        while i in seen:
            i = f"{base}_{k}"
            k += 1
        seen.add(i)
        out.append(i)
    return out


def table(rows: Sequence[Mapping[str, Any]]) -> pd.DataFrame:
    """The batch table of `ftsim batch` (batch.csv) as a DataFrame: id, status, end_reason,
    sailed_time [s], events, the numeric KPIs (union in first-seen order; NaN = undefined),
    error. Numbers at full precision (batch.csv prints 8 significant digits)."""
    kpis = [json.loads(r["kpis"]) for r in rows]
    keys: list[str] = []
    seen: set[str] = set()
    for k in kpis:
        for name, v in k.items():
            numeric = v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))
            if numeric and name not in seen:
                seen.add(name)
                keys.append(name)
    ids = _dedup([r["id"] for r in rows])
    data: dict[str, list[Any]] = {
        "id": ids,
        "status": ["ok" if r["ok"] else "failed" for r in rows],
        "end_reason": [r["end_reason"] for r in rows],
        "sailed_time [s]": [float(r["sailed_time"]) if r["ok"] else math.nan for r in rows],
        "events": [int(r["events"]) for r in rows],
    }
    for name in keys:
        col = []
        for k in kpis:
            v = k.get(name)
            ok = isinstance(v, (int, float)) and not isinstance(v, bool)
            col.append(float(v) if ok else math.nan)
        data[name] = col
    data["error"] = [r["error"] for r in rows]
    return pd.DataFrame(data)


# ------------------------------------------------------------------ inputs, checks, units
_RUN_KEYS = ("kind", "id", "scenario", "speed_kn", "ukc", "duration")
INPUT_UNITS = {"speed_kn": "kn", "rudder": "deg", "heading": "deg", "ukc": "%", "depth": "m",
               "rps": "1/s", "rpm": "rpm", "initial_heading": "deg", "dt": "s",
               "output_period": "s", "duration": "s", "end_heading": "deg", "end_speed": "m/s",
               "executes": "", "first": "", "side": "", "integrator": "", "ship": "",
               "scenario": "", "kind": ""}
# KPI names end in their unit (summary.json: first_overshoot_deg, period_s, MTE_m, ...).
_SUFFIX_UNITS = (("_deg_s", "deg/s"), ("_deg", "deg"), ("_m_s", "m/s"), ("_kn", "kn"),
                 ("_pct", "%"), ("_rpm", "rpm"), ("_rps", "1/s"), ("_s", "s"), ("_m", "m"),
                 ("_N", "N"), ("_Nm", "N m"))


def _keys(kind: str) -> tuple[str, ...]:
    if kind == "run":
        return _RUN_KEYS
    params = [p for p in inspect.signature(getattr(_api, kind)).parameters if p != "out"]
    return ("kind", "id", *params)


def check_cases(cases: Sequence[Any]) -> None:
    """InputError for a case that is not a dict, has an unknown kind or an unknown key (with
    the nearest known one), before anything runs."""
    kinds = ("run", *MANOEUVRES)
    for i, c in enumerate(cases):
        if not isinstance(c, Mapping):
            raise _native.InputError(f"case {i}: a dict, not {type(c).__name__}")
        kind = c.get("kind")
        if kind not in kinds:
            raise _native.InputError(f"case {i}: " + _unknown("kind", str(kind), kinds))
        known = _keys(kind)
        for k in c:
            if k not in known:
                raise _native.InputError(f"case {i} ({kind}): " + _unknown("key", str(k), known))


def _inputs(cases: Sequence[Mapping[str, Any]]) -> dict[str, list[Any]]:
    """Every input of the cases as a column (first-seen order; None where a case lacks it)."""
    names: list[str] = ["kind"]
    for c in cases:
        for k in c:
            if k not in names and k != "id":
                names.append(k)
    cols: dict[str, list[Any]] = {}
    for n in names:
        col = []
        for c in cases:
            v = c.get(n)
            col.append(v.folder if isinstance(v, _native.Ship) else
                       os.fspath(v) if isinstance(v, os.PathLike) else v)
        cols[n] = col
    return cols


def _units(columns: Sequence[str]) -> dict[str, str]:
    out = {}
    for c in columns:
        if c in INPUT_UNITS:
            out[c] = INPUT_UNITS[c]
        elif c.endswith(" [s]"):
            out[c] = "s"
        else:
            for suffix, unit in _SUFFIX_UNITS:
                if c.endswith(suffix):
                    out[c] = unit
                    break
    return out


def _with_inputs(t: pd.DataFrame, cases: Sequence[Mapping[str, Any]]) -> pd.DataFrame:
    cols = _inputs(cases)
    for k, (name, col) in enumerate(cols.items()):
        t.insert(1 + k, name, pd.array(col, dtype=object) if any(
            isinstance(v, str) or v is None for v in col) else col)
    t.attrs["inputs"] = list(cols)
    t.attrs["units"] = _units(list(t.columns))
    return t


def _frames(rows: Sequence[Mapping[str, Any]], ids: Sequence[str]) -> dict[str, pd.DataFrame]:
    out = {}
    for r, cid in zip(rows, ids):
        cols = r.get("columns") or []
        names = [c[0] for c in cols]
        df = pd.DataFrame(r["data"], columns=names, copy=False)
        if "time" in names:
            df.index = pd.Index(r["data"][:, names.index("time")], name="t")
        df.attrs["units"] = {c[0]: c[1] for c in cols}
        out[cid] = df
    return out


def _progress(progress: Any, total: int):
    """(callback(done, total), close) of the progress argument."""
    if progress is None or progress is False:
        return None, lambda: None
    if progress is True:
        try:
            from tqdm.auto import tqdm
        except ImportError:
            return None, lambda: None
        bar = tqdm(total=total, unit="case")

        def update(done: int, _total: int) -> None:
            bar.update(done - bar.n)

        return update, bar.close
    return progress, lambda: None


@in_python_terms
@doc
def batch(cases: Sequence[Mapping[str, Any]], client: Any = None, jobs: Optional[int] = None,
          *, progress: Any = None, trajectories: bool = False, as_completed: bool = False):
    """Run many cases; the KPI table, one row per case in the given order (as `ftsim batch`).

    A failed case is a row with status "failed" and its error; the batch goes on. The table has
    the columns of batch.csv (id, status, end_reason, sailed_time [s], events, the numeric KPIs,
    error) and, after id, every input of the cases (kind, ship or scenario, speed_kn, ...; the
    names in ``attrs["inputs"]``); units of the inputs and KPIs in ``attrs["units"]``.
    Default ids as `ftsim batch`: the scenario's name, _<speed>kn, _ukc<pct>; a manoeuvre's kind.
    With a client each case is a task on the Dask cluster (a LocalCluster, or a Slurm cluster
    of dask-jobqueue: docs/python.md); else the cases run on `jobs` threads here.

    Ctrl-C stops the running cases within a tick and raises `Interrupted`, whose ``result`` is
    the table of the cases that finished (with trajectories=True: the pair).

    Returns
    -------
    pandas.DataFrame, or (DataFrame, dict) with trajectories=True, or a list of futures with
    as_completed=True.
    """
    cases = list(cases)
    check_cases(cases)
    report, close = _progress(progress, len(cases))
    try:
        if client is None:
            return _threaded(cases, jobs, report, trajectories)
        if trajectories:
            raise _native.InputError("trajectories: with threads only (not with a client)")
        return _dask(cases, client, report, as_completed)
    finally:
        close()


def _threaded(cases, jobs, report, trajectories):
    prepared = [_prepare(c) for c in cases]
    ships = {}
    runnable = []
    for cid, sc, err, key, ship_obj in prepared:
        if sc is not None and not err:
            runnable.append((cid, sc, err))
            if ship_obj is not None:
                ships[key] = ship_obj
    out = _native.run_pool_cases(runnable, ships, jobs or os.cpu_count() or 1, report,
                                 trajectories)
    results = iter(out["rows"])
    rows = [next(results) if (sc is not None and not err) else
            {**_failed(cid, err), "finished": True, "columns": [], "data": np.zeros((0, 0))}
            for cid, sc, err, _, _ in prepared]
    for r in rows:
        r["error"] = python_terms(r["error"])
    t = _with_inputs(table(rows), cases)
    result: Any = t
    if trajectories:
        result = (t, _frames(rows, list(t["id"])))
    if out["interrupted"]:
        keep = np.array([bool(r["finished"]) for r in rows])
        part = t[keep]
        part.attrs.update(t.attrs)
        if trajectories:
            part = (part, {k: v for k, v in result[1].items() if k in set(part["id"])})
        raise Interrupted(f"interrupted: {int(keep.sum())} of {len(rows)} cases finished (their "
                          "rows: .result)", part)
    return result


def _dask(cases, client, report, as_completed):
    # Ship objects travel as their folder; each worker loads it once.
    plain = [{k: (v.folder if isinstance(v, _native.Ship) else v) for k, v in c.items()}
             for c in cases]
    futures = client.map(_run_case, plain, [os.getcwd()] * len(plain), pure=False)
    if as_completed:
        return futures
    try:
        if report is not None:
            import distributed
            for n, _ in enumerate(distributed.as_completed(futures), 1):
                report(n, len(futures))
        rows = client.gather(futures)
    except KeyboardInterrupt:
        client.cancel([f for f in futures if not f.done()])
        keep = [i for i, f in enumerate(futures) if f.status == "finished"]
        done = client.gather([futures[i] for i in keep])
        part = _with_inputs(table(done), [cases[i] for i in keep])
        raise Interrupted(f"interrupted: {len(keep)} of {len(futures)} cases finished (their "
                          "rows: .result)", part) from None
    return _with_inputs(table(rows), cases)


def futures_table(futures: Sequence[Any], cases: Sequence[Mapping[str, Any]]) -> pd.DataFrame:
    """The batch table of the futures that ``batch(..., client=, as_completed=True)`` returned
    (after they finished), as batch() gives it."""
    return _with_inputs(table([f.result() for f in futures]), list(cases))
