"""numpydoc docstrings of the public functions: each function's own text (its summary and notes)
and a Parameters section built from the descriptions below, one per keyword, shared by the
functions that take it (python/tests/test_docs.py: every parameter of every public function is
documented)."""
from __future__ import annotations

import inspect
from typing import Any, Callable, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

PARAMS: dict[str, tuple[str, str]] = {
    # name: (type, description)
    "ship": ("Ship or path", "The ship: a loaded `Ship` or its folder (config/ships/<name>)."),
    "speed_kn": ("float", "Approach speed through the water (kn), >= 0."),
    "rudder": ("float", "Rudder angle (deg)."),
    "heading": ("float", "Heading change that reverses the rudder (deg)."),
    "first": ("{'starboard', 'port'}", "Side of the first rudder order."),
    "side": ("{'starboard', 'port'}", "Side of the rudder order."),
    "executes": ("int", "Number of rudder reversals of the zigzag."),
    "end_heading": ("float", "Heading change that ends the turn (deg)."),
    "end_speed": ("float", "Speed that ends the stop (m/s)."),
    "ukc": ("float, optional",
            "Under-keel clearance in % of the draft: depth h = T (1 + ukc/100). Default: deep "
            "water (give ukc or depth, not both)."),
    "depth": ("float, optional", "Water depth (m), instead of ukc."),
    "rps": ("float, optional",
            "Propeller rate (1/s; < 0 astern). Default: the self-propulsion rate of the approach "
            "(stop: 0)."),
    "rpm": ("float, optional", "Propeller rate (rpm), instead of rps."),
    "initial_heading": ("float", "Heading at the start (deg, clockwise from north)."),
    "integrator": ("{'rk4', 'cvode'}", "Time integrator (fixed-step RK4, or SUNDIALS CVODE)."),
    "dt": ("float, optional", "Integration step (s). Default: the ship's conventional step."),
    "output_period": ("float, optional",
                      "Time between trajectory rows (s), a whole multiple of dt. Default ~1 s."),
    "duration": ("float, optional", "Time limit of the run (s), > 0."),
    "out": ("path, optional",
            "Also write the folder the CLI writes (trajectory.csv, summary.json, events.csv, and "
            "for the manoeuvres autopilot.xml). Default: nothing is written."),
    "scenario": ("path or dict",
                 "A scenario file (docs/scenario.md) or a dict in the form of `scenario_xml`."),
    "base_dir": ("path, optional",
                 "Folder that relative paths of a dict scenario resolve against (default: the "
                 "working directory)."),
    "d": ("dict", "The scenario: a key is a field, (value, unit) a field with its unit, a dict a "
                  "section, a list of dicts repeated sections, '@name' keys attributes."),
    "cases": ("sequence of dict",
              "The cases: {'kind': 'zigzag' | 'turn' | 'step' | 'accel' | 'stop', 'ship': ..., "
              "'speed_kn': ..., and the keywords of that function}, or {'kind': 'run', "
              "'scenario': FILE, optionally 'speed_kn', 'ukc', 'duration'}; 'id' names the row. "
              "A key that is not one of these is refused before anything runs."),
    "client": ("dask.distributed.Client, optional",
               "Run every case as a task on this Dask cluster. Default: threads here."),
    "jobs": ("int, optional", "Threads without a client (default: the CPU count)."),
    "progress": ("callable or bool, optional",
                 "progress(done, total) after cases finish (on the calling thread); True: a tqdm "
                 "bar when tqdm is installed. Default: none."),
    "trajectories": ("bool",
                     "Also return each case's trajectory: the table's attrs['trajectories'] "
                     "maps the row id to its DataFrame (threads only)."),
    "as_completed": ("bool",
                     "With a client: return the list of Dask futures at once (one per case, "
                     "each giving its row as a dict; for distributed.progress / as_completed) "
                     "instead of the table; `table` makes the table of their results."),
    "record": ("Result, DataFrame or path",
               "A zigzag or rudder-step record: a Result, its trajectory, or a trajectory CSV."),
    "model": ("{'nomoto1', 'nomoto2', 'nonlinear'}", "The steering model."),
    "method": ("str", "The method (identify: 'ls', 'nls', 'nlssvm-bas'; tune: 'imc', 'fossen'; "
                      "plan: 'fmm', 'fms', 'tfms', 'atfms')."),
    "time": ("str", "Name of the time column (s)."),
    "yaw_rate": ("str", "Name of the yaw-rate column (deg/s)."),
    "rudder_positive_port": ("bool", "The record's rudder angle is positive to port."),
    "t_from": ("float", "Start of the part of the record used (s)."),
    "t_to": ("float", "End of the part of the record used (s)."),
    "scale": ("float, optional",
              "The record (identify) or tuning (tune) is at model scale 1/scale; full-scale "
              "values are added."),
    "K": ("float", "Nomoto gain K (1/s), > 0."),
    "T": ("float", "Nomoto time constant T (s), > 0."),
    "beta": ("float, optional", "IMC closed-loop time constant beta_c (s), > 0 (method 'imc')."),
    "n": ("float, optional", "Propeller rate (rps): also the propeller-adaptive coefficients."),
    "zeta": ("float", "Relative damping (method 'fossen')."),
    "omega_n": ("float, optional", "Natural frequency (rad/s, method 'fossen')."),
    "omega_b": ("float, optional", "Bandwidth (rad/s, method 'fossen'; default 1/T)."),
    "runs": ("sequence of Result or path", "The runs: Results or `ftsim run` folders."),
    "names": ("sequence of str, optional", "Names of the runs (default run1, ... / folder names)."),
    "weights": ("sequence of float", "Weights of the indexes in the grey relational grade."),
    "map": ("path", "A grid-map image (PNG; dark = obstacle)."),
    "resolution": ("float", "Size of a pixel (m)."),
    "start": ("(float, float)", "Start (x north, y east; m)."),
    "goal": ("(float, float)", "Goal (x north, y east; m)."),
    "saturation": ("float", "Speed-field saturation of FMS / TFMS / ATFMS (0-1)."),
    "turning_angle": ("float", "Largest turning angle of ATFMS (deg)."),
    "range": ("float, optional", "Look-ahead range of ATFMS (m)."),
    "threshold": ("int", "Grey level below which a pixel is an obstacle (0-255)."),
    "tolerance": ("float", "Waypoint simplification tolerance (m; < 0: the default)."),
    "columns": ("sequence of str, optional", "The columns to keep (default all)."),
    "rows": ("sequence of dict", "Rows as the engine gives them (run_batch)."),
    "controller": ("callable, optional",
                   "controller(t, state) -> orders, called every control period (the state a "
                   "dict as `Simulation.state`; orders as for `Simulation.step`); or a "
                   "`Controller`. Default: none."),
}

RETURNS: dict[str, str] = {
    "Result": "Result\n    The run: trajectory, events, summary (see `Result`).",
    "DataFrame": "pandas.DataFrame\n    One row per case or run (units in attrs['units']).",
    "str": "str\n    The scenario file's text.",
    "dict": "dict\n    The results, in the CLI's JSON key names.",
}


def doc(f: Any = None, **overrides: tuple[str, str]) -> Any:
    """Append a numpydoc Parameters (and Returns) section to f's docstring. As ``@doc(name=(type,
    description), ...)``: those parameters described so for this function (e.g. a `rudder` that
    is a time series in rad, not an angle in deg)."""
    if f is None:
        return lambda g: doc(g, **overrides)
    returns = overrides.pop("returns_", None)  # a Returns section of this function's own
    text = inspect.cleandoc(f.__doc__ or "")
    lines = [text, "", "Parameters", "----------"]
    for name in inspect.signature(f).parameters:
        if name in overrides or name in PARAMS:
            typ, desc = overrides.get(name) or PARAMS[name]
            lines += [f"{name} : {typ}", f"    {desc}"]
    ret = inspect.signature(f).return_annotation
    ret = getattr(ret, "__name__", str(ret)).split(".")[-1].split("[")[0]
    if returns or ret in RETURNS:
        lines += ["", "Returns", "-------", returns or RETURNS[ret]]
    f.__doc__ = "\n".join(lines)
    return f
