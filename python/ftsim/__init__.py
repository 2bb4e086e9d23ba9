"""ftsim: the fast-time ship manoeuvring simulator's C++ engine, in-process.

    import ftsim
    ship = ftsim.Ship.load("config/ships/qflex_lng")
    r = ftsim.zigzag(ship, speed_kn=8, rudder=20, heading=5, ukc=20)
    r.trajectory          # pandas DataFrame: the columns of trajectory.csv (units in .attrs)
    r.summary             # dict equal to summary.json
    r.events              # DataFrame of events.csv
    ftsim.run("config/scenarios/panama_canal.xml")
    ftsim.Environment("../shared/data/waterways/western_scheldt/westerscheldt_net.nc").sample(
        3.6, 51.45, crs="EPSG:4326")  # bed depth, level, water depth, current, inside, dry
    ftsim.batch([{"kind": "zigzag", "ship": "config/ships/kvlcc2", "speed_kn": 12,
                  "rudder": 20, "heading": 20}], client=None)   # or a dask.distributed Client

Bad inputs raise ftsim.InputError with the CLI's message (file:line: field: what is wrong).
See docs/python.md.
"""
import os as _os

# PROJ's database bundled with the package (python/CMakeLists.txt): a wheel's PROJ finds it here on
# a machine without PROJ's data. An explicit PROJ_DATA (or the older PROJ_LIB) is left alone.
_proj = _os.path.join(_os.path.dirname(__file__), "proj")
if _os.path.isfile(_os.path.join(_proj, "proj.db")) and not (
        _os.environ.get("PROJ_DATA") or _os.environ.get("PROJ_LIB")):
    _os.environ["PROJ_DATA"] = _proj

from ._native import Error, InputError, OutputError, SimulationError, Ship, Scenario  # noqa: E402
from ._native import __version__  # noqa: E402  (CMakeLists.txt's project VERSION)
from ._results import Interrupted, Result, RunWarning
from ._api import accel, run, scenario_xml, step, stop, turn, zigzag
from ._batch import batch
from ._design import evaluate, identify, plan, tune
from ._environment import Environment
from ._steer import (STATE_UNITS, Coefficients, Controller, Simulation, Table, Tables,
                     UnknownTableError)

__all__ = [
    "Error", "InputError", "OutputError", "SimulationError", "Interrupted", "RunWarning", "Ship", "Scenario", "Result",
    "zigzag", "turn", "step", "accel", "stop", "run", "scenario_xml", "batch",
    "identify", "tune", "evaluate", "plan", "Environment",
    "Simulation", "Controller", "Table", "Tables", "Coefficients", "UnknownTableError",
    "STATE_UNITS",
]
