"""Single runs: the standard manoeuvres (as `ftsim zigzag | turn | step | accel | stop`) and
scenario files or dicts (as `ftsim run`). Every function builds the same typed scenario the CLI
builds (scenario/manoeuvre_scenario.hpp) and runs it in-process with the GIL released."""
from __future__ import annotations

import numbers
import os
from typing import Any, Mapping, Optional, Union
from xml.sax.saxutils import escape, quoteattr

from . import _native
from ._docs import doc
from ._errors import in_python_terms
from ._results import Interrupted, Result

Ship = _native.Ship
PathLike = Union[str, "os.PathLike[str]"]
ShipLike = Union[_native.Ship, PathLike]


def _ship(ship: ShipLike) -> _native.Ship:
    if isinstance(ship, _native.Ship):
        return ship
    return _native.Ship.load(os.fspath(ship))


def _request(kind: str, ship_folder: str, speed_kn: float, **kw: Any) -> _native.ManoeuvreRequest:
    r = _native.ManoeuvreRequest()
    r.kind = kind
    r.ship = ship_folder
    r.speed_kn = float(speed_kn)
    for k, v in kw.items():
        if v is None:
            continue
        if k == "initial_heading":
            k = "initial_heading_deg"
        if not hasattr(r, k):
            raise TypeError(f"{kind}() got an unexpected keyword argument '{k}'")
        setattr(r, k, v if isinstance(v, str) else (int(v) if k == "executes" else float(v)))
    return r


def _manoeuvre(kind: str, ship: ShipLike, speed_kn: float, out: Optional[PathLike],
               kw: dict[str, Any]) -> Result:
    folder = ship.folder if isinstance(ship, _native.Ship) else os.fspath(ship)
    req = _request(kind, folder, speed_kn, **kw)
    out_s = os.fspath(out) if out is not None else None
    # The generated autopilot file is kept beside the results, as the CLI does. The request is
    # checked (the ship folder too) before the ship is loaded: the CLI's order and messages.
    sc = _native.manoeuvre_scenario(req, os.path.join(out_s, "autopilot.xml") if out_s else "")
    sh = _ship(ship)
    extra = [("autopilot.xml", sc.autopilot_xml())] if out_s else []
    return _run(sc, sh, out_s, extra)


def _run(sc: _native.Scenario, ship: Optional[_native.Ship], out: Optional[str],
         extra: list) -> Result:
    """Run with Ctrl-C honoured within a tick (ftsim.Interrupted carries the run so far)."""
    raw = _native.run_interruptible(sc, ship, out, extra)
    r = Result(raw)
    if raw["interrupted"]:
        raise Interrupted(f"interrupted at t = {r.summary.get('sailed_time_s')} s (the run so "
                          "far: .result)", r)
    return r


@in_python_terms
@doc
def zigzag(ship: ShipLike, speed_kn: float, rudder: float, heading: float, *,
           first: str = "starboard", executes: int = 5, ukc: Optional[float] = None,
           depth: Optional[float] = None, rps: Optional[float] = None,
           rpm: Optional[float] = None, initial_heading: float = 0.0, integrator: str = "rk4",
           dt: Optional[float] = None, output_period: Optional[float] = None,
           duration: Optional[float] = None, out: Optional[PathLike] = None) -> Result:
    """Zigzag rudder/heading (deg) from a steady approach at speed_kn (`ftsim zigzag`).

    ukc: under-keel clearance in % of the draft (h = T (1 + ukc/100)) or depth in m; default deep
    water. rps / rpm: approach propeller rate (default self-propulsion). out: also write the
    folder the CLI writes (trajectory.csv, summary.json, events.csv, autopilot.xml)."""
    return _manoeuvre("zigzag", ship, speed_kn, out, dict(
        rudder=rudder, heading=heading, side=first, executes=executes, ukc=ukc, depth=depth,
        rps=rps, rpm=rpm, initial_heading=initial_heading, integrator=integrator, dt=dt,
        output_period=output_period, duration=duration))


@in_python_terms
@doc
def turn(ship: ShipLike, speed_kn: float, rudder: float = 35.0, *, side: str = "starboard",
         end_heading: float = 540.0, ukc: Optional[float] = None, depth: Optional[float] = None,
         rps: Optional[float] = None, rpm: Optional[float] = None, initial_heading: float = 0.0,
         integrator: str = "rk4", dt: Optional[float] = None,
         output_period: Optional[float] = None, duration: Optional[float] = None,
         out: Optional[PathLike] = None) -> Result:
    """Turning circle with rudder (deg) to `side` until end_heading (deg) of change (`ftsim turn`)."""
    return _manoeuvre("turn", ship, speed_kn, out, dict(
        rudder=rudder, side=side, end_heading=end_heading, ukc=ukc, depth=depth, rps=rps,
        rpm=rpm, initial_heading=initial_heading, integrator=integrator, dt=dt,
        output_period=output_period, duration=duration))


@in_python_terms
@doc
def step(ship: ShipLike, speed_kn: float, rudder: float = 10.0, *, side: str = "starboard",
         ukc: Optional[float] = None, depth: Optional[float] = None, rps: Optional[float] = None,
         rpm: Optional[float] = None, initial_heading: float = 0.0, integrator: str = "rk4",
         dt: Optional[float] = None, output_period: Optional[float] = None,
         duration: Optional[float] = None, out: Optional[PathLike] = None) -> Result:
    """Rudder step (thesis 5.2.2.1): rudder (deg) held; default duration 600 s (`ftsim step`)."""
    return _manoeuvre("step", ship, speed_kn, out, dict(
        rudder=rudder, side=side, ukc=ukc, depth=depth, rps=rps, rpm=rpm,
        initial_heading=initial_heading, integrator=integrator, dt=dt,
        output_period=output_period, duration=duration))


@in_python_terms
@doc
def accel(ship: ShipLike, speed_kn: float, *, rps: Optional[float] = None,
          rpm: Optional[float] = None, ukc: Optional[float] = None,
          depth: Optional[float] = None, initial_heading: float = 0.0, integrator: str = "rk4",
          dt: Optional[float] = None, output_period: Optional[float] = None,
          duration: Optional[float] = None, out: Optional[PathLike] = None) -> Result:
    """Acceleration: propellers to rps (or rpm, required) until the speed is steady (`ftsim accel`)."""
    return _manoeuvre("accel", ship, speed_kn, out, dict(
        rps=rps, rpm=rpm, ukc=ukc, depth=depth, initial_heading=initial_heading,
        integrator=integrator, dt=dt, output_period=output_period, duration=duration))


@in_python_terms
@doc
def stop(ship: ShipLike, speed_kn: float, *, rps: Optional[float] = None,
         rpm: Optional[float] = None, end_speed: float = 0.1, ukc: Optional[float] = None,
         depth: Optional[float] = None, initial_heading: float = 0.0, integrator: str = "rk4",
         dt: Optional[float] = None, output_period: Optional[float] = None,
         duration: Optional[float] = None, out: Optional[PathLike] = None) -> Result:
    """Stopping: propellers to rps (default 0, < 0 astern) until u < end_speed m/s (`ftsim stop`)."""
    return _manoeuvre("stop", ship, speed_kn, out, dict(
        rps=rps, rpm=rpm, end_speed=end_speed, ukc=ukc, depth=depth,
        initial_heading=initial_heading, integrator=integrator, dt=dt,
        output_period=output_period, duration=duration))


# ------------------------------------------------------------------ scenarios from dicts
def _coeff(name: str, value: Any) -> str:
    unit = None
    if isinstance(value, tuple):
        value, unit = value
    if isinstance(value, bool):
        typ, text = "integer", "1" if value else "0"
    elif isinstance(value, numbers.Integral):
        typ, text = "integer", str(int(value))
    elif isinstance(value, numbers.Real):
        typ, text = "real", repr(float(value))
    else:
        typ, text = "string", str(value)
    u = f" unit={quoteattr(unit)}" if unit else ""
    return f"<coeff name={quoteattr(name)}{u} type=\"{typ}\" value={quoteattr(text)}/>"


def _section(tag: str, d: Mapping[str, Any]) -> str:
    attrs = "".join(f" {k[1:]}={quoteattr(str(v))}" for k, v in d.items() if k.startswith("@"))
    body = []
    for k, v in d.items():
        if k.startswith("@"):
            continue
        if isinstance(v, Mapping):
            body.append(_section(k, v))
        elif isinstance(v, list) and all(isinstance(e, Mapping) for e in v):
            body.extend(_section(k, e) for e in v)
        else:
            body.append(_coeff(k, v))
    return f"<{escape(tag)}{attrs}>\n" + "\n".join(body) + f"\n</{escape(tag)}>"


@doc
def scenario_xml(d: Mapping[str, Any]) -> str:
    """The scenario file (XML dialect of docs/scenario.md) of a dict: a key is a field, a value
    (value, unit) a field with its unit (e.g. "speed": (12, "kn")), a dict a section (e.g.
    "environment", an inline "autopilot"), a list of dicts repeated sections, and "@name" keys
    the attributes of their section (e.g. {"bathymetry": {"@type": "canal", "@file": ...}})."""
    return _section("scenario", d)


def _scenario(scenario: Union[PathLike, Mapping[str, Any]],
              base_dir: Optional[PathLike]) -> _native.Scenario:
    if isinstance(scenario, Mapping):
        return _native.parse_scenario(scenario_xml(scenario), "<dict>",
                                      os.fspath(base_dir) if base_dir is not None else ".")
    return _native.load_scenario(os.fspath(scenario))


@in_python_terms
@doc(returns_="Result or pandas.DataFrame\n    The run (see `Result`); with a controller the "
     "states at the control steps (as `Simulation.run`).")
def run(scenario: Union[PathLike, Mapping[str, Any]], *, duration: Optional[float] = None,
        ship: Optional[ShipLike] = None, out: Optional[PathLike] = None,
        base_dir: Optional[PathLike] = None, controller: Optional[Any] = None) -> Result:
    """Run a scenario file (as `ftsim run FILE`) or a dict (see scenario_xml; relative paths
    resolve against base_dir, default the working directory). duration overrides the time limit
    (`--duration`); ship: an already loaded Ship for the scenario's ship folder (saves loading it
    again); out: also write the folder `ftsim run --out` writes. With a controller the scenario's
    ship and water are steered by it instead of the scenario's autopilot
    (`Simulation(scenario).run(controller=...)`)."""
    sc = _scenario(scenario, base_dir)
    if duration is not None:
        sc = sc.with_duration(float(duration))
    sh = _ship(ship) if ship is not None else None
    if sh is not None and not os.path.samefile(sh.folder, sc.ship):
        raise _native.InputError(f"ship: the scenario's ship is '{sc.ship}', not '{sh.folder}'")
    if controller is not None:
        if out is not None:
            raise _native.InputError("out: a run with a controller writes no folder (the "
                                     "DataFrame it returns is the record)")
        from ._steer import Simulation
        return Simulation(sc, ship=sh).run(controller=controller)
    return _run(sc, sh, os.fspath(out) if out is not None else None, [])


# ------------------------------------------------------------------ Ship pickles by content
def _ship_files(ship: _native.Ship) -> tuple[str, str, dict[str, bytes]]:
    folder = os.path.abspath(ship.folder)
    root, entry = (folder, "") if os.path.isdir(folder) else os.path.split(folder)
    files = {}
    for dirpath, _, names in os.walk(root):
        for n in sorted(names):
            path = os.path.join(dirpath, n)
            with open(path, "rb") as f:
                files[os.path.relpath(path, root)] = f.read()
    # A ship edited in memory (Ship.with_factor / with_table): its edited files instead.
    for name, text in _native.ship_edited_files(ship):
        files[name] = text.encode()
    return os.path.basename(root), entry, files


def _ship_from_files(name: str, entry: str, files: dict[str, bytes]) -> _native.Ship:
    """The ship of a pickle: its files written once per content into the temporary folder
    (ftsim-ships-<uid>/<sha256>/<name>), then loaded from there."""
    import hashlib
    import tempfile
    h = hashlib.sha256()
    for rel in sorted(files):
        h.update(rel.encode() + b"\0" + hashlib.sha256(files[rel]).digest())
    base = os.path.join(tempfile.gettempdir(), f"ftsim-ships-{os.getuid()}", h.hexdigest()[:20])
    root = os.path.join(base, name)
    if not os.path.isdir(root):
        os.makedirs(os.path.dirname(base), exist_ok=True)
        tmp = tempfile.mkdtemp(dir=os.path.dirname(base))
        for rel, data in files.items():
            path = os.path.join(tmp, name, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
        try:
            os.rename(tmp, base)
        except OSError:  # another process wrote the same ship first
            import shutil
            shutil.rmtree(tmp, ignore_errors=True)
    return _native.Ship.load(os.path.join(root, entry) if entry else root)


def _reduce_ship(ship: _native.Ship):
    return _ship_from_files, _ship_files(ship)


import copyreg  # noqa: E402

copyreg.pickle(_native.Ship, _reduce_ship)
