"""The FMI 2.0 co-simulation units of `ftsim fmu` (docs/embedding.md, "FMUs"), checked with FMPy
(an independent FMI implementation, PyPI): both pass FMPy's validation with no message, each runs
alone under fmpy.simulate_fmu, and ship.fmu + controller.fmu connected by variable name in a small
master (FMPy's low-level API, Gauss-Seidel: the controller decides from the ship's outputs at t,
then the ship sails [t, t + h] under those orders) at the scenario's control step sail the folding
line and the Panama transit with the max track error (MTE) of `ftsim run` within 1 %. Bad calls
(an unknown value reference, a NaN input, a step backwards in time, a wrong GUID) give fmi2Error
and a logged message, never a crash. Run by ctest (Fmu.FmpyCoSimulation)."""
import csv
import json
import math
import os
import re
import subprocess
from ctypes import byref
from pathlib import Path

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, defaultCallbacks, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy
from fmpy.validation import validate_fmu

FOLDING = "config/scenarios/appendix_folding_line.xml"
PANAMA = "config/scenarios/panama_canal.xml"


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """ship.fmu and controller.fmu of each scenario (the controller through --scenario), and one
    controller made from --autopilot / --ship: the five `ftsim fmu` run side by side."""
    d = tmp_path_factory.mktemp("fmu")
    out, jobs = {}, []
    for key, sc in (("folding", FOLDING), ("panama", PANAMA)):
        for kind in ("ship", "controller"):
            out[key, kind] = d / f"{key}_{kind}.fmu"
            jobs.append(["fmu", kind, "--scenario", sc, "--out", out[key, kind]])
    out["pmtc"] = d / "pmtc.fmu"
    jobs.append(["fmu", "controller", "--autopilot", "config/autopilots/l7_volg_baan_folding.xml",
                 "--ship", "config/ships/kvlcc2_mmg_l7", "--out", out["pmtc"]])
    exe = os.environ.get("FTSIM_CLI", "build/ftsim")
    procs = [subprocess.Popen([exe, *map(str, j)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for j in jobs]
    for j, p in zip(jobs, procs):
        _, err = p.communicate()
        assert p.returncode == 0, f"ftsim {' '.join(map(str, j))}: {err}"
    return out


_EXTRACTED = {}


def extracted(path):
    """The FMU unzipped once per session (FMPy takes the folder as well as the zip)."""
    if path not in _EXTRACTED:
        _EXTRACTED[path] = extract(str(path), unzipdir=str(path) + ".d")
    return _EXTRACTED[path]


class Unit:
    """One FMU instance through FMPy's low-level API, with a logger that keeps the messages."""

    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.dir = extracted(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.messages = []

        def log(_env, _name, status, _category, message):
            self.messages.append((status, message.decode()))

        self._log = fmi2CallbackLoggerTYPE(log)  # kept: ctypes must not free the callback
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._log
        self.callbacks.allocateMemory = defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = defaultCallbacks.freeMemory
        addLoggerProxy(byref(self.callbacks))  # formats the message as printf would
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(callbacks=self.callbacks)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.step = float(self.md.defaultExperiment.stepSize)

    def names(self, causality, type_):
        return [n for n, v in self.vars.items() if v.causality == causality and v.type == type_]

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


class Connection:
    """The values of `src`'s outputs copied to the `dst` inputs of the same name."""

    def __init__(self, src, dst):
        self.real = [n for n in dst.names("input", "Real") if n in src.vars]
        self.int = [n for n in dst.names("input", "Integer") if n in src.vars]
        self.src, self.dst = src, dst
        self.sr, self.dr = src.vr(self.real), dst.vr(self.real)
        self.si, self.di = src.vr(self.int), dst.vr(self.int)

    def transfer(self):
        self.dst.fmu.setReal(self.dr, self.src.fmu.getReal(self.sr))
        if self.int:
            self.dst.fmu.setInteger(self.di, self.src.fmu.getInteger(self.si))


def cosimulate(ship_fmu, controller_fmu, stop):
    """The master loop; returns {step index: cross-track error} and how the run ended."""
    ship, ctl = Unit(ship_fmu, "ship"), Unit(controller_fmu, "controller")
    s2c, c2s = Connection(ship, ctl), Connection(ctl, ship)
    # Every input on both sides is connected by its name.
    assert set(s2c.real + s2c.int) == set(ctl.names("input", "Real") + ctl.names("input", "Integer"))
    assert set(c2s.real + c2s.int) == set(ship.names("input", "Real"))
    assert ship.step == pytest.approx(ctl.step, rel=1e-12)
    h = ship.step
    xte_vr = ctl.vr(["cross_track_error_m"])
    fin_vr = ctl.vr(["finished"])
    xte, end, k = {}, "time limit", 0
    while k * h < stop - 1e-9:
        t = k * h
        s2c.transfer()
        ctl.fmu.doStep(t, h)
        if ctl.fmu.getInteger(fin_vr)[0]:
            end = "controller"
            break
        xte[k] = ctl.fmu.getReal(xte_vr)[0]
        c2s.transfer()
        try:
            ship.fmu.doStep(t, h)
        except FMICallException as e:
            assert e.status == 2, ship.messages  # fmi2Discard: the run stopped (grounding, ...)
            end = "ship: " + ship.messages[-1][1]
            break
        k += 1
    ship.close()
    ctl.close()
    return xte, h, end


def reference(cli, folder, scenario, duration=None):
    args = ["run", scenario, "--out", folder, "--json"]
    if duration:
        args += ["--duration", duration]
    summary = json.loads(cli(*args).stdout)
    with open(folder / "trajectory.csv") as f:
        times = [float(r["time [s]"]) for r in csv.DictReader(f)]
    return summary, times


def recorded_every_step(scenario, tmp_path, h):
    """A copy of the scenario file whose rows are recorded at every step h (its output_period;
    the copy's relative paths made absolute), for the MTE at every step."""
    folder = Path(scenario).resolve().parent
    text = Path(scenario).read_text()

    def absolute(m):
        p = folder / m.group(2)
        return f'{m.group(1)}="{p}"' if m.group(2).startswith(".") and p.exists() else m.group(0)

    text = re.sub(r'\b(value|file)="([^"]+)"', absolute, text)
    text = re.sub(r'(<coeff name="output_period"[^>]*/>)', "", text)
    field = f'<coeff name="output_period" unit="s" type="real" value="{h!r}"/>'
    text = re.sub(r"(<scenario[^>]*>)", lambda m: m.group(1) + "\n  " + field, text, count=1)
    out = tmp_path / ("every_step_" + Path(scenario).name)
    out.write_text(text)
    return str(out)


def check_mte(cli, tmp_path, fmus, key, scenario, duration=None):
    summary, times = reference(cli, tmp_path / "run", scenario, duration)
    stop = duration or 1e9
    xte, h, end = cosimulate(fmus[key, "ship"], fmus[key, "controller"], stop)
    every, _ = reference(cli, tmp_path / "run_every_step",
                         recorded_every_step(scenario, tmp_path, h), duration)
    # The MTE over the rows `ftsim run` records (its MTE_m), and over every step against the same
    # run recording every step.
    on_rows = [abs(xte[round(t / h)]) for t in times if round(t / h) in xte]
    mte_rows, mte_all = max(on_rows), max(abs(x) for x in xte.values())
    print(f"{scenario}: ftsim run MTE {summary['MTE_m']:.6f} m on its rows, "
          f"{every['MTE_m']:.6f} m recording every step ({summary['end_reason']} at "
          f"{summary['sailed_time_s']} s); FMU co-simulation MTE {mte_rows:.6f} m on those rows, "
          f"{mte_all:.6f} m at every step of {h:.5f} s ({len(xte)} steps, end: {end})")
    assert len(on_rows) >= 0.99 * len(times) - 1
    assert mte_rows == pytest.approx(summary["MTE_m"], rel=0.01)
    assert mte_all == pytest.approx(every["MTE_m"], rel=0.01)
    if summary["end_reason"] == "end of track":
        assert end == "controller"
        assert len(xte) * h == pytest.approx(summary["sailed_time_s"], abs=2 * h)


def test_both_units_pass_fmpy_validation(fmus):
    for key, path in fmus.items():
        assert validate_fmu(str(path)) == [], key


def test_model_descriptions_connect_by_name_with_units(fmus):
    ship = read_model_description(str(fmus["panama", "ship"]))
    ctl = read_model_description(str(fmus["panama", "controller"]))
    sv = {v.name: v for v in ship.modelVariables}
    cv = {v.name: v for v in ctl.modelVariables}
    for v in ctl.modelVariables:  # each controller input is a ship output of the same unit
        if v.causality == "input":
            assert sv[v.name].causality == "output" and sv[v.name].unit == v.unit, v.name
    for v in ship.modelVariables:
        if v.causality == "input":
            assert cv[v.name].causality == "output" and cv[v.name].unit == v.unit, v.name
    # the Q-Flex has two rudders and two propellers
    for n in ("rudder1_order_rad", "rudder2_order_rad", "rps1_order_1_s", "rps2_order_1_s"):
        assert sv[n].causality == "input" and cv[n].causality == "output"
    assert sv["x_m"].unit == "m" and sv["heading_rad"].unit == "rad" and sv["r_rad_s"].unit == "rad/s"
    assert {u.name for u in ship.unitDefinitions} >= {"m", "rad", "m/s", "rad/s", "1/s"}
    for n in ("cross_track_error_m", "heading_error_rad", "waypoint_index"):
        assert cv[n].causality == "output" and cv[n].description
    assert all(v.description for v in ship.modelVariables + ctl.modelVariables)


def test_ship_alone_under_simulate_fmu_holds_its_approach(fmus):
    # Rudder and propeller orders at their start values (the steady approach): a straight line
    # at the approach speed and heading.
    r = simulate_fmu(extracted(fmus["folding", "ship"]), stop_time=60.0)
    assert r["time"][-1] == pytest.approx(60.0)
    assert r["u_m_s"][-1] == pytest.approx(r["u_m_s"][0], rel=1e-3)
    assert abs(r["heading_rad"][-1] - r["heading_rad"][0]) < 1e-6
    assert r["x_m"][-1] - r["x_m"][0] == pytest.approx(60.0 * r["u_m_s"][0], rel=1e-3)


def test_controller_alone_under_simulate_fmu_orders_within_limits(fmus):
    for key in (("folding", "controller"), "pmtc"):
        r = simulate_fmu(extracted(fmus[key]), stop_time=20.0)
        assert r["time"][-1] == pytest.approx(20.0)
        rud = [n for n in r.dtype.names if n.startswith("rudder") and n.endswith("_order_rad")]
        for n in rud:
            assert all(abs(x) <= math.radians(45) for x in r[n]), (key, n)
        assert all(math.isfinite(x) for x in r["cross_track_error_m"][1:]), key


def test_cosimulation_folding_line_matches_ftsim_run(cli, tmp_path, fmus):
    check_mte(cli, tmp_path, fmus, "folding", FOLDING)


def test_cosimulation_panama_transit_matches_ftsim_run(cli, tmp_path, fmus):
    # The whole transit, to the end of the track (6431 s, 77172 steps of 1/12 s).
    check_mte(cli, tmp_path, fmus, "panama", PANAMA)


def test_bad_calls_give_fmi2error_and_a_message(fmus):
    ship = Unit(fmus["folding", "ship"], "ship")
    with pytest.raises(FMICallException) as e:
        ship.fmu.getReal([99999])
    assert e.value.status == 3 and "value reference 99999" in ship.messages[-1][1]
    with pytest.raises(FMICallException) as e:
        ship.fmu.setReal(ship.vr(["rudder1_order_rad"]), [float("nan")])  # Q-Flex: 2 rudders
    assert e.value.status == 3 and "not a finite number" in ship.messages[-1][1]
    with pytest.raises(FMICallException):
        ship.fmu.setReal(ship.vr(["x_m"]), [1.0])  # an output
    assert "is an output" in ship.messages[-1][1]
    h = ship.step
    ship.fmu.doStep(0.0, h)
    ship.fmu.doStep(h, h)
    with pytest.raises(FMICallException) as e:
        ship.fmu.doStep(0.0, h)
    assert e.value.status == 3 and "backwards in time" in ship.messages[-1][1]
    with pytest.raises(FMICallException):
        ship.fmu.doStep(2 * h, 0.3 * h)  # not a whole number of ticks
    assert "not a whole multiple of the step" in ship.messages[-1][1]
    with pytest.raises(FMICallException):
        ship.fmu.doStep(2 * h, -h)
    assert "> 0" in ship.messages[-1][1]
    ship.fmu.doStep(2 * h, h)  # still usable after refused calls
    ship.close()

    ctl = Unit(fmus["folding", "controller"], "controller")
    with pytest.raises(FMICallException) as e:
        ctl.fmu.setReal(ctl.vr(["heading_rad"]), [float("nan")])
    assert e.value.status == 3 and "heading_rad" in ctl.messages[-1][1]
    with pytest.raises(FMICallException):
        ctl.fmu.setInteger(ctl.vr(["rudder1_limit"]), [7])
    assert "-1, 0 or 1" in ctl.messages[-1][1]
    with pytest.raises(FMICallException):
        ctl.fmu.getInteger(ctl.vr(["cross_track_error_m"]))  # a Real
    assert "not an Integer" in ctl.messages[-1][1]
    ctl.fmu.doStep(0.0, ctl.step)
    with pytest.raises(FMICallException):
        ctl.fmu.doStep(-ctl.step, ctl.step)
    assert "backwards in time" in ctl.messages[-1][1]
    ctl.close()

    md = read_model_description(str(fmus["folding", "ship"]))
    messages = []
    cb = fmi2CallbackFunctions()
    keep = fmi2CallbackLoggerTYPE(lambda _e, _n, _s, _c, m: messages.append(m.decode()))
    cb.logger = keep
    cb.allocateMemory = defaultCallbacks.allocateMemory
    cb.freeMemory = defaultCallbacks.freeMemory
    addLoggerProxy(byref(cb))
    wrong = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}",
                      unzipDirectory=extracted(fmus["folding", "ship"]),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="wrong")
    with pytest.raises(Exception, match="instantiate"):
        wrong.instantiate(callbacks=cb)
    assert any("GUID" in m for m in messages), messages


def test_the_zip_is_self_contained(fmus, tmp_path):
    # The FMU's binary and every library it loads resolve inside binaries/linux64 of the extracted
    # zip (RUNPATH $ORIGIN), except the base system's glibc, libstdc++ and libgcc_s: ldd with
    # the system's library path, the resolution dlopen does.
    import re
    import zipfile
    zipfile.ZipFile(fmus["panama", "controller"]).extractall(tmp_path)
    binaries = tmp_path / "binaries" / "linux64"
    out = subprocess.run(["ldd", str(binaries / "ftsim_controller.so")], capture_output=True,
                         text=True, check=True).stdout
    base = re.compile(r"^(linux-vdso|ld-linux|libc\.so|libm\.so|libdl\.so|librt\.so|"
                      r"libpthread\.so|libresolv\.so|libutil\.so|libstdc\+\+\.so|libgcc_s\.so)")
    resolved = [l.split() for l in out.splitlines() if "=>" in l]
    assert len(resolved) > 20 and "not found" not in out
    outside = [r[0] for r in resolved if not base.match(r[0]) and not r[2].startswith(str(binaries))]
    assert outside == [], outside
    assert any(r[0] == "libftsim.so.0" and r[2].startswith(str(binaries)) for r in resolved)
