"""Steering from Python: a ship model stepped by the caller (`Simulation`), ftsim's autopilots
as a controller the caller steps (`Controller`), and a ship's tables read and changed in memory
(`Ship.tables`, `Ship.with_factor`, `Ship.with_table`).

Both classes run the handles of the C interface (include/ftsim/c/ftsim.h, docs/embedding.md):
the same code a C host or an FMU runs. Units are SI throughout (m, s, m/s, rad, rad/s, 1/s);
rudder angles positive to starboard; x north, y east (docs/conventions.md).
"""
from __future__ import annotations

import difflib
import math
import numbers
import os
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np
import pandas as pd

from . import _native
from ._api import PathLike, ShipLike, _scenario, _ship
from ._docs import PARAMS, doc

Ship = _native.Ship

#: Units of the keys of `Simulation.state` (and of the rows of `Simulation.run`).
STATE_UNITS = {
    "t": "s", "x": "m", "y": "m", "z": "m", "roll": "rad", "pitch": "rad", "heading": "rad",
    "u": "m/s", "v": "m/s", "w": "m/s", "p": "rad/s", "q": "rad/s", "r": "rad/s",
    "u_water": "m/s", "v_water": "m/s", "w_water": "m/s", "p_water": "rad/s",
    "q_water": "rad/s", "r_water": "rad/s", "rudder": "rad", "rudder_limit": "-",
    "rps": "1/s", "pitch_ratio": "-", "depth": "m", "current_north": "m/s",
    "current_east": "m/s", "bank_distance_port": "m", "bank_distance_starboard": "m",
}

PARAMS.update({
    "environment": ("path or dict, optional",
                    "With a ship as the first argument: the water it sails in, as the fields of "
                    "a scenario's <environment> in a dict (e.g. {'depth': (14.4, 'm'), "
                    "'current': ...}, docs/scenario.md), or a scenario file whose environment, "
                    "approach and step are taken with this ship. Default: the water of ukc / "
                    "depth (deep without)."),
    "source": ("path, dict, Scenario or Ship",
               "A scenario (file, dict as for `scenario_xml`, or Scenario): its ship, environment, "
               "step and steady approach; or a ship (Ship or ship folder) on a straight approach "
               "at speed_kn."),
    "orders": ("float, dict or None",
               "The orders held during dt: a rudder angle (rad, + starboard; every rudder), or a "
               "dict with any of 'rudder' (rad, one value or one per rudder), 'rps' (1/s, one or "
               "one per propeller), 'pitch_ratio' (P/D), 'rudder_status' (0 defect, 1 half rate, "
               "2 normal), e.g. the orders `Controller.step` returns. What is not given is held "
               "from the last orders. None: hold the last orders."),
    "rudder_series": ("(array, array), optional",
                      "Rudder orders as a time series (t in s, delta in rad, + starboard), "
                      "linearly interpolated at every step (held at the ends)."),
    "rps_series": ("(array, array), optional",
                   "Propeller-rate orders as a time series (t in s, rate in 1/s)."),
    "step": ("float, optional",
             "The time between the calls of controller / the time series (s). Default: the "
             "scenario's control period."),
    "autopilot": ("path", "An autopilot file (docs/autopilot.md; thesis appendix 10.2)."),
    "track": ("path, optional",
              "A track file (ftsim track XML or the thesis's alg format) instead of the "
              "autopilot's own."),
    "origin": ("(float, float)",
               "The host frame's origin in the track's frame (m): the controller works with "
               "x + origin[0], y + origin[1]."),
    "control_period": ("float, optional",
                       "The control period (s). Default: the one `ftsim run` gives the autopilot "
                       "(1 / RunFreq); give the scenario's to match a run exactly."),
    "approach_rps": ("float, optional",
                     "The propeller rate (1/s) the autopilot holds when it orders none. "
                     "Default: the first measurement's."),
    "t": ("float", "Time (s); must not go backwards."),
    "measurement": ("dict",
                    "The ship's state, as `Simulation.state` (at least x, y, heading, u, v, r, "
                    "rudder, rps; the rest may be left out)."),
    "state": ("dict", "A state as `Simulation.state` (t, x, y, heading, u, v, r, rudder, rps; "
                      "the water-relative velocities and the environment are computed)."),
    "speed": ("float", "The desired speed through the water (m/s), >= 0."),
    "name": ("str", "A table's name (`Ship.tables` lists them), e.g. 'N_gamma'."),
    "factor": ("float", "The factor every value of the table's value columns is multiplied by."),
    "values": ("array-like", "The table's values: one row per row of the table, every column "
                             "(the first, the axis, is kept as it is)."),
})


def _is_ship_folder(x: Any) -> bool:
    return isinstance(x, _native.Ship) or (isinstance(x, (str, os.PathLike))
                                            and os.path.isdir(os.fspath(x)))


def _check_dt(dt: Any, what: str = "dt") -> float:
    if isinstance(dt, bool) or not isinstance(dt, numbers.Real):
        raise _native.InputError(f"{what} must be a number of seconds, got {dt!r}")
    dt = float(dt)
    if not math.isfinite(dt) or dt <= 0:
        raise _native.InputError(f"{what} must be a finite number of seconds > 0, got {dt!r}")
    return dt


def _values(v: Any, n: int, key: str) -> list[float]:
    if isinstance(v, numbers.Real) and not isinstance(v, bool):
        out = [float(v)] * n
    else:
        try:
            out = [float(x) for x in v]
        except TypeError:
            raise _native.InputError(f"orders: '{key}' must be a number or a sequence of {n} "
                                     f"numbers, got {v!r}") from None
    if len(out) != n:
        raise _native.InputError(f"orders: '{key}' has {len(out)} values; the ship has {n}")
    bad = [x for x in out if not math.isfinite(x)]
    if bad:
        raise _native.InputError(f"orders: '{key}' is not finite ({bad[0]!r})")
    return out


def _ship_in(folder: str, speed_kn: float, environment: Mapping[str, Any],
             approach: _native.Scenario, rps: Optional[float], dt: Optional[float],
             initial_heading: float, base_dir: Optional[PathLike]) -> _native.Scenario:
    """The scenario of a ship on a straight approach in the water of an environment dict."""
    from ._api import _section, _coeff
    auto = approach.autopilot_xml()
    auto = auto[auto.index("<autopilot"):]
    body = [_coeff("ship", os.path.abspath(folder)), _coeff("speed", (speed_kn, "kn")),
            _coeff("heading", (float(initial_heading), "deg"))]
    if rps is not None:
        body.append(_coeff("rps", (float(rps), "1/s")))
    if dt is not None:
        body.append(_coeff("dt", (float(dt), "s")))
    xml = "<scenario>\n" + "\n".join(body) + "\n" + _section("environment", environment) + \
        "\n" + auto + "\n</scenario>"
    return _native.parse_scenario(xml, "<environment dict>",
                                  os.fspath(base_dir) if base_dir is not None else ".")


_ORDER_KEYS = ("rudder", "rps", "pitch_ratio", "rudder_status")


class Simulation:
    """A ship model stepped by the caller: orders in, state out (the C interface's ship model).

    ``Simulation(scenario)`` takes the scenario's ship, environment, step and steady approach
    (as `ftsim run` prepares it); ``Simulation(ship, speed_kn=8, ukc=20)`` a ship on a steady
    straight approach (the `ftsim step` approach with the rudder amidships). The actuators follow
    the orders with their rates, dead time and limits (steering gear, engine).

    Attributes: `state` (dict, SI: see STATE_UNITS), `time` (s), `tick` (the integration step,
    s), `control_period` (s), `ended` / `end_reason` (grounding, bank contact, ...), `orders`
    (the orders held), `events` (texts since the start).
    """

    @doc
    def __init__(self, source: Union[PathLike, Mapping[str, Any], _native.Scenario, ShipLike],
                 environment: Optional[Union[PathLike, Mapping[str, Any]]] = None, *,
                 speed_kn: Optional[float] = None, ukc: Optional[float] = None,
                 depth: Optional[float] = None, rps: Optional[float] = None,
                 initial_heading: float = 0.0, dt: Optional[float] = None,
                 ship: Optional[ShipLike] = None, base_dir: Optional[PathLike] = None):
        """A ship model to step: from a scenario, or a ship in the water given.

        ship (with a scenario): a loaded (or edited, `Ship.with_factor`) ship used for the
        scenario's ship folder."""
        if _is_ship_folder(source):
            if ship is not None:
                raise _native.InputError("ship: give the ship once (as the first argument)")
            ship = _ship(source)
            if environment is not None and not isinstance(environment, Mapping):
                # A scenario file: its water, approach and step, with this ship.
                sc = _scenario(environment, base_dir).with_ship(ship.folder)
                if speed_kn is not None:
                    sc = sc.with_speed(float(speed_kn))
            else:
                if speed_kn is None:
                    raise _native.InputError("speed_kn: a ship needs the approach speed (kn)")
                req = _native.ManoeuvreRequest()
                req.kind = "step"
                req.ship = ship.folder
                req.speed_kn = float(speed_kn)
                # The orders come from the caller: the step manoeuvre only sets up the
                # approach (steady, straight, at speed_kn); its own rudder is never applied.
                req.rudder = 1.0
                req.initial_heading_deg = float(initial_heading)
                for k, v in (("ukc", ukc), ("depth", depth), ("rps", rps), ("dt", dt)):
                    if v is not None:
                        setattr(req, k, float(v))
                sc = _native.manoeuvre_scenario(req, "")
                if environment is not None:
                    # An <environment> section as a dict (the keys of docs/scenario.md's
                    # environment): the scenario of that water with the approach above.
                    if ukc is not None or depth is not None:
                        raise _native.InputError("environment: give the depth (or ukc) in the "
                                                 "environment dict, not as ukc / depth as well")
                    sc = _ship_in(ship.folder, float(speed_kn), environment, sc, rps, dt,
                                  initial_heading, base_dir)
        else:
            if environment is not None:
                raise _native.InputError("environment: a scenario has its own environment; give "
                                         "it with a ship as the first argument")
            sc = source if isinstance(source, _native.Scenario) else _scenario(source, base_dir)
            if speed_kn is not None:
                sc = sc.with_speed(float(speed_kn))
            if ship is not None:
                ship = _ship(ship)
                if not os.path.samefile(ship.folder, sc.ship):
                    raise _native.InputError(f"ship: the scenario's ship is '{sc.ship}', not "
                                             f"'{ship.folder}'")
        self.scenario = sc
        self.ship = ship
        self._h = _native.ShipSim(sc, ship)
        self._info = self._h.info()
        self.tick: float = self._info["tick"]
        self.control_period: float = self._info["control_period"]
        self.duration: float = self._info["duration"]
        self._state = self._h.state()
        self.orders: dict[str, Any] = {
            "rudder": list(self._state["rudder"]), "rps": list(self._state["rps"]),
            "pitch_ratio": self._state["pitch_ratio"],
            "rudder_status": [2] * self._info["n_rudders"]}
        self.ended = False
        self.end_reason = ""
        self.events: list[str] = []

    def __repr__(self) -> str:
        if not hasattr(self, "_state"):
            return "Simulation(<not opened>)"
        return (f"Simulation({self.scenario.name!r}, t = {self.time:g} s, tick {self.tick:g} s"
                f"{', ended: ' + self.end_reason if self.ended else ''})")

    @property
    def state(self) -> dict[str, Any]:
        """The state now (a new dict; SI units: STATE_UNITS)."""
        return dict(self._state)

    @property
    def time(self) -> float:
        """The simulation time (s)."""
        return self._state["t"]

    def _orders(self, orders: Any) -> dict[str, Any]:
        o = dict(self.orders)
        nr, np_ = self._info["n_rudders"], self._info["n_propellers"]
        if orders is None:
            return o
        if isinstance(orders, numbers.Real) and not isinstance(orders, bool):
            o["rudder"] = _values(orders, nr, "rudder")
            return o
        if not isinstance(orders, Mapping):
            raise _native.InputError(f"orders must be a rudder angle (rad) or a dict with "
                                     f"{', '.join(_ORDER_KEYS)}; got {type(orders).__name__}")
        for k in orders:
            if k not in _ORDER_KEYS:
                near = difflib.get_close_matches(str(k), _ORDER_KEYS, 1)
                raise _native.InputError(f"orders: unknown key '{k}'" + (
                    f" (did you mean '{near[0]}'?)" if near else
                    f" (known: {', '.join(_ORDER_KEYS)})"))
        if orders.get("rudder") is not None:
            o["rudder"] = _values(orders["rudder"], nr, "rudder")
        if orders.get("rps") is not None:
            o["rps"] = _values(orders["rps"], np_, "rps")
        if orders.get("pitch_ratio") is not None:
            o["pitch_ratio"] = _values(orders["pitch_ratio"], np_, "pitch_ratio")
        if orders.get("rudder_status") is not None:
            o["rudder_status"] = [int(x) for x in _values(orders["rudder_status"], nr,
                                                          "rudder_status")]
        return o

    @doc(dt=("float, optional", "The time to advance (s), > 0, a whole number of the ship's "
                                "ticks. Default: one control period."))
    def step(self, orders: Any = None, dt: Optional[float] = None) -> dict[str, Any]:
        """Advance dt seconds under the orders (held for dt); returns the new state.

        Once the run has ended (grounding, bank contact when the scenario stops on it,
        leaving the domain) `ended` is True and a further step raises SimulationError;
        `set_state` starts again."""
        if self.ended:
            raise _native.SimulationError(f"the run has ended ({self.end_reason}) at t = "
                                          f"{self.time:g} s: set_state(...) to start again")
        dt = self.control_period if dt is None else _check_dt(dt)
        o = self._orders(orders)
        state, stopped = self._h.step(o["rudder"], o["rps"], o["pitch_ratio"],
                                      o["rudder_status"], dt)
        self.orders = o
        self._state = state
        self.events += self._h.events()
        if stopped:
            self.ended = True
            self.end_reason = self._h.end_reason()
        return dict(state)

    @doc
    def set_state(self, state: Mapping[str, Any]) -> None:
        """Set the full state (t, position, heading, velocities, actuators) and start again."""
        self._h.set_state(dict(state))
        self._state = self._h.state()
        self.orders.update(rudder=list(self._state["rudder"]), rps=list(self._state["rps"]))
        self.ended = False
        self.end_reason = ""

    def sample(self) -> dict[str, Any]:
        """The environment at the ship now: depth (m; at bow and stern too), water level (m),
        current north / east (m/s), wind speed (m/s) and direction (rad, from), the distances
        from the centreline to the keel-level bank lines (m, port / starboard; inf without
        banks) and whether the ship is outside the waterway's domain."""
        return self._h.sample()

    @doc(rudder=PARAMS["rudder_series"], rps=PARAMS["rps_series"],
         returns_="pandas.DataFrame\n    The state at every step, indexed by t (s); SI units in "
         "attrs['units'], attrs['end_reason'] and attrs['events'].")
    def run(self, duration: Optional[float] = None, *, controller: Optional[Any] = None,
            rudder: Optional[Sequence[Any]] = None, rps: Optional[Sequence[Any]] = None,
            step: Optional[float] = None) -> pd.DataFrame:
        """Sail for `duration` s (default: the scenario's duration from the time now), steered
        by a controller callback, time series of orders, or the orders held.

        At every step the orders are those of `controller` (when given), over which the time
        series (`rudder`, `rps`) take the rudder / propeller rate. Ends early when the ship's
        run ends (grounding, ...) or a `Controller` has finished its track. Returns the states
        at the steps (a DataFrame indexed by t; SI units in attrs['units'], plus the orders held
        after each state: rudder_order1.., rps_order1..)."""
        dur = (self.duration - self.time) if duration is None else _check_dt(duration,
                                                                               "duration")
        h = self.control_period if step is None else _check_dt(step, "step")
        series = []
        for key, ts in (("rudder", rudder), ("rps", rps)):
            if ts is None:
                continue
            try:
                tt, vv = (np.asarray(a, dtype=float) for a in ts)
            except (TypeError, ValueError):
                raise _native.InputError(f"{key}: give (t, values), two arrays of numbers") \
                    from None
            if tt.ndim != 1 or tt.shape != vv.shape or tt.size == 0:
                raise _native.InputError(f"{key}: t and values must be 1-D arrays of one length")
            if not (np.all(np.isfinite(tt)) and np.all(np.isfinite(vv))):
                raise _native.InputError(f"{key}: the time series has values that are not "
                                         "finite")
            if np.any(np.diff(tt) <= 0):
                raise _native.InputError(f"{key}: the times must increase")
            series.append((key, tt, vv))
        ctl = controller
        if isinstance(controller, Controller):
            ctl = controller._callback()
        elif controller is not None and not callable(controller):
            raise _native.InputError("controller must be callable(t, state) -> orders or a "
                                     "Controller")
        ticks = int(round(dur / self.tick))
        every = max(1, int(round(h / self.tick)))
        rows = [self._row()]
        k = 0
        while k < ticks and not self.ended:
            t = self.time
            orders: dict[str, Any] = {}
            if ctl is not None:
                got = ctl(t, self.state)
                if got is StopIteration:
                    break
                if got is not None:
                    orders = dict(self._orders(got))
            for key, tt, vv in series:
                orders[key] = float(np.interp(t, tt, vv))
            n = min(every, ticks - k)
            self.step(orders or None, n * self.tick)
            k += n
            rows.append(self._row())
        units = dict(STATE_UNITS)
        df = pd.DataFrame(rows)
        for c in df.columns:
            if c.startswith("rudder_order"):
                units[c] = "rad"
            elif c.startswith("rps_order"):
                units[c] = "1/s"
            elif c[-1].isdigit():
                units[c] = units.get(c.rstrip("0123456789"), "-")
        df.index = pd.Index(df["t"].to_numpy(), name="t")
        df.attrs["units"] = {c: units.get(c, "-") for c in df.columns}
        df.attrs["end_reason"] = self.end_reason or (
            "controller finished" if k < ticks else "time limit")
        df.attrs["events"] = list(self.events)
        return df

    def _row(self) -> dict[str, Any]:
        s = self._state
        row = {k: v for k, v in s.items() if not isinstance(v, (list, type(None)))}
        for key in ("rudder", "rudder_limit", "rps", "pitch_ratio"):
            if s.get(key) is not None:
                for i, v in enumerate(s[key], 1):
                    row[f"{key}{i}"] = v
        for i, v in enumerate(self.orders["rudder"], 1):
            row[f"rudder_order{i}"] = v
        for i, v in enumerate(self.orders["rps"], 1):
            row[f"rps_order{i}"] = v
        return row


class Controller:
    """One of ftsim's autopilots (COURSECONTROL / TRACKCONTROL codes 0-40, VOLG_BAAN = the PMTC)
    as a controller to step: measurement in, orders out (the C interface's controller).

    The caller may step at any rate: the controller decides at its own control ticks (t_0 + k
    period, t_0 the first step's t) and holds its orders in between, exactly as in `ftsim run`.
    Attributes: `status` (cross-track error m, heading error rad, waypoint index, ...),
    `finished`.
    """

    @doc(environment=("path, optional",
                      "A scenario file whose environment the controller's internal model uses "
                      "(VOLG_BAAN's predictions). Default: deep still water."),
         ship=("Ship or path", "The controller's ship: a loaded `Ship` or its folder."))
    def __init__(self, autopilot: PathLike, ship: ShipLike, *, track: Optional[PathLike] = None,
                 environment: Optional[PathLike] = None, origin: tuple = (0.0, 0.0),
                 control_period: Optional[float] = None, approach_rps: Optional[float] = None,
                 jobs: int = 1):
        """Open an autopilot file with its ship (the controller's own model: particulars,
        steering gear, and the PMTC's predictions)."""
        sh = _ship(ship)
        cp = 0.0 if control_period is None else _check_dt(control_period, "control_period")
        ox, oy = (float(v) for v in origin)
        if int(jobs) < 1:
            raise _native.InputError(f"jobs must be >= 1, got {jobs!r}")
        self.autopilot = os.fspath(autopilot)
        self.ship = sh
        self._h = _native.NativeController(
            self.autopilot, sh, ox, oy, os.fspath(track) if track is not None else None,
            os.fspath(environment) if environment is not None else None, cp,
            None if approach_rps is None else float(approach_rps), int(jobs))
        self.finished = False

    def __repr__(self) -> str:
        return f"Controller({self.autopilot!r}, {self.ship!r})"

    @classmethod
    @doc(sim=("Simulation", "The simulation whose scenario names the autopilot (its file, "
                            "track, ship, environment and control period)."))
    def for_simulation(cls, sim: "Simulation", *, jobs: int = 1) -> "Controller":
        """The controller of a simulation's scenario, as `ftsim run` sets it up: the autopilot
        file and its track, the scenario's ship (the simulation's, edited or not) and
        environment, the scenario's control period."""
        sc = sim.scenario
        if not sc.autopilot_file:
            raise _native.InputError(f"scenario '{sc.name}' names no autopilot file (a manoeuvre "
                                     "or an inline autopilot): give Controller(autopilot, ship)")
        env = sc.file if sc.file and os.path.isfile(sc.file) else None
        return cls(sc.autopilot_file, sim.ship if sim.ship is not None else sc.ship,
                   track=sc.track, environment=env, control_period=sim.control_period,
                   jobs=jobs)

    @doc
    def step(self, t: float, measurement: Mapping[str, Any]) -> dict[str, Any]:
        """The orders at time t for the measured state: a dict with 'rudder' (rad, one per
        rudder), 'rps' (1/s, one per propeller), 'rudder_status', 'pitch_ratio' (or None) — the
        orders `Simulation.step` takes. After the end of the track `finished` is True and the
        orders stay the last ones."""
        if isinstance(t, bool) or not isinstance(t, numbers.Real) or not math.isfinite(t):
            raise _native.InputError(f"t must be a finite number of seconds, got {t!r}")
        orders, finished = self._h.step(float(t), dict(measurement))
        self.finished = finished
        return orders

    @property
    def status(self) -> dict[str, Any]:
        """At the last control tick: cross_track_error (m, + = starboard of the track),
        heading_error (rad, desired - actual), desired_heading (rad), along_track (m),
        waypoint_index (1-based), finished, last_control_time (s), control_period (s), events
        (texts since the last status) and warnings (of the autopilot file)."""
        return self._h.status()

    @doc
    def set_track(self, track: PathLike) -> None:
        """Steer along another track file; the controller restarts at its next step."""
        self._h.set_track(os.fspath(track))
        self.finished = False

    @doc
    def set_desired_speed(self, speed: float) -> None:
        """A constant desired speed (needs SpeedControl 1, or VOLG_BAAN); restarts."""
        self._h.set_desired_speed(float(speed))

    def reset(self) -> None:
        """Back to the state after opening (the next step is a first step again)."""
        self._h.reset()
        self.finished = False

    def _callback(self) -> Callable[[float, dict], Any]:
        def call(t: float, state: dict) -> Any:
            if self.finished:
                return StopIteration
            orders = self.step(t, state)
            return StopIteration if self.finished else orders
        return call


# ------------------------------------------------------------------ ship tables in memory
class Table:
    """A table of a ship file (read-only arrays): the axis (first column) and the value columns.

    Attributes: `name`, `file` (the ship file it is in), `axis` (name, unit), `axis_values`
    (1-D array), `columns` (value column names), `units` (their units), `values` (2-D array,
    rows x value columns), `count` (how many tables of this name the ship has: with_factor
    scales them all).
    """

    def __init__(self, name: str, raw: dict):
        cols = raw["columns"]
        v = np.array(raw["values"], dtype=float).reshape(len(raw["values"]), len(cols))
        v.setflags(write=False)
        self.name = name
        self.file = raw["file"]
        self.count = raw["count"]
        self.axis = tuple(cols[0])
        self.axis_values = v[:, 0]
        self.columns = [c[0] for c in cols[1:]]
        self.units = [c[1] for c in cols[1:]]
        self.values = v[:, 1:]
        self._all = v

    def __repr__(self) -> str:
        return (f"Table({self.name!r} in {self.file}: {self.axis[0]} ({self.axis[1]}) x "
                f"{len(self.columns)} columns, {len(self.axis_values)} rows)")

    def to_frame(self) -> pd.DataFrame:
        """The table as a DataFrame indexed by the axis (units in attrs['units'])."""
        df = pd.DataFrame(np.array(self.values), columns=self.columns,
                          index=pd.Index(np.array(self.axis_values), name=self.axis[0]))
        df.attrs["units"] = dict(zip(self.columns, self.units))
        df.attrs["units"][self.axis[0]] = self.axis[1]
        return df


class Tables(Mapping):
    """The tables of a ship by name (``ship.tables["N_gamma"]``); read-only: change a table with
    `Ship.with_factor` / `Ship.with_table`, which return a new ship."""

    def __init__(self, ship: _native.Ship):
        self._ship = ship
        self._names = _native.ship_table_names(ship)

    def __getitem__(self, name: str) -> Table:
        if name not in self._names:
            raise _unknown_table(name, self._names, self._ship)
        return Table(name, _native.ship_table(self._ship, name))

    def __iter__(self):
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def __repr__(self) -> str:
        return f"Tables({', '.join(self._names)})"


class UnknownTableError(_native.InputError, KeyError):
    """A table name or coefficient key the ship does not have (an InputError and a KeyError)."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


def _unknown(what: str, name: str, names: Sequence[str], ship: _native.Ship) -> Exception:
    near = difflib.get_close_matches(str(name), list(names), 1)
    hint = f" (did you mean '{near[0]}'?)" if near else (
        f" (it has: {', '.join(names)})" if len(names) <= 30 else "")
    return UnknownTableError(f"ship '{ship.folder}' has no {what} '{name}'{hint}")


def _unknown_table(name: str, names: Sequence[str], ship: _native.Ship) -> Exception:
    return _unknown("table", name, names, ship)


def _tables(self: _native.Ship) -> Tables:
    return Tables(self)


@doc(columns=("sequence of str, optional",
              "The value columns to scale (e.g. ['T/h=0.5']). Default: all but the axis."))
def _with_factor(self: _native.Ship, name: str, factor: float,
                 columns: Optional[Sequence[str]] = None) -> _native.Ship:
    """A copy of the ship with every value of the table's value columns (all but the axis, or
    the columns given) multiplied by factor, in memory (nothing is written; the ship itself is
    unchanged). Every table of that name in the ship's files is scaled."""
    names = _native.ship_table_names(self)
    if name not in names:
        raise _unknown_table(name, names, self)
    if isinstance(factor, bool) or not isinstance(factor, numbers.Real) or not math.isfinite(
            factor):
        raise _native.InputError(f"factor must be a finite number, got {factor!r}")
    return _native.ship_with_table(self, name, [], float(factor), list(columns or []))


@doc
def _with_table(self: _native.Ship, name: str, values: Any) -> _native.Ship:
    """A copy of the ship with the table's values replaced (the same shape as
    ``ship.tables[name]``: rows x all columns, the axis column kept), in memory."""
    names = _native.ship_table_names(self)
    if name not in names:
        raise _unknown_table(name, names, self)
    v = np.asarray(values, dtype=float)
    if v.ndim != 2:
        raise _native.InputError(f"values of table '{name}' must be a 2-D array (rows x columns)")
    return _native.ship_with_table(self, name, v.tolist(), None, [])


class Coefficients(Mapping):
    """The coefficients of a ship's files by key (``ship.coefficients["particulars/kzz"]``):
    "section/.../name" below the file's root (a section with an id, type or name attribute as
    ``rudder[1]``), prefixed "hull.xml:" for a file other than ship.xml. Numbers as float,
    string fields as str; `units` maps each key to its unit. Read-only: change one with
    `Ship.with_coefficient`, which returns a new ship."""

    def __init__(self, ship: _native.Ship):
        self._ship = ship
        self._values: dict[str, Any] = {}
        self.units: dict[str, str] = {}
        for key, typ, unit, value in _native.ship_coefficients(ship):
            if key in self._values:
                continue
            try:
                self._values[key] = float(value) if typ in ("real", "integer") else value
            except ValueError:
                self._values[key] = value
            self.units[key] = unit

    def __getitem__(self, key: str) -> Any:
        if key not in self._values:
            raise _unknown("coefficient", key, list(self._values), self._ship)
        return self._values[key]

    def __iter__(self):
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def __repr__(self) -> str:
        return f"Coefficients({len(self)} of ship '{self._ship.folder}')"


def _coefficients(self: _native.Ship) -> Coefficients:
    return Coefficients(self)


@doc(key=("str", "The coefficient's key (`Ship.coefficients` lists them), e.g. "
                 "'particulars/kzz' or 'rudder[1]/area'."),
     value=("float", "The new value (in the coefficient's unit, `Ship.coefficients.units`)."))
def _with_coefficient(self: _native.Ship, key: str, value: float) -> _native.Ship:
    """A copy of the ship with one coefficient set (every occurrence of the key), in memory
    (nothing is written; the ship itself is unchanged)."""
    keys = [k for k, *_ in _native.ship_coefficients(self)]
    if key not in keys:
        raise _unknown("coefficient", key, keys, self)
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _native.InputError(f"coefficient '{key}': the value must be a number, got "
                                 f"{value!r}")
    return _native.ship_with_coefficient(self, key, float(value))


_native.Ship.tables = property(_tables, doc="The ship's tables by name (`Tables`).")
_native.Ship.coefficients = property(_coefficients,
                                     doc="The ship's coefficients by key (`Coefficients`).")
_native.Ship.with_coefficient = _with_coefficient
_native.Ship.with_factor = _with_factor
_native.Ship.with_table = _with_table
