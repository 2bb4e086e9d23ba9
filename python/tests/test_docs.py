"""Every public function of the package has a numpydoc docstring whose Parameters section
documents each of its parameters (help(ftsim.zigzag) lists them all)."""
import inspect
import re

import ftsim

PUBLIC = [getattr(ftsim, n) for n in ftsim.__all__ if inspect.isfunction(getattr(ftsim, n))]
METHODS = [ftsim.Result.frame, ftsim.Result.to_xarray,
           ftsim.Simulation.__init__, ftsim.Simulation.step, ftsim.Simulation.run,
           ftsim.Simulation.set_state, ftsim.Controller.__init__, ftsim.Controller.step,
           ftsim.Controller.for_simulation, ftsim.Controller.set_track,
           ftsim.Controller.set_desired_speed, ftsim.Ship.with_factor, ftsim.Ship.with_table,
           ftsim.Ship.with_coefficient, ftsim.Environment.__init__, ftsim.Environment.sample]


def documented(f):
    text = inspect.getdoc(f) or ""
    m = re.search(r"^Parameters\n-{10}\n(.*?)(?:\n\n[A-Z][a-z]+\n-+\n|\Z)", text, re.S | re.M)
    assert m, f"{f.__qualname__}: no numpydoc Parameters section"
    return set(re.findall(r"^(\w+) : ", m.group(1), re.M)), text.splitlines()[0]


def test_every_parameter_of_every_public_function_is_documented():
    assert len(PUBLIC) >= 12
    for f in PUBLIC + METHODS:
        names, summary = documented(f)
        params = {p for p in inspect.signature(f).parameters if p not in ("self", "cls")}
        assert params <= names, f"{f.__qualname__}: undocumented {sorted(params - names)}"
        assert summary.strip(), f.__qualname__
