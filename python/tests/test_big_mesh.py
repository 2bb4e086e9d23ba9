"""Big model outputs within bounded memory (issue 23 item 6).

A synthetic FVCOM output of 2.0 GB (apparent size: 99,458 elements x 20 sigma layers x 126 hourly
frames of float u and v, written with netCDF4 without fill values: libnetcdf still writes out
every variable but the last, so ~1.1 GB reach the disk, in ~20 s) is used as the current of a 10 min run. The run reads only the frames its time
window needs, one at a time, the layers as float: its peak resident memory must stay below
200 MB (issue 23's bound), where reading u and v whole as doubles needed 4 GB.

The current the ship meets is checked against the field written: per frame k the layers are
U_k (1 + (l - 9.5) / 50) east and V_k (1 - (l - 9.5) / 50) north, so the depth mean of the 20
equal layers is exactly U_k, V_k, and between two frames the current is linear in time."""
import csv
import os
import subprocess
import sys
from pathlib import Path

import netCDF4
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]

N_SIDE = 224  # nodes per side: 50,176 nodes, 2 * 223^2 = 99,458 elements
N_LAYERS = 20
N_FRAMES = 126  # hourly from 2024-01-01T00:00Z
T0 = "2024-01-01T00:00:00Z"
START_FRAME = 60  # the run starts at 2024-01-03T12:00Z
WRITTEN = range(55, 67)  # frames with the field; the others are never written (sparse)
LAT0, LON0, STEP = 37.8, -122.4, 0.0005


def frame_current(k):
    """U_k, V_k (m/s): exact in float (multiples of 1/128)."""
    return 0.25 + k / 128.0, -0.125 + (k % 7) / 128.0


def write_big_fvcom(path):
    ds = netCDF4.Dataset(path, "w", format="NETCDF3_64BIT_DATA")
    ds.set_fill_off()
    ne = 2 * (N_SIDE - 1) ** 2
    nn = N_SIDE * N_SIDE
    ds.createDimension("node", nn)
    ds.createDimension("nele", ne)
    ds.createDimension("three", 3)
    ds.createDimension("siglay", N_LAYERS)
    ds.createDimension("siglev", N_LAYERS + 1)
    ds.createDimension("time", N_FRAMES)
    ds.createDimension("DateStrLen", 26)
    jj, ii = np.meshgrid(np.arange(N_SIDE), np.arange(N_SIDE), indexing="ij")
    lon = ds.createVariable("lon", "f4", ("node",))
    lat = ds.createVariable("lat", "f4", ("node",))
    lon[:] = (LON0 + STEP * (ii - N_SIDE // 2)).ravel()
    lat[:] = (LAT0 + STEP * (jj - N_SIDE // 2)).ravel()
    # Two triangles per grid square, 1-based, nv(three, nele).
    q = (jj[:-1, :-1] * N_SIDE + ii[:-1, :-1]).ravel()
    a = np.stack([q, q + 1, q + N_SIDE + 1], axis=1)
    b = np.stack([q, q + N_SIDE + 1, q + N_SIDE], axis=1)
    tri = np.empty((ne, 3), dtype=np.int32)
    tri[0::2], tri[1::2] = a, b
    nv = ds.createVariable("nv", "i4", ("three", "nele"))
    nv[:] = (tri + 1).T
    h = ds.createVariable("h", "f4", ("node",))
    h.positive = "down"
    h[:] = 30.0
    siglev = ds.createVariable("siglev", "f4", ("siglev", "node"))
    siglev[:] = np.repeat((-np.arange(N_LAYERS + 1) / N_LAYERS)[:, None], nn, axis=1)
    times = ds.createVariable("Times", "S1", ("time", "DateStrLen"))
    zeta = ds.createVariable("zeta", "f4", ("time", "node"))
    u = ds.createVariable("u", "f4", ("time", "siglay", "nele"))
    v = ds.createVariable("v", "f4", ("time", "siglay", "nele"))
    for k in range(N_FRAMES):
        day, hour = divmod(k, 24)
        s = f"2024-01-{1 + day:02d}T{hour:02d}:00:00.000000"
        times[k] = netCDF4.stringtochar(np.array([s], dtype="S26"))
        zeta[k] = 0.0
    shape = np.arange(N_LAYERS)[:, None] - 9.5
    for k in WRITTEN:
        uk, vk = frame_current(k)
        u[k] = np.broadcast_to(uk * (1 + shape / 50.0), (N_LAYERS, ne)).astype("f4")
        v[k] = np.broadcast_to(vk * (1 - shape / 50.0), (N_LAYERS, ne)).astype("f4")
    v[N_FRAMES - 1, N_LAYERS - 1, ne - 1] = 0.0  # the file's full length (the rest is a hole)
    ds.close()


@pytest.fixture(scope="module")
def big_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("big") / "synthetic_fvcom.nc"
    write_big_fvcom(path)
    yield path
    path.unlink()


def peak_rss_mb(cmd):
    """Run `cmd` in a fresh Python process whose only child it is: (return code, the child's peak
    resident set in MB, from getrusage)."""
    probe = (
        "import resource, subprocess, sys\n"
        "rc = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode\n"
        "print(rc, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n")
    out = subprocess.run([sys.executable, "-c", probe, *map(str, cmd)], capture_output=True,
                         text=True, cwd=ROOT, check=True).stdout.split()
    return int(out[0]), int(out[1]) / 1024.0


def write_scenario(folder, mesh_file, name, start):
    """A 10 min run of the L7 KVLCC2 model on a course, the big file's current (depth mean)."""
    path = folder / f"{name}.xml"
    path.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<scenario name="{name}">
  <coeff name="ship" type="string" value="{ROOT}/config/ships/kvlcc2_mmg_l7"/>
  <coeff name="autopilot" type="string" value="{ROOT}/config/autopilots/l7_course_pid.xml"/>
  <coeff name="speed" unit="m/s" type="real" value="1.179"/>
  <coeff name="start_time" type="string" value="{start}"/>
  <coeff name="duration" unit="s" type="real" value="600"/>
  <environment>
    <current type="mesh" file="{mesh_file}" current_depth="depth_mean">
      <coeff name="origin_lat" unit="deg" value="{LAT0}"/>
      <coeff name="origin_lon" unit="deg" value="{LON0}"/>
    </current>
  </environment>
</scenario>
""")
    return path


def test_a_2gb_fvcom_output_is_read_for_the_runs_window_in_bounded_memory(big_file, tmp_path):
    assert big_file.stat().st_size >= 2.0e9
    scenario = write_scenario(tmp_path, big_file, "big_current", "2024-01-03T12:00:00Z")
    exe = Path(os.environ.get("FTSIM_CLI", ROOT / "build" / "ftsim"))
    out = tmp_path / "run"
    rc, mb = peak_rss_mb([exe, "run", scenario, "--out", out])
    assert rc == 0
    assert mb < 200.0, f"peak resident memory {mb:.0f} MB"
    print(f"peak resident memory of the run: {mb:.1f} MB")
    with open(out / "trajectory.csv") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    assert len(rows) > 100  # the course pilot sails 1 s rows until its length is done
    worst = 0.0
    for r in rows:
        t = float(r["time [s]"])  # s from the start, frame START_FRAME
        k, w = divmod(t / 3600.0, 1.0)
        k = int(k) + START_FRAME
        (u0, v0), (u1, v1) = frame_current(k), frame_current(k + 1)
        east, north = u0 + w * (u1 - u0), v0 + w * (v1 - v0)
        worst = max(worst, abs(float(r["current_east [m/s]"]) - east),
                    abs(float(r["current_north [m/s]"]) - north))
    assert worst < 1e-6, f"current off the written field by {worst} m/s"


def test_a_run_outside_the_window_read_names_the_file_and_its_frames(big_file, tmp_path):
    # The window is the run's own: a run that reaches past the file's last frame is refused with
    # the file's record named (not a silent hold of the last frame).
    scenario = write_scenario(tmp_path, big_file, "late", "2024-01-06T05:00:00Z")
    exe = Path(os.environ.get("FTSIM_CLI", ROOT / "build" / "ftsim"))
    p = subprocess.run([str(exe), "run", str(scenario), "--out", str(tmp_path / "late")],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode != 0
    assert "synthetic_fvcom.nc" in p.stderr and "2024-01-06T05:00:00Z" in p.stderr, p.stderr
