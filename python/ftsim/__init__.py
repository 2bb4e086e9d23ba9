"""ftsim: the fast-time ship manoeuvring simulator's C++ engine, in-process.

    import ftsim
    ship = ftsim.Ship.load("config/ships/qflex_lng")
    r = ftsim.zigzag(ship, speed_kn=8, rudder=20, heading=5, ukc=20)
    r.trajectory          # pandas DataFrame: the columns of trajectory.csv (units in .attrs)
    r.summary             # dict equal to summary.json
    r.events              # DataFrame of events.csv
    ftsim.run("config/scenarios/panama_canal.xml")
    ftsim.batch([{"kind": "zigzag", "ship": "config/ships/kvlcc2", "speed_kn": 12,
                  "rudder": 20, "heading": 20}], client=None)   # or a dask.distributed Client

Bad inputs raise ftsim.InputError with the CLI's message (file:line: field: what is wrong).
See docs/python.md.
"""
from ._native import InputError, OutputError, SimulationError, Ship, Scenario
from ._results import Result, RunWarning
from ._api import accel, run, scenario_xml, step, stop, turn, zigzag
from ._batch import batch
from ._design import evaluate, identify, plan, tune

__all__ = [
    "InputError", "OutputError", "SimulationError", "RunWarning", "Ship", "Scenario", "Result",
    "zigzag", "turn", "step", "accel", "stop", "run", "scenario_xml", "batch",
    "identify", "tune", "evaluate", "plan",
]
__version__ = "0.1.0"
