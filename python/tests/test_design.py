"""identify / tune / evaluate / plan from Python give the numbers of the CLI commands."""
import json

import pytest

import ftsim


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(b))


def test_identify_and_tune_equal_cli(cli, tmp_path):
    out = tmp_path / "zz"
    r = ftsim.zigzag("config/ships/kvlcc2", speed_kn=12, rudder=10, heading=10, out=out)
    ref = json.loads(cli("identify", out / "trajectory.csv", "--model", "nomoto1", "--method",
                         "nls", "--json").stdout)
    for rec in (r, r.trajectory, out / "trajectory.csv"):
        got = ftsim.identify(rec, model="nomoto1", method="nls")
        for k in ("K_per_s", "T_s", "delta0_deg", "rmse_deg_s", "samples"):
            assert close(got[k], ref[k]), (k, got[k], ref[k])
    K, T = ref["K_per_s"], ref["T_s"]
    tref = json.loads(cli("tune", "--method", "imc", "--K", K, "--T", T, "--beta", 1.5,
                          "--scale", 75, "--n", 0.92, "--json").stdout)
    t = ftsim.tune("imc", K=K, T=T, beta=1.5, scale=75, n=0.92)
    for k in ("Kp", "Ki", "Kd", "Kpn", "Kin", "Kdn", "beta_c_s"):
        assert close(t[k], tref[k]), k
    with pytest.raises(ftsim.InputError):
        ftsim.tune("imc", K=-1, T=T, beta=1.5)


def test_tune_is_the_library_workflow_of_the_cli(cli):
    # One implementation (analysis/pid_tuning.hpp) behind `ftsim tune` and ftsim.tune: the same
    # report for each method, the same checks (Python once skipped the zeta check), in Python terms.
    cases = [("fossen", {"zeta": 0.8, "omega_n": 0.05}), ("fossen", {"omega_b": 0.04, "n": 1.2}),
             ("fossen", {}), ("imc", {"beta": 20.0}), ("imc", {"beta": 1.5, "scale": 75})]
    for method, kw in cases:
        args = ["tune", "--method", method, "--K", 0.05, "--T", 40, "--json"]
        for k, v in kw.items():
            args += ["--" + k.replace("_", "-"), v]
        ref = json.loads(cli(*args).stdout)
        got = ftsim.tune(method, K=0.05, T=40, **kw)
        assert got == ref, (method, kw)
    for kw, message in (({"zeta": 0.0}, r"^zeta must be > 0$"),
                        ({"zeta": float("nan")}, r"^zeta must be a finite number$"),
                        ({"omega_n": -1.0}, r"^omega_n must be > 0$")):
        with pytest.raises(ftsim.InputError, match=message):
            ftsim.tune("fossen", K=0.05, T=40, **kw)
    with pytest.raises(ftsim.InputError, match=r"^beta must be > 0$"):
        ftsim.tune("imc", K=0.05, T=40, beta=0.0)


def test_evaluate_ranks_like_cli(cli, tmp_path):
    dirs = []
    for name in ("l7_course_pid", "l7_course_fuzzy"):
        d = tmp_path / name
        cli("run", f"config/scenarios/{name}.xml", "--out", d, "--duration", 120)
        dirs.append(d)
    ref = json.loads(cli("evaluate", *dirs, "--json").stdout)["alternatives"]
    df = ftsim.evaluate(dirs)
    runs = [ftsim.run(f"config/scenarios/{n}.xml", duration=120) for n in ("l7_course_pid", "l7_course_fuzzy")]
    df2 = ftsim.evaluate(runs, names=[d.name for d in dirs])
    for got in (df, df2):
        assert list(got["name"]) == [a["name"] for a in ref]
        assert list(got["rank"]) == [a["rank"] for a in ref]
        for i, a in enumerate(ref):
            assert close(got["grey_relational_degree"][i], a["grey_relational_degree"])
            for k in ("mRI", "mRTV", "mHEI"):
                assert close(got[k][i], a[k]), k


def test_plan_equals_cli(cli, tmp_path):
    args = dict(map="config/maps/towing_tank.png", resolution=0.2, start=(4.5, 4.5),
                goal=(58.1, 4.5), method="atfms", heading=0, range=4)
    ref = json.loads(cli("plan", "--map", args["map"], "--resolution", 0.2, "--start", "4.5,4.5",
                         "--goal", "58.1,4.5", "--method", "atfms", "--heading", 0, "--range", 4,
                         "--out", tmp_path / "p", "--json").stdout)
    p = ftsim.plan(**args)
    assert close(p["length_m"], ref["length_m"]) and len(p["waypoints"]) == ref["waypoints"]
    assert close(p["min_clearance_m"], ref["min_clearance_m"])
