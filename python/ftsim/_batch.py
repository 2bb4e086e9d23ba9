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

import json
import pandas as pd

from . import _native
from ._api import _request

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


def batch(cases: Sequence[Mapping[str, Any]], client: Any = None,
          jobs: Optional[int] = None) -> pd.DataFrame:
    """Run many cases; the KPI table, one row per case in the given order (a failed case is a row
    with status "failed" and its error; the batch goes on), as `ftsim batch`.

    A case is a dict: {"kind": "zigzag" | "turn" | "step" | "accel" | "stop", "ship": folder or
    Ship, "speed_kn": ..., and the keyword arguments of ftsim.zigzag() ...}, or {"kind": "run",
    "scenario": file, optionally "speed_kn", "ukc" (as `ftsim batch --speed-kn --ukc`) and
    "duration"}; "id" names the row (default as `ftsim batch`: the scenario's name, _<speed>kn,
    _ukc<pct>; a manoeuvre's kind).

    client: a dask.distributed.Client (a LocalCluster, or a Slurm cluster of dask-jobqueue:
    docs/python.md): every case is a task on the cluster. Without it the cases run on `jobs`
    threads here (default: the CPU count)."""
    cases = list(cases)
    if client is None:
        prepared = [_prepare(c) for c in cases]
        ships = {}
        runnable = []
        for cid, sc, err, key, ship_obj in prepared:
            if sc is not None and not err:
                runnable.append((cid, sc, err))
                if ship_obj is not None:
                    ships[key] = ship_obj
        results = iter(_native.run_batch(runnable, ships, jobs or os.cpu_count() or 1))
        rows = [next(results) if (sc is not None and not err) else _failed(cid, err)
                for cid, sc, err, _, _ in prepared]
        return table(rows)
    # Ship objects travel as their folder; each worker loads it once.
    plain = [{k: (v.folder if isinstance(v, _native.Ship) else v) for k, v in c.items()}
             for c in cases]
    futures = client.map(_run_case, plain, [os.getcwd()] * len(plain), pure=False)
    return table(client.gather(futures))
