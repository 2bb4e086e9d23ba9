"""The design workflow (docs/design_workflow.md) from Python: identify -> tune -> evaluate, and
plan. Thin wrappers over the library functions `ftsim identify | tune | evaluate | plan` call
(analysis/identification.hpp, autopilot/controllers/tuning.hpp, autopilot/metrics.hpp,
analysis/grey_relational.hpp, planning/planner.hpp). Results in the CLI's JSON key names."""
from __future__ import annotations

import json
import math
import os
from typing import Any, Optional, Sequence, Union

import numpy as np
import pandas as pd

from . import _native
from ._docs import doc
from ._errors import in_python_terms
from ._results import Result

_DEG = math.pi / 180.0
_ANGLE = {"deg": _DEG, "rad": 1.0, "deg/s": _DEG, "rad/s": 1.0, "s": 1.0, "": None}


def _series(df: pd.DataFrame, name: str, default_unit: str) -> np.ndarray:
    if name not in df.columns:
        raise _native.InputError(
            f"trajectory: no column '{name}' (columns: {', '.join(map(str, df.columns))})")
    unit = df.attrs.get("units", {}).get(name, default_unit)
    f = _ANGLE.get(unit)
    if f is None:
        raise _native.InputError(f"trajectory: column '{name}' has unit '{unit}'")
    return np.asarray(df[name], dtype=float) * f


@in_python_terms
@doc
def identify(record: Union[Result, pd.DataFrame, str, "os.PathLike[str]"], model: str = "nomoto1",
             method: str = "nls", *, time: str = "time", yaw_rate: str = "r",
             rudder: str = "rudder1", rudder_positive_port: bool = False,
             t_from: float = -1e300, t_to: float = 1e300,
             scale: Optional[float] = None) -> dict[str, Any]:
    """Identify a steering model (nomoto1 | nomoto2 | nonlinear by ls | nls | nlssvm-bas) from a
    zigzag or rudder-step record: a Result, its trajectory DataFrame, or a CSV file (as `ftsim
    identify CSV --model M --method X --json`). scale: the record is at model scale 1/scale; the
    full-scale values are added under "scale"."""
    if isinstance(record, (str, os.PathLike)):
        t, r, d = _native.read_steering_record(os.fspath(record), time, yaw_rate, rudder,
                                               rudder_positive_port, t_from, t_to)
    else:
        df = record.trajectory if isinstance(record, Result) else record
        t = _series(df, time, "s")
        r = _series(df, yaw_rate, "deg/s")
        d = _series(df, rudder, "deg") * (-1.0 if rudder_positive_port else 1.0)
        keep = (t >= t_from) & (t <= t_to)
        t, r, d = t[keep], r[keep], d[keep]
    f = _native.identify(list(t), list(r), list(d), model, method)
    out = _params(f["model"], f)
    out.update(model=f["model"], method=f["method"], rmse_deg_s=f["rmse"] / _DEG,
               amplitude_deg_s=f["amplitude"] / _DEG, samples=len(t))
    if f["std_error"]:
        se = {}
        for k, v in f["std_error"].items():
            se[{"K": "K_per_s", "delta0": "delta0_deg", "alpha": "alpha"}.get(k, k + "_s")] = (
                v / _DEG if k == "delta0" else v * _DEG * _DEG if k == "alpha" else v)
        out["std_error"] = se
    if f["method"] == "nlssvm-bas":
        out.update(gamma=f["gamma"], sigma_s=f["sigma"], bas_iterations=f["iterations"])
    if scale is not None:
        q = _native.steering_to_full_scale(f["K"], f["T"], f["T1"], f["T2"], f["T3"], f["alpha"],
                                           f["delta0"], float(scale))
        full = dict(zip(("K", "T", "T1", "T2", "T3", "alpha", "delta0"), q))
        out["scale"] = {**_params(f["model"], full), "lambda": float(scale)}
    return out


def _params(model: str, p: dict[str, float]) -> dict[str, Any]:
    j: dict[str, Any] = {"K_per_s": p["K"]}
    if model == "nomoto2":
        j.update(T1_s=p["T1"], T2_s=p["T2"], T3_s=p["T3"], T_equivalent_s=p["T"])
    else:
        j["T_s"] = p["T"]
    if model == "nonlinear":
        j.update(alpha=p["alpha"] * _DEG * _DEG, alpha_s2_per_rad2=p["alpha"])
    j["delta0_deg"] = p["delta0"] / _DEG
    return j


@in_python_terms
@doc
def tune(method: str = "imc", *, K: float, T: float, beta: Optional[float] = None,
         scale: Optional[float] = None, n: Optional[float] = None, zeta: float = 1.0,
         omega_n: Optional[float] = None, omega_b: Optional[float] = None) -> dict[str, Any]:
    """Heading-controller gains from a Nomoto model (as `ftsim tune --method imc|fossen --K --T`):
    IMC with beta_c = beta (s; tuned on a 1/scale model if scale is given, eq. 10.3), or Fossen
    with zeta and omega_n / omega_b (rad/s). n (rps): also the propeller-adaptive coefficients
    Kpn, Kin, Kdn (Table 10.4)."""
    # The workflow is the library's (analysis/pid_tuning.hpp), as `ftsim tune` runs it.
    j: dict[str, Any] = {"method": method}
    j.update(_native.tune_heading_pid(method, K, T, beta, scale, zeta, omega_n, omega_b, n))
    return j


@in_python_terms
@doc
def evaluate(runs: Sequence[Union[Result, str, "os.PathLike[str]"]],
             names: Optional[Sequence[str]] = None, weights: Sequence[float] = (),
             *, rudder: str = "rudder1", t_from: float = -1e300,
             t_to: float = 1e300) -> pd.DataFrame:
    """The performance indexes mTEI, MTE (m), mRI, mRTV, mHEI (deg) of each run (a Result or an
    `ftsim run` folder; course-control runs have no track indexes) and their grey relational
    ranking (as `ftsim evaluate`): one row per run."""
    rows, labels = [], []
    for i, run in enumerate(runs):
        if isinstance(run, Result):
            df, summary, label = run.trajectory, run.summary, f"run{i + 1}"
        else:
            folder = os.fspath(run)
            if not os.path.exists(os.path.join(folder, "trajectory.csv")):
                raise _native.InputError(f"{folder}: no trajectory.csv (give ftsim run folders)")
            df = pd.read_csv(os.path.join(folder, "trajectory.csv"))
            units = {}
            cols = []
            for c in df.columns:
                name, _, unit = c.partition(" [")
                cols.append(name)
                units[name] = unit.rstrip("]")
            df.columns = cols
            df.attrs["units"] = units
            sp = os.path.join(folder, "summary.json")
            summary = json.load(open(sp)) if os.path.exists(sp) else {}
            label = os.path.basename(os.path.normpath(folder))
        course = str(summary.get("manoeuvre", "")).upper() == "COURSECONTROL"
        cols = [(c, df.attrs.get("units", {}).get(c, "")) for c in df.columns]
        data = np.ascontiguousarray(df.to_numpy(dtype=float))
        m = list(_native.performance_metrics(cols, data, rudder, t_from, t_to))
        if course:
            m[0] = m[1] = None
        rows.append(m)
        labels.append(label)
    if names is not None:
        if len(names) != len(rows):
            raise _native.InputError(
                f"--names: {len(names)} names for {len(rows)} alternatives")
        labels = list(names)
    degree, rank = _native.grey_relational_ranking(labels, rows, list(weights))
    out = pd.DataFrame(rows, columns=_native.index_names(), dtype=float)
    out.insert(0, "name", labels)
    out["grey_relational_degree"] = degree
    out["rank"] = rank
    return out


@in_python_terms
@doc
def plan(map: str, resolution: float, start: tuple[float, float], goal: tuple[float, float], *,
         method: str = "tfms", saturation: float = 0.8, heading: Optional[float] = None,
         turning_angle: float = 30.0, range: Optional[float] = None, threshold: int = 128,
         tolerance: float = -1.0) -> dict[str, Any]:
    """A track over a grid-map image by FMM | FMS | TFMS | ATFMS (thesis 4.2.3, as `ftsim plan
    --map PNG --resolution M ...`): the plan's numbers, "waypoints" (DataFrame x, y, radius in m;
    x north, y east) and the dense "path" (DataFrame x, y)."""
    d = _native.plan_on_map(os.fspath(map), float(resolution), int(threshold), float(start[0]),
                            float(start[1]), float(goal[0]), float(goal[1]), method,
                            float(saturation), heading, float(turning_angle), range,
                            float(tolerance))
    d["waypoints"] = pd.DataFrame(d["waypoints"], columns=["x", "y", "radius"], dtype=float)
    d["path"] = pd.DataFrame(d["path"], columns=["x", "y"], dtype=float)
    return d
