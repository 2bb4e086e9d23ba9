"""Steering from Python (docs/python.md, "Steering from Python"; issue 26 item 2, issue 22 item 3):
ftsim.Simulation stepped by the caller, ftsim.Controller (the autopilots through the C
interface's handles), Python controller callbacks, time series of orders, and a ship's tables
changed in memory."""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import ftsim

FOLDING = "config/scenarios/appendix_folding_line.xml"
KVLCC2 = "config/ships/kvlcc2"


def test_controller_driving_simulation_step_by_step_is_bit_identical_to_run():
    # The host loop of tests/capi/test_capi_equivalence.cpp, in Python: the ship model and the
    # scenario's autopilot stepped at the control rate give ftsim.run's trajectory (which is the
    # CLI's byte for byte, test_parity.py) bit for bit at every row on the host's time grid.
    ref = ftsim.run(FOLDING)
    tr = ref.trajectory
    sim = ftsim.Simulation(FOLDING)
    ctl = ftsim.Controller.for_simulation(sim)
    host = [sim.state]
    while True:
        orders = ctl.step(sim.time, sim.state)
        if ctl.finished:
            break
        host.append(sim.step(orders, sim.control_period))
    by_t = {s["t"]: s for s in host}
    matched = 0
    for row in tr.itertuples(index=False):
        s = by_t.get(row.time)
        if s is None:
            continue
        matched += 1
        assert s["x"] == row.x and s["y"] == row.y and s["z"] == row.z, row.time
        assert s["u"] == row.u and s["v"] == row.v and s["w"] == row.w, row.time
        psi = math.fmod(s["heading"], 2 * math.pi)
        psi = psi + 2 * math.pi if psi < 0 else psi
        assert psi * 180.0 / math.pi == row.heading, row.time
        assert s["r"] * 180.0 / math.pi == row.r, row.time
        assert s["rudder"][0] * 180.0 / math.pi == row.rudder1, row.time
    # Control period = tick here: every output row is on the host's grid.
    assert matched == len(tr) > 900
    assert host[-1]["t"] == ref.summary["sailed_time_s"]
    assert ref.summary["end_reason"] == "end of track"
    st = ctl.status
    assert st["finished"] and st["waypoint_index"] == 7
    assert any("end of track" in e for e in st["events"])
    # Simulation.run with the Controller is the same loop (its first 120 s here; the whole run
    # is ftsim.run(..., controller=) in the LOS test).
    sim2 = ftsim.Simulation(FOLDING)
    df = sim2.run(120.0, controller=ftsim.Controller.for_simulation(sim2))
    assert df.attrs["end_reason"] == "time limit" and len(df) == 1441
    assert np.array_equal(df["x"].to_numpy(), np.array([s["x"] for s in host[:1441]]))
    assert np.array_equal(df["heading"].to_numpy(), np.array([s["heading"] for s in host[:1441]]))
    assert df.attrs["units"]["heading"] == "rad" and df.attrs["units"]["rudder_order1"] == "rad"


def _waypoints(track):
    root = ET.parse(track).getroot()
    rows = root.find("table").findall("row")
    return np.array([[float(c) for c in r.text.split(";")[:2]] for r in rows])


def _cross_track(wp, x, y):
    """Distance (m, + starboard) to the nearest segment of the polyline."""
    best = math.inf
    for (x0, y0), (x1, y1) in zip(wp[:-1], wp[1:]):
        dx, dy = x1 - x0, y1 - y0
        ln = math.hypot(dx, dy)
        s = min(max(((x - x0) * dx + (y - y0) * dy) / ln, 0.0), ln)
        px, py = x0 + s * dx / ln, y0 + s * dy / ln
        d = math.hypot(x - px, y - py)
        if d < abs(best):
            best = math.copysign(d, (dx * (y - y0) - dy * (x - x0)))
    return best


def test_python_los_pd_callback_keeps_the_folding_line():
    # A line-of-sight guidance + PD heading controller written here, called by Simulation.run at
    # the scenario's control rate, sails the folding line (the Q-Flex LNG carrier at 8 kn, 14.4 m
    # of water; waypoints 0, 750, 1875 (+90 m), 2625, 3375 (back), 4125, 4350 m).
    sim = ftsim.Simulation(FOLDING)
    wp = _waypoints(sim.scenario.track)
    lpp = sim.ship.lpp if sim.ship is not None else ftsim.Ship.load(sim.scenario.ship).lpp
    state = {"k": 0}
    delta_max = math.radians(35)

    def los_pd(t, s):
        k = state["k"]
        x, y = s["x"], s["y"]
        while k < len(wp) - 2:
            (x0, y0), (x1, y1) = wp[k], wp[k + 1]
            ln = math.hypot(x1 - x0, y1 - y0)
            along = ((x - x0) * (x1 - x0) + (y - y0) * (y1 - y0)) / ln
            if along < ln - 1.0 * lpp:  # switch a ship length before the waypoint
                break
            k += 1
        state["k"] = k
        (x0, y0), (x1, y1) = wp[k], wp[k + 1]
        chi = math.atan2(y1 - y0, x1 - x0)
        e = -(x - x0) * math.sin(chi) + (y - y0) * math.cos(chi)
        psi_d = chi + math.atan2(-e, 2.0 * lpp)
        err = math.remainder(psi_d - s["heading"], 2 * math.pi)
        delta = 4.0 * err - 40.0 * s["r"]
        return {"rudder": max(-delta_max, min(delta_max, delta))}

    df = ftsim.run(FOLDING, duration=1060.0, controller=los_pd)  # = sim.run(1060, controller=)
    assert df.attrs["end_reason"] == "time limit"
    assert df.index[-1] == pytest.approx(1060.0) and df.index[1] == sim.control_period
    # It reached the end of the line, and kept to it: the largest distance to the polyline over
    # the run is under 15 m (0.05 Lpp; measured 9.7 m, on the 90 m offset legs), and under 8 m
    # from x = 3600 m on (measured 6.1 m).
    assert df["x"].iloc[-1] > 4125
    every_s = df.iloc[::12]  # the distance once a second (the control rate is 12 per second)
    xte = np.array([_cross_track(wp, x, y) for x, y in zip(every_s["x"], every_s["y"])])
    assert np.max(np.abs(xte)) < 15.0, np.max(np.abs(xte))
    final = every_s["x"].to_numpy() > 3600
    assert np.max(np.abs(xte[final])) < 8.0, np.max(np.abs(xte[final]))
    # The callback's orders are the ones the ship held (rudder_order), within the limits.
    assert np.max(np.abs(df["rudder_order1"])) <= delta_max
    assert (df["rudder_order1"] == df["rudder_order2"]).all()


def test_rudder_time_series_replays_a_zigzag():
    # The 20/20 zigzag of KVLCC2 at 12 kn, recorded at every tick; its recorded rudder order
    # (rudder_order, deg) fed back as a time series (rad) from the same steady approach
    # reproduces its trajectory. A row's order is the one held since the row before (the row at
    # t = 0 shows the approach's 0, the ship already turns the rudder to 20 deg): the series
    # gives at t_k the order of row k + 1.
    sim = ftsim.Simulation(KVLCC2, speed_kn=12)
    ref = ftsim.zigzag(KVLCC2, 12, 20, 20, executes=3, dt=sim.tick, output_period=sim.tick)
    tr = ref.trajectory
    assert sim.state["u"] == tr["u"].iloc[0]
    assert sim.state["rps"][0] * 60 == pytest.approx(tr["n1"].iloc[0], rel=1e-12)
    t = tr["time"].to_numpy()
    order = np.radians(tr["rudder_order"].to_numpy())
    df = sim.run(t[-1] - t[0], rudder=(t[:-1], order[1:]), step=sim.tick)
    assert len(df) == len(tr)
    heading = np.degrees(np.unwrap(df["heading"].to_numpy()))
    ref_heading = np.degrees(np.unwrap(np.radians(tr["heading"].to_numpy())))
    assert np.max(np.abs(heading - heading[0])) > 20  # it did zigzag
    # Measured: identical to the last bit but for the degree/radian round trips of the record.
    assert np.max(np.abs(heading - ref_heading)) < 1e-9, np.max(np.abs(heading - ref_heading))
    for c in ("x", "y", "u", "v"):
        assert np.max(np.abs(df[c].to_numpy() - tr[c].to_numpy())) < 1e-9, c
    assert np.max(np.abs(np.degrees(df["rudder1"].to_numpy()) - tr["rudder1"].to_numpy())) < 1e-9


def test_with_factor_changes_the_turn_as_physics_says_and_keeps_the_ship():
    ship = ftsim.Ship.load(KVLCC2)
    tab = ship.tables["N_gamma"]
    assert "N_gamma" in ship.tables and tab.axis == ("gamma", "deg") and tab.file == "hull.xml"
    before = tab.values.copy()
    stiffer = ship.with_factor("N_gamma", 1.2)  # yaw damping (the moment against turning) + 20 %
    assert np.allclose(stiffer.tables["N_gamma"].values, 1.2 * before, rtol=1e-15, atol=0)
    assert np.array_equal(ship.tables["N_gamma"].values, before)  # the original is unchanged
    with pytest.raises(ValueError):
        tab.values[0, 0] = 1.0  # read-only: edits go through with_factor / with_table

    def yaw_rate(s):
        r = ftsim.turn(s, 12, 35, end_heading=360).trajectory
        return r["r"].iloc[-200:].abs().mean()  # steady turning rate (deg/s)

    r0, r1 = yaw_rate(ship), yaw_rate(stiffer)
    assert r1 < 0.97 * r0, (r0, r1)  # more damping, a slower turn
    # The in-memory path itself changes nothing: factor 1 gives the original turn bit for bit.
    same = ship.with_factor("N_gamma", 1.0)
    a = ftsim.turn(ship, 12, 35, end_heading=180).trajectory
    b = ftsim.turn(same, 12, 35, end_heading=180).trajectory
    assert a.equals(b)
    # with_table: the values given, axis kept.
    v = np.array(ship.tables["N_gamma"]._all)
    v[:, 1:] *= 1.2
    assert np.array_equal(ship.with_table("N_gamma", v).tables["N_gamma"].values,
                          stiffer.tables["N_gamma"].values)
    # An edited ship pickles with its edits (by content).
    import pickle
    back = pickle.loads(pickle.dumps(stiffer))
    assert np.array_equal(back.tables["N_gamma"].values, stiffer.tables["N_gamma"].values)


def test_simulation_from_an_edited_ship_and_sample():
    ship = ftsim.Ship.load(KVLCC2).with_factor("N_gamma", 1.2)
    sim = ftsim.Simulation(ship, speed_kn=10, ukc=50)
    s = sim.sample()
    assert s["depth"] == pytest.approx(ship.draft * 1.5) and not s["bank_present"]
    assert s["bank_distance_port"] == math.inf
    st = sim.step(math.radians(10), 30.0)
    assert st["t"] == pytest.approx(30.0) and st["r"] > 0  # starboard rudder, turning starboard
    assert st["rudder"][0] == pytest.approx(math.radians(10))  # the gear got there


def test_bad_inputs_raise_ftsim_errors_in_python_terms():
    sim = ftsim.Simulation(KVLCC2, speed_kn=10)
    with pytest.raises(ftsim.InputError, match="dt must be a finite number of seconds > 0"):
        sim.step(0.0, 0.0)
    with pytest.raises(ftsim.InputError, match="dt must be a finite number of seconds > 0"):
        sim.step(0.0, -1.0)
    with pytest.raises(ftsim.InputError, match="not a whole multiple of the step"):
        sim.step(0.0, 0.3 * sim.tick)
    with pytest.raises(ftsim.InputError, match="'rudder' is not finite"):
        sim.step(float("nan"), 1.0)
    with pytest.raises(ftsim.InputError, match="did you mean 'rudder'"):
        sim.step({"ruder": 0.1}, 1.0)
    bad = sim.state
    bad["u"] = float("nan")
    with pytest.raises(ftsim.InputError, match="measurement 'u' is not finite"):
        sim.set_state(bad)
    assert sim.time == 0.0  # nothing changed
    ship = ftsim.Ship.load(KVLCC2)
    with pytest.raises(ftsim.Error, match="no table 'N_gama' \\(did you mean 'N_gamma'\\?\\)"):
        ship.tables["N_gama"]
    with pytest.raises(KeyError):
        ship.with_factor("N_gama", 1.1)
    with pytest.raises(ftsim.InputError, match="factor must be a finite number"):
        ship.with_factor("N_gamma", float("inf"))
    ctl = ftsim.Controller("config/autopilots/l7_track_folding_adaptive_pid.xml",
                           "config/ships/kvlcc2_l7")
    m = ftsim.Simulation("config/ships/kvlcc2_l7", speed_kn=1).state
    ctl.step(0.0, m)
    with pytest.raises(ftsim.InputError, match="time went backwards"):
        ctl.step(-1.0, m)
    del m["rudder"]
    with pytest.raises(ftsim.InputError, match="measurement: no 'rudder'"):
        ctl.step(1.0, m)
    with pytest.raises(ftsim.InputError, match="does not exist"):
        ftsim.Controller("no/such/autopilot.xml", KVLCC2)
    for e in (ftsim.InputError, ftsim.UnknownTableError):
        assert issubclass(e, ftsim.Error)


def test_with_coefficient_sets_one_coefficient_in_memory():
    ship = ftsim.Ship.load(KVLCC2)
    c = ship.coefficients
    area = c["rudder[1]/area"]
    assert c.units["rudder[1]/area"] == "m2" and c["particulars/Lpp"] == pytest.approx(ship.lpp)
    bigger = ship.with_coefficient("rudder[1]/area", 1.3 * area)
    assert bigger.coefficients["rudder[1]/area"] == 1.3 * area
    assert ship.coefficients["rudder[1]/area"] == area  # the original is unchanged

    def yaw_rate(s):
        r = ftsim.turn(s, 12, 35, end_heading=360).trajectory
        return r["r"].iloc[-200:].abs().mean()

    assert yaw_rate(bigger) > 1.03 * yaw_rate(ship)  # a larger rudder turns the ship faster
    with pytest.raises(ftsim.InputError, match="did you mean 'particulars/kzz'"):
        ship.with_coefficient("particulars/kz", 1.0)
    with pytest.raises(ftsim.InputError, match="is a string, not a number"):
        ship.with_coefficient("provenance", 1.0)


def test_a_ship_in_the_water_of_an_environment_dict():
    # The same approach as Simulation(ship, speed_kn, depth=...), in the water of an
    # <environment> dict; a uniform current of 1 m/s towards east carries the ship 1 m/s x 60 s
    # east of the still-water run with the same motion through the water (the closed form of a
    # uniform current).
    still = ftsim.Simulation(KVLCC2, {"depth": (30.0, "m")}, speed_kn=10)
    same = ftsim.Simulation(KVLCC2, speed_kn=10, depth=30.0)
    assert still.state == same.state and still.tick == same.tick
    current = {"@type": "uniform", "speed": (1.0, "m/s"), "direction_to": (90.0, "deg")}
    drift = ftsim.Simulation(KVLCC2, {"depth": (30.0, "m"), "current": current}, speed_kn=10)
    assert drift.sample()["current_east"] == pytest.approx(1.0)
    a, b = still.step(None, 60.0), drift.step(None, 60.0)
    assert b["y"] - a["y"] == pytest.approx(60.0, abs=1e-9)
    assert b["x"] == pytest.approx(a["x"], abs=1e-9) and b["u_water"] == pytest.approx(a["u"])
    with pytest.raises(ftsim.InputError, match="not as ukc / depth as well"):
        ftsim.Simulation(KVLCC2, {"depth": (30.0, "m")}, speed_kn=10, ukc=20)


def test_controller_reset_set_track_and_speed():
    # The folding line's controller: reset() gives the first orders again; a missing track file
    # or a desired speed for an autopilot without speed control are refused and the controller
    # goes on as it was.
    sim = ftsim.Simulation(FOLDING)
    ctl = ftsim.Controller.for_simulation(sim)
    s0 = sim.state
    first = ctl.step(0.0, s0)
    for _ in range(120):  # 10 s
        sim.step(ctl.step(sim.time, sim.state), sim.control_period)
    later = ctl.step(sim.time, sim.state)
    assert later != first
    assert ctl.status["last_control_time"] == pytest.approx(sim.time)
    ctl.reset()
    assert ctl.step(0.0, s0) == first
    with pytest.raises(ftsim.InputError, match="does not exist"):
        ctl.set_track("no/such/track.xml")
    with pytest.raises(ftsim.InputError, match="no speed control"):
        ctl.set_desired_speed(3.0)
    assert ctl.step(sim.control_period, s0) is not None  # still usable
    ctl.set_track(sim.scenario.track)  # the same track again: a restart
    assert ctl.step(0.0, s0) == first


def test_controller_steers_a_ship_model_written_in_python():
    # Issue 22's host that is not ftsim, in Python (examples/embed/embed.c's test case 1): a
    # first-order Nomoto model of the Q-Flex at 8 kn (K = 0.01012 1/s, T = 26.73 s, identified on
    # ftsim's 10/10 zigzag in 14.4 m of water; tools/test_embed.sh), with a clamped, rate-limited
    # steering gear, stepped at 0.1 s; ftsim's adaptive-PID TRACKCONTROL (the thesis's 7.4.2
    # gains) steers it along the full-scale folding line to the end of the track within half a
    # beam (25 m) of cross-track error all the way.
    ctl = ftsim.Controller("config/autopilots/qflex_track_folding_thesis_adaptive_pid.xml",
                           "config/ships/qflex_lng")
    K, T, u, h = 0.01012, 26.73, 4.1156, 0.1
    dmax, rate = math.radians(35), math.radians(2.32)
    x = y = psi = r = delta = 0.0
    worst, t, k = 0.0, 0.0, 0
    while t < 3600:
        t = k * h
        orders = ctl.step(t, {"x": x, "y": y, "heading": psi, "u": u, "v": 0.0, "r": r,
                              "rudder": delta, "rps": 0.957})
        if ctl.finished:
            break
        worst = max(worst, abs(ctl.status["cross_track_error"]))
        order = min(dmax, max(-dmax, sum(orders["rudder"]) / len(orders["rudder"])))
        delta += min(rate * h, max(-rate * h, order - delta))
        r += h * (K * delta - r) / T
        psi += h * r
        x += h * u * math.cos(psi)
        y += h * u * math.sin(psi)
        k += 1
    assert ctl.finished and ctl.status["waypoint_index"] == 7, (t, ctl.status)
    assert worst < 25.0, worst
    assert 4000 < x < 4500 and abs(y) < 25.0
