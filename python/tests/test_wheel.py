"""The wheel as a user gets it: tools/build_wheel.sh builds the sdist, and from the unpacked sdist
(not the checkout) the wheel, repaired by auditwheel; the wheel installs into a fresh virtual
environment that has no access to the source tree, every library of its extension module
resolves from inside the wheel or from the manylinux policy's system set, and the README's Python
lines run there, in a folder holding copies of the project's data only. The numbers equal those
of the package built from the checkout (this process), and a waterway run (NetCDF mesh, PROJ)
uses the NetCDF and PROJ bundled in the wheel, not the system's.

Marked `wheel` (pytest -m "not wheel" leaves it out): it takes 3.5-9 minutes on the shared
2-core machine, most of it in auditwheel (show, and the copy of the 77 bundled libraries) and
pip's install; the C++ objects come from ccache (tools/build_wheel.sh)."""
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

import ftsim

ROOT = Path(__file__).resolve().parents[2]


def readme_python_lines():
    text = (ROOT / "README.md").read_text()
    block = text.split("## From Python", 1)[1].split("\n\n    ", 1)[1].split("\n\n", 1)[0]
    return "\n".join(line[4:] for line in ("    " + block).splitlines())


def policy_libraries(tag):
    """The system libraries the manylinux policy of `tag` allows a wheel to use."""
    import auditwheel
    policies = json.loads(
        (Path(auditwheel.__file__).parent / "policy" / "manylinux-policy.json").read_text())
    name = re.search(r"(manylinux_\d+_\d+)_x86_64", tag).group(1)
    (policy,) = [p for p in policies if p["name"] == name]
    return set(policy["lib_whitelist"])


def ldd(path):
    out = subprocess.run(["ldd", str(path)], capture_output=True, text=True, check=True).stdout
    libs = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\S+) => (\S+|not found)", line)
        if m:
            libs[m.group(1)] = m.group(2)
    return libs


@pytest.mark.wheel
def test_wheel_installs_in_a_clean_venv_and_runs_the_readme(tmp_path):
    dist = tmp_path / "dist"
    env = dict(os.environ, FTSIM_PYTHON_EXE=sys.executable)
    p = subprocess.run(["bash", str(ROOT / "tools" / "build_wheel.sh"), str(dist)], env=env,
                       capture_output=True, text=True)
    print(p.stderr)
    assert p.returncode == 0, p.stdout + p.stderr
    wheel = Path(p.stdout.strip().splitlines()[-1])
    assert wheel.name.startswith(f"ftsim_ship-{ftsim.__version__}-")
    (sdist,) = dist.glob("ftsim_ship-*.tar.gz")
    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    assert {"CMakeLists.txt", "pyproject.toml", "python/CMakeLists.txt", "python/src/native.cpp",
            "python/ftsim/__init__.py", "src/sim/simulation.cpp"} <= names
    assert not any(n.startswith(("config/", "tests/", "build")) for n in names)

    show = (ROOT / "build-wheel" / "show.txt").read_text()  # auditwheel show of the raw wheel
    # auditwheel show: the libraries it lists constrain the tag to manylinux_2_X (the repair
    # bundles them and gives the wheel that tag).
    tag = re.search(r'constrains the platform tag to "(manylinux_[0-9_]+x86_64)"',
                    " ".join(show.split()))
    assert tag, show
    assert tag.group(1) in wheel.name

    venv = tmp_path / "venv"
    subprocess.run([getattr(sys, "_base_executable", sys.executable), "-m", "venv", str(venv)],
                   check=True)
    py = venv / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check",
                    str(wheel)], check=True)
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()"
                                "['platlib'])"], capture_output=True, text=True,
                               check=True).stdout.strip())
    (module,) = (site / "ftsim").glob("_native*.so")

    # Every library of the module: from the wheel's own folder, or a system library the policy
    # allows (or one that such a library itself needs, e.g. libX11's libxcb).
    allowed = policy_libraries(tag.group(1))
    libs = ldd(module)
    assert "not found" not in libs.values(), libs
    inside = os.path.realpath(site / "ftsim_ship.libs")
    bundled = {k for k, v in libs.items() if os.path.dirname(os.path.realpath(v)) == inside}
    system = {k: v for k, v in libs.items() if k not in bundled}
    below_allowed = set()
    for k, v in system.items():
        if k in allowed:
            below_allowed |= set(ldd(v))
    assert set(system) <= allowed | below_allowed, sorted(set(system) - allowed - below_allowed)
    names = {re.sub(r"-[0-9a-f]{8}\.so", ".so", k) for k in bundled}  # auditwheel's renaming
    assert len(bundled) > 20, names
    assert any(n.startswith("libnetcdf.so.19") for n in names), names
    assert any(n.startswith("libproj.so.25") for n in names), names

    # The README's lines in a folder with the project's data (config/, bathymetry/, tracks/ and
    # ../shared, which the waterway scenarios name), not the source.
    work = tmp_path / "user" / "project"
    for d in ("config", "bathymetry", "tracks"):
        shutil.copytree(ROOT / d, work / d)
    os.symlink(ROOT.parent / "shared", tmp_path / "user" / "shared")
    script = readme_python_lines() + """
import json, re, sys
assert ftsim.__file__.startswith(sys.prefix), ftsim.__file__
table = _
w = ftsim.run("config/scenarios/western_scheldt_inbound.xml", duration=60)
maps = sorted({l.split()[-1] for l in open("/proc/self/maps") if re.search("netcdf|proj", l)})
print(json.dumps({"kpis": r.kpis, "rows": len(r.trajectory), "status": list(table["status"]),
                  "table_kpi": list(table["first_overshoot_deg"]), "maps": maps,
                  "west_x": float(w.trajectory["x"].iloc[-1]), "version": ftsim.__version__}))
"""
    script = script.replace("\nftsim.batch(cases)", "\n_ = ftsim.batch(cases)")
    run = subprocess.run([str(py), "-c", script], cwd=work, capture_output=True, text=True,
                         env={k: v for k, v in os.environ.items() if not k.startswith("PYTHON")})
    assert run.returncode == 0, run.stderr
    got = json.loads(run.stdout.strip().splitlines()[-1])

    # The same numbers as the package built from the checkout, bit for bit.
    os.chdir(ROOT)
    r = ftsim.zigzag("config/ships/qflex_lng", speed_kn=8, rudder=20, heading=5, ukc=20)
    assert got["kpis"] == json.loads(json.dumps(r.kpis))
    assert got["rows"] == len(r.trajectory)
    deep = ftsim.zigzag("config/ships/qflex_lng", speed_kn=8, rudder=20, heading=5)  # case 2
    assert got["status"] == ["ok", "ok"]
    assert got["table_kpi"][1] == deep.kpis["first_overshoot_deg"]
    w = ftsim.run("config/scenarios/western_scheldt_inbound.xml", duration=60)
    assert got["west_x"] == float(w.trajectory["x"].iloc[-1])
    assert got["version"] == ftsim.__version__
    # NetCDF and PROJ came from the wheel (the system's copies, present on this machine, unused).
    assert got["maps"] and all(os.path.dirname(os.path.realpath(m)) == inside
                               for m in got["maps"]), got["maps"]
    assert {"libnetcdf", "libproj"} <= {Path(m).name.split("-")[0] for m in got["maps"]}
