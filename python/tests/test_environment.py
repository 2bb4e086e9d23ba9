"""ftsim.Environment(...).sample(x, y, t, crs) (issue 23 item 7, the Python half): for every mesh
file in ../shared/data/waterways the sample equals `ftsim mesh FILE --at ... --json` (a separate
process reading the file itself) key for key and bit for bit; against the independent oracle of
test_waterways.py (netCDF4 / the SELAFIN struct reader + barycentric interpolation) for San Diego
(bed, level, water depth, dry) and the Mersey (current east / north); outside the mesh it says
inside=False; a malformed argument is an ftsim.InputError naming it."""
import datetime as dt
import json
import math

import netCDF4
import numpy as np
import pyproj
import pytest

import ftsim
from test_waterways import (MERSEY, MERSEY_GEO, SD, SERAFIND, SF, WS, barycentric_point,
                            read_selafin)

SD_OPTS = dict(crs="EPSG:32611", bed_variable="elevation", bed_positive="up",
               total_depth_variable="depth")
SD_ARGS = ["--crs", "EPSG:32611", "--bed-var", "elevation", "--bed-positive", "up",
           "--total-depth-var", "depth"]
W3 = np.array([0.2, 0.3, 0.5])


def cli_points(cli, path, args, points, at_crs=None):
    """The points of `ftsim mesh path args --at ... [--at-crs] --json` (x, y as repr: exact)."""
    at = []
    for x, y, t in points:
        at += ["--at", f"{x!r},{y!r}" + (f",{t}" if t is not None else "")]
    if at_crs:
        at += ["--at-crs", at_crs]
    return json.loads(cli("mesh", path, *args, *at, "--json").stdout)["points"]


def assert_same(py, c):
    """The Python sample is the CLI's point: every key of the CLI equal (bit for bit: the same
    doubles through the same code), every other key None."""
    assert set(py) == set(ftsim.Environment.SAMPLE_KEYS) | set(c) - {"at"}, py
    for k, v in c.items():
        if k != "at":
            assert py[k] == v, (k, py[k], v)
    for k in set(py) - set(c):
        assert py[k] is None, (k, py[k])


def ws_points():
    d = netCDF4.Dataset(WS)
    x, y = d["NetNode_x"][:].data, d["NetNode_y"][:].data
    cells = d["NetElemNode"][:]
    pts = []
    for c in (100, 4000):
        nd = np.array([n for n in cells[c].compressed() if n > 0]) - 1
        pts.append((float(x[nd].mean()), float(y[nd].mean()), None))
    return pts


def ugrid_point(path, xv, yv, faces, c, start_index=0):
    d = netCDF4.Dataset(path)
    x, y = d[xv][:].data, d[yv][:].data
    nd = d[faces][:].data[c] - start_index
    return barycentric_point(x[nd], y[nd], W3)


def sf_point(c):
    d = netCDF4.Dataset(SF)
    lon, lat = d["lon"][:].data.astype(float) - 360.0, d["lat"][:].data.astype(float)
    nd = d["nv"][:].data.T[c] - 1
    return barycentric_point(lon[nd], lat[nd], W3)


def slf_point(path, c):
    x, y, ikle, _ = read_selafin(path)
    return barycentric_point(x[ikle[c]], y[ikle[c]], W3)


# (file, CLI options, Environment options, [(x, y, TIME text or None)], the points' CRS)
CASES = {
    "western_scheldt": lambda: (WS, [], {}, ws_points(), None),
    "san_diego_ugrid": lambda: (SD, SD_ARGS, SD_OPTS, [
        (*ugrid_point(SD, "node_x", "node_y", "face_node_connectivity", 500), None),
        (*ugrid_point(SD, "node_x", "node_y", "face_node_connectivity", 9000),
         "2000-01-01T07:30:00Z")], None),
    "sf_bay_fvcom": lambda: (SF, ["--draft", "12"], {"draft": 12.0}, [
        (*sf_point(40), "2024-05-23T03:00:00Z"), (*sf_point(700), "2024-05-23T05:20:00Z")],
        None),
    "mersey_results": lambda: (MERSEY, ["--crs", "EPSG:27700", "--reference-date",
                                        "2020-01-01T00:00:00Z"],
                               {"crs": "EPSG:27700", "reference_date": "2020-01-01T00:00:00Z"},
                               [(*slf_point(MERSEY, 1000), "2020-01-01T06:00:00Z")], None),
    "mersey_undated": lambda: (MERSEY, ["--crs", "EPSG:27700"], {"crs": "EPSG:27700"},
                               [(*slf_point(MERSEY, 2000), None),
                                (*slf_point(MERSEY, 2000), "44700")], None),
    "mersey_geometry": lambda: (MERSEY_GEO, ["--crs", "EPSG:27700"], {"crs": "EPSG:27700"},
                                [(*slf_point(MERSEY_GEO, 7), None)], None),
    "serafind_local": lambda: (SERAFIND, ["--crs", "local"], {"crs": "local"},
                               [(*slf_point(SERAFIND, 7), None)], "local"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_sample_equals_the_cli(cli, case):
    path, args, opts, points, crs = CASES[case]()
    expected = cli_points(cli, path, args, points, crs)
    env = ftsim.Environment(path, **opts)
    for (x, y, t), c in zip(points, expected):
        assert c["inside"], c  # the points are inside their cells
        py = env.sample(x, y, t, crs=crs)
        assert_same(py, c)
        assert math.isfinite(py["bed_depth_m"])
    if case == "mersey_undated":
        assert "reference_date" in env.sample(*points[0][:2])["note"]
        assert env.undated and env.times == [0.0, 44700.0]


def test_geographic_points_equal_the_cli():
    """The Western Scheldt (RD New) sampled at lon, lat (EPSG:4326): the point's own PROJ
    operation named, and the same sample as at its RD New coordinates (to the transform's
    round trip, pyproj's lon/lat of the point)."""
    env = ftsim.Environment(WS)
    x, y, _ = ws_points()[0]
    lon, lat = pyproj.Transformer.from_crs("EPSG:28992", "EPSG:4326",
                                           always_xy=True).transform(x, y)
    g, r = env.sample(lon, lat, crs="EPSG:4326"), env.sample(x, y)
    assert g["crs"] == "EPSG:4326" and "Amersfoort to WGS 84" not in g["crs_operation"]
    assert "Amersfoort to WGS 84" in r["crs_operation"]
    assert g["inside"] and g["cell"] == r["cell"]
    assert g["x_north_m"] == pytest.approx(r["x_north_m"], abs=0.01)  # pyproj vs PROJ's pick
    assert g["bed_depth_m"] == pytest.approx(r["bed_depth_m"], abs=0.01)


def test_sample_against_netcdf4_barycentric_san_diego():
    """The oracle of test_at_san_diego_ugrid_from_the_cli: bed = -elevation, water depth =
    depth, level = depth - bed, barycentric on the AdH triangles, at 8 random points and frames;
    times given as text, datetime and seconds after start_time give the same sample."""
    d = netCDF4.Dataset(SD)
    x, y = d["node_x"][:].data, d["node_y"][:].data
    elev, depth = d["elevation"][:].data, d["depth"][:].data
    tri = d["face_node_connectivity"][:].data
    env = ftsim.Environment(SD, **SD_OPTS, start_time="2000-01-01T00:00:00Z")
    assert len(env.times) == 49 and env.times[0] == env.start_time == 946684800.0
    rng = np.random.default_rng(7)
    for c in rng.choice(tri.shape[0], 8, replace=False):
        w = rng.dirichlet([2, 2, 2])
        X, Y = barycentric_point(x[tri[c]], y[tri[c]], w)
        k = int(rng.integers(0, depth.shape[0]))
        s = env.sample(X, Y, env.times[k] - env.start_time)  # frame k (not evenly spaced)
        assert s["inside"] and s["rule"].startswith("barycentric"), s
        bed = -float(np.dot(w, elev[tri[c]]))
        h = float(np.dot(w, depth[k, tri[c]]))
        assert s["bed_depth_m"] == pytest.approx(bed, abs=1e-6)
        assert s["water_depth_m"] == pytest.approx(h, abs=1e-6)
        assert s["water_level_m"] == pytest.approx(h - bed, abs=1e-6)
        assert s["dry"] == (not h > 0)
        when = dt.datetime.fromtimestamp(env.times[k], dt.timezone.utc)
        assert env.sample(X, Y, when) == s
        assert env.sample(X, Y, when.strftime("%Y-%m-%dT%H:%M:%SZ")) == s
    assert s["current_north_ms"] is None  # the file has no velocities


def test_sample_current_against_the_selafin_reader():
    """The Mersey's current (VELOCITY U east, V north) and level at 44,700 s, barycentric."""
    x, y, ikle, frames = read_selafin(MERSEY)
    t, vals = frames[1]
    env = ftsim.Environment(MERSEY, crs="EPSG:27700", reference_date="2020-01-01T00:00:00Z",
                            start_time="2020-01-01T00:00:00Z")
    for c in (300, 1000, 3000):
        nd = ikle[c]
        X, Y = barycentric_point(x[nd], y[nd], W3)
        s = env.sample(X, Y, t)
        assert s["inside"], s
        assert s["current_east_ms"] == pytest.approx(np.dot(W3, vals["VELOCITY U"][nd]), abs=1e-4)
        assert s["current_north_ms"] == pytest.approx(np.dot(W3, vals["VELOCITY V"][nd]),
                                                      abs=1e-4)
        assert s["water_level_m"] == pytest.approx(np.dot(W3, vals["FREE SURFACE"][nd]),
                                                   abs=1e-3)
        assert s["current_speed_ms"] == pytest.approx(math.hypot(s["current_east_ms"],
                                                                 s["current_north_ms"]))
        assert "barycentric" in s["current_method"]


def test_outside_is_not_an_error(cli):
    env = ftsim.Environment(WS)
    s = env.sample(0.0, 0.0)
    assert s["inside"] is False
    assert s["bed_depth_m"] is None and s["dry"] is None and s["current_north_ms"] is None
    assert math.isfinite(s["x_north_m"]) and math.isfinite(s["y_east_m"])
    assert_same(s, cli_points(cli, WS, [], [(0.0, 0.0, None)])[0])


@pytest.mark.parametrize("call,pattern", [
    (lambda e, x, y: e.sample("abc", y), r"^x must be a finite number, got 'abc'"),
    (lambda e, x, y: e.sample(x, float("nan")), r"^y must be a finite number"),
    (lambda e, x, y: e.sample(x, y, True), r"^t must be a finite number"),
    (lambda e, x, y: e.sample(x, y, "yesterday"), r"^t: yesterday: "),
    (lambda e, x, y: e.sample(x, y, 3600.0), r"^t: a number is seconds after start_time"),
    (lambda e, x, y: e.sample(x, y, "2024-05-24T00:00:00Z"),
     r"^t: 2024-05-24T00:00:00Z: time 2024-05-24T00:00:00Z is outside the frames"),
    (lambda e, x, y: e.sample(x, y, dt.datetime(2024, 5, 23, 3)), r"^t: .*no time zone"),
    (lambda e, x, y: e.sample(x, y, crs="EPSG:999999"), r"^x, y: .*EPSG:999999"),
    (lambda e, x, y: e.sample(x, y, crs=4326), r"^crs must be a string"),
])
def test_malformed_arguments_name_themselves(call, pattern):
    env = ftsim.Environment(SF)
    x, y = sf_point(40)
    assert env.sample(x, y)["inside"]  # the point is good: only the argument is wrong
    with pytest.raises(ftsim.InputError, match=pattern):
        call(env, x, y)


@pytest.mark.parametrize("kw,pattern", [
    ({"current_depth": "draught"},
     r"^current_depth: current_depth='draught' \(known: draft, surface, depth_mean\)"),
    ({"current_depth": "draft"}, r"current_depth=draft needs the ship's draft"),
    ({"draft": -1.0}, r"^draft must be > 0"),
    ({"origin": (95.0, 0.0)}, r"^origin"),
    ({"origin": 51.0}, r"^origin must be \(lat, lon\)"),
    ({"start_time": "tomorrow"}, r"^start_time"),
    ({"bedlevtype": 1.5}, r"^bedlevtype must be an integer"),
])
def test_malformed_options_name_themselves(kw, pattern):
    with pytest.raises(ftsim.InputError, match=pattern):
        ftsim.Environment(SF, **kw)


def test_unreadable_files_are_input_errors(tmp_path):
    with pytest.raises(ftsim.InputError, match="adh_san_diego"):
        ftsim.Environment(SD, crs="EPSG:32611")  # no variable options: no data ftsim can read
    with pytest.raises(ftsim.InputError, match="start_time: the file has no date"):
        ftsim.Environment(MERSEY, crs="EPSG:27700", start_time="2020-01-01T00:00:00Z")
    with pytest.raises(ftsim.InputError, match="missing.nc"):
        ftsim.Environment(tmp_path / "missing.nc")


def test_options_reach_the_reader():
    """current_depth changes the SF Bay current where the water is deeper than the draft (node
    20, 1-based, 36.7 m at 03:00: test_waterways.py's numbers) and is named in the method;
    origin moves the frame."""
    d = netCDF4.Dataset(SF)
    lon, lat = float(d["lon"][19]) - 360.0, float(d["lat"][19])
    t = "2024-05-23T03:00:00Z"
    draft = ftsim.Environment(SF, draft=12.0).sample(lon, lat, t)
    mean = ftsim.Environment(SF).sample(lon, lat, t)
    assert "current_depth=draft" in draft["current_method"]
    assert "current_depth=depth_mean" in mean["current_method"]
    assert draft["current_speed_ms"] == pytest.approx(0.146, abs=0.001)
    assert mean["current_speed_ms"] == pytest.approx(0.573, abs=0.001)
    moved = ftsim.Environment(SF, origin=(lat, lon))
    assert moved.frame_origin == pytest.approx((lat, lon))
    s = moved.sample(lon, lat, t)
    assert abs(s["x_north_m"]) < 1e-4 and abs(s["y_east_m"]) < 1e-4  # PROJ's round trip
