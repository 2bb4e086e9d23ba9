"""Waterway data against independent readers (issue 23): pyproj's datum-aware transform of the
mesh nodes (the Western Scheldt, RD New; the Mersey, British National Grid) and `ftsim mesh --at`
point samples of every file in ../shared/data/waterways checked against netCDF4 (or a struct
reader of SELAFIN records) and this file's own barycentric / bilinear interpolation.

pyproj (PyPI wheel: its own PROJ and EPSG database) and netCDF4 are pinned in
python/requirements.txt. The tolerances: 1 m for the datum-aware placement (issue 23's
criterion; measured < 1 mm, the --nodes CSV's resolution: pyproj's PROJ 9.5.1 and Debian's 9.1.1
pick the same operations), 1 mm / 1e-6 for interpolated values (the frame is conformal: over a
cell it is affine to 1e-9)."""
import json
import struct
from pathlib import Path

import netCDF4
import numpy as np
import pyproj
import pytest

ROOT = Path(__file__).resolve().parents[2]
WW = ROOT.parent / "shared" / "data" / "waterways"
WS = WW / "western_scheldt" / "westerscheldt_net.nc"
SD = WW / "san_diego_bay" / "adh_san_diego_ugrid.nc"
SF = WW / "sf_central_bay" / "sfbofs_fvcom_20240523.nc"
MERSEY_GEO = WW / "selafin" / "geo_mersey.slf"
MERSEY = WW / "selafin" / "f2d_mersey.slf"
SERAFIND = WW / "selafin" / "serafind_double_le.slf"


def mesh_json(cli, *args):
    return json.loads(cli("mesh", *args, "--json").stdout)


def frame_of(info):
    o = info["frame_origin"]
    return pyproj.Transformer.from_crs(
        "EPSG:4326",
        f"+proj=tmerc +lat_0={o['lat_deg']:.10f} +lon_0={o['lon_deg']:.10f} +k=1 +x_0=0 +y_0=0 "
        "+datum=WGS84 +units=m +type=crs",
        always_xy=True,
    )


def read_selafin(path):
    """Minimal SELAFIN reader (README format notes): x, y, ikle (0-based), var names, frames."""
    b = path.read_bytes()
    big = struct.unpack(">i", b[:4])[0] == 80
    e = ">" if big else "<"
    recs, i = [], 0
    while i < len(b):
        n = struct.unpack(e + "i", b[i:i + 4])[0]
        recs.append(b[i + 4:i + 4 + n])
        i += 8 + n
    nbv1, nbv2 = struct.unpack(e + "2i", recs[1])
    names = [recs[2 + k][:16].decode().strip() for k in range(nbv1 + nbv2)]
    k = 2 + nbv1 + nbv2
    ip = struct.unpack(e + "10i", recs[k])
    k += 1
    if ip[9] == 1:
        k += 1
    nelem, npoin, ndp, _ = struct.unpack(e + "4i", recs[k])
    ikle = np.array(struct.unpack(e + f"{nelem * ndp}i", recs[k + 1])).reshape(nelem, ndp) - 1
    real = "f" if len(recs[k + 3]) == 4 * npoin else "d"
    x = np.array(struct.unpack(e + f"{npoin}{real}", recs[k + 3])) + ip[2]
    y = np.array(struct.unpack(e + f"{npoin}{real}", recs[k + 4])) + ip[3]
    frames, j = [], k + 5
    while j < len(recs):
        t = struct.unpack(e + real, recs[j])[0]
        vals = {names[v]: np.array(struct.unpack(e + f"{npoin}{real}", recs[j + 1 + v]))
                for v in range(nbv1)}
        frames.append((t, vals))
        j += 1 + nbv1
    return x, y, ikle, frames


def nodes_in_frame(cli, tmp_path, path, *args):
    csv = tmp_path / "nodes.csv"
    info = mesh_json(cli, path, *args, "--nodes", csv)
    a = np.loadtxt(csv, delimiter=",", skiprows=1)
    return info, a[:, 0], a[:, 1]


@pytest.mark.parametrize("which", ["western_scheldt", "mersey"])
def test_mesh_nodes_land_where_pyproj_puts_them(cli, tmp_path, which):
    if which == "western_scheldt":
        d = netCDF4.Dataset(WS)
        x, y = d["NetNode_x"][:].data, d["NetNode_y"][:].data
        crs, args = "EPSG:28992", [WS]
    else:
        x, y, _, _ = read_selafin(MERSEY_GEO)
        crs, args = "EPSG:27700", [MERSEY_GEO, "--crs", "EPSG:27700"]
    info, north, east = nodes_in_frame(cli, tmp_path, *args)
    # The datum shift is named (not a ballpark): Amersfoort / OSGB36 to WGS 84.
    datum = "Amersfoort to WGS 84" if which == "western_scheldt" else "OSGB36 to WGS 84"
    assert datum in info["crs_operation"], info["crs_operation"]
    lon, lat = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True).transform(x, y)
    e_ref, n_ref = frame_of(info).transform(lon, lat)
    err = np.hypot(north - n_ref, east - e_ref)
    assert err.max() < 1.0, err.max()  # issue 23: within 1 m (measured < 1 mm)
    # The old frame string (+ellps=WGS84, no datum) was ~100 m off: this test would see it.
    o = info["frame_origin"]
    ballpark = pyproj.Transformer.from_crs(
        crs,
        f"+proj=tmerc +lat_0={o['lat_deg']:.10f} +lon_0={o['lon_deg']:.10f} +k=1 +x_0=0 +y_0=0 "
        "+ellps=WGS84 +units=m +no_defs +type=crs",
        always_xy=True,
    )
    e_old, n_old = ballpark.transform(x, y)
    assert np.hypot(n_old - n_ref, e_old - e_ref).min() > 50.0


def bilinear_point(px, py, xi, eta):
    n = [(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta]
    return sum(w * a for w, a in zip(n, px)), sum(w * a for w, a in zip(n, py)), n


def test_at_western_scheldt_quads_bilinear(cli):
    d = netCDF4.Dataset(WS)
    x, y, z = (d[v][:].data for v in ("NetNode_x", "NetNode_y", "NetNode_z"))
    cells = d["NetElemNode"][:]
    rng = np.random.default_rng(3)
    quads = [c for c in range(cells.shape[0]) if not np.ma.is_masked(cells[c, 3])
             and cells[c, 3] > 0]
    pts, expect = [], []
    for c in rng.choice(quads, 12, replace=False):
        nd = cells[c, :4].astype(int) - 1
        xi, eta = rng.uniform(0.05, 0.95, 2)
        X, Y, w = bilinear_point(x[nd], y[nd], xi, eta)
        pts += ["--at", f"{X:.6f},{Y:.6f}"]
        expect.append(-sum(wi * zi for wi, zi in zip(w, z[nd])))  # z up -> depth
    info = mesh_json(cli, WS, *pts)
    for p, e in zip(info["points"], expect):
        assert p["inside"] and p["rule"].startswith("bilinear"), p
        assert p["bed_depth_m"] == pytest.approx(e, abs=1e-3)


def barycentric_point(px, py, w):
    return float(np.dot(w, px)), float(np.dot(w, py))


def test_at_san_diego_ugrid_from_the_cli(cli):
    d = netCDF4.Dataset(SD)
    x, y = d["node_x"][:].data, d["node_y"][:].data
    elev, depth = d["elevation"][:].data, d["depth"][:].data
    tri = d["face_node_connectivity"][:].data
    rng = np.random.default_rng(5)
    args = ["--crs", "EPSG:32611", "--bed-var", "elevation", "--bed-positive", "up",
            "--total-depth-var", "depth"]
    pts, cases = [], []
    for c in rng.choice(tri.shape[0], 10, replace=False):
        w = rng.dirichlet([2, 2, 2])
        X, Y = barycentric_point(x[tri[c]], y[tri[c]], w)
        k = int(rng.integers(0, depth.shape[0] - 1))
        pts += ["--at", f"{X:.6f},{Y:.6f},2000-01-01T00:00:00Z"]
        cases.append((tri[c], w, 0))
    info = mesh_json(cli, SD, *args, *pts)
    assert info["frames"] == 49
    for p, (nd, w, k) in zip(info["points"], cases):
        assert p["inside"] and p["rule"].startswith("barycentric"), p
        bed = -float(np.dot(w, elev[nd]))
        h = float(np.dot(w, depth[k, nd]))
        assert p["bed_depth_m"] == pytest.approx(bed, abs=1e-6)
        assert p["water_level_m"] == pytest.approx(h - bed, abs=1e-6)
        assert p["water_depth_m"] == pytest.approx(h, abs=1e-6)
        assert p["dry"] == (not h > 0)
    # Without the variable options the file gives no data ftsim can read: a named error (exit 2).
    r = cli("mesh", SD, "--crs", "EPSG:32611", "--at", "0,0", check=False)
    assert r.returncode == 2, r.stderr


def test_at_sf_bay_fvcom(cli):
    d = netCDF4.Dataset(SF)
    lon, lat = d["lon"][:].data - 360.0, d["lat"][:].data
    h, zeta = d["h"][:].data, d["zeta"][:].data
    nv = d["nv"][:].data.T - 1
    u, v = d["u"][:].data, d["v"][:].data
    siglev = d["siglev"][:].data
    # depth mean per element (siglev thickness-weighted), then element -> node mean.
    th = -np.diff(siglev, axis=0)  # (layers, node)
    the = th[:, nv].mean(axis=2)   # (layers, nele)
    the /= the.sum(axis=0)
    ue, ve = (u * the).sum(axis=1), (v * the).sum(axis=1)  # (time, nele)
    nn = lon.size
    cnt = np.bincount(nv.ravel(), minlength=nn)

    def to_nodes(fe):
        s = np.zeros(nn)
        for k in range(3):
            np.add.at(s, nv[:, k], fe)
        return s / cnt

    rng = np.random.default_rng(8)
    pts, cases = [], []
    for c in rng.choice(nv.shape[0], 6, replace=False):
        w = rng.dirichlet([2, 2, 2])
        pts += ["--at", f"{np.dot(w, lon[nv[c]]):.9f},{np.dot(w, lat[nv[c]]):.9f},"
                        "2024-05-23T03:00:00Z"]
        cases.append((nv[c], w))
    info = mesh_json(cli, SF, *pts)
    un, vn = to_nodes(ue[3]), to_nodes(ve[3])
    for p, (nd, w) in zip(info["points"], cases):
        assert p["inside"], p
        # lon/lat -> frame is not affine over a cell, but nearly (1e-7 relative over 1 km)
        assert p["bed_depth_m"] == pytest.approx(np.dot(w, h[nd]), abs=1e-3)
        assert p["water_level_m"] == pytest.approx(np.dot(w, zeta[3, nd]), abs=1e-4)
        assert p["current_east_ms"] == pytest.approx(np.dot(w, un[nd]), abs=1e-4)
        assert p["current_north_ms"] == pytest.approx(np.dot(w, vn[nd]), abs=1e-4)
        assert "sigma layers" in p["current_method"]


def test_at_mersey_selafin_and_its_date(cli):
    x, y, ikle, frames = read_selafin(MERSEY)
    # The file has no date: levels and currents need --reference-date; the bed does not.
    c = 1000
    w = np.array([0.2, 0.3, 0.5])
    X, Y = barycentric_point(x[ikle[c]], y[ikle[c]], w)
    info = mesh_json(cli, MERSEY, "--crs", "EPSG:27700", "--at", f"{X:.6f},{Y:.6f}")
    assert info["undated"] and "water_level_m" not in info["points"][0]
    assert "reference_date" in info["points"][0]["note"]
    assert any("12.42 h" in s for s in info["warnings"])  # 44,700 s between the 2 frames
    info = mesh_json(cli, MERSEY, "--crs", "EPSG:27700", "--reference-date",
                     "2020-01-01T00:00:00Z", "--at", f"{X:.6f},{Y:.6f},2020-01-01T12:25:00Z")
    p = info["points"][0]
    t, vals = frames[1]
    assert t == 44700.0
    nd = ikle[c]
    assert p["bed_depth_m"] == pytest.approx(-np.dot(w, frames[0][1]["BOTTOM"][nd]), abs=1e-3)
    assert p["water_level_m"] == pytest.approx(np.dot(w, vals["FREE SURFACE"][nd]), abs=1e-3)
    assert p["current_east_ms"] == pytest.approx(np.dot(w, vals["VELOCITY U"][nd]), abs=1e-4)
    assert p["current_north_ms"] == pytest.approx(np.dot(w, vals["VELOCITY V"][nd]), abs=1e-4)


@pytest.mark.parametrize("path,args", [
    (MERSEY_GEO, ["--crs", "EPSG:27700"]),
    (SERAFIND, ["--crs", "local", "--at-crs", "local"]),
])
def test_at_reads_the_other_selafin_files(cli, path, args):
    x, y, ikle, _ = read_selafin(path)
    X, Y = barycentric_point(x[ikle[7]], y[ikle[7]], np.array([1 / 3, 1 / 3, 1 / 3]))
    info = mesh_json(cli, path, *args, "--at", f"{X:.6f},{Y:.6f}")
    assert info["points"][0]["inside"]
    assert np.isfinite(info["points"][0]["bed_depth_m"])


def test_at_outside_and_bad_points(cli):
    info = mesh_json(cli, WS, "--at", "0,0")
    assert info["points"][0]["inside"] is False
    r = cli("mesh", WS, "--at", "1,2,3,4", check=False)
    assert r.returncode == 2 and "--at" in r.stderr
    r = cli("mesh", WS, "--crs", "EPSG:999999", check=False)
    assert r.returncode == 2 and "EPSG:999999" in r.stderr


def sf_layer_means(T):
    """Per rule, the SF Bay current per (time, node) computed here from the file's own siglev, h,
    zeta, u, v: per element the layers weighted by their overlap (in metres below the free surface)
    with [0, min(T, h + zeta)] (draft), the top layer (surface) or their thickness (depth_mean),
    then the mean over the node's elements."""
    d = netCDF4.Dataset(SF)
    h, zeta = d["h"][:].data.astype(float), d["zeta"][:].data.astype(float)
    nv = d["nv"][:].data.T - 1
    u, v = d["u"][:].data.astype(float), d["v"][:].data.astype(float)
    siglev = d["siglev"][:].data.astype(float)
    sig_e = siglev[:, nv].mean(axis=2)  # (levels, nele)
    nn, nt, nl = h.size, zeta.shape[0], u.shape[1]
    cnt = np.bincount(nv.ravel(), minlength=nn)

    def to_nodes(fe):
        s = np.zeros(nn)
        for k in range(3):
            np.add.at(s, nv[:, k], fe)
        return s / cnt

    out = {}
    for rule in ("draft", "surface", "depth_mean"):
        un, vn = np.zeros((nt, nn)), np.zeros((nt, nn))
        for k in range(nt):
            D = (h + zeta[k])[nv].mean(axis=1)  # water column per element (m)
            top, bot = -sig_e[:-1] * D, -sig_e[1:] * D  # layer bounds below the surface (m)
            if rule == "draft":
                w = np.clip(np.minimum(bot, np.minimum(T, D)) - np.maximum(top, 0.0), 0.0, None)
            elif rule == "surface":
                w = np.zeros((nl, nv.shape[0]))
                w[0] = 1.0
            else:
                w = bot - top
            w = w / w.sum(axis=0)
            un[k], vn[k] = to_nodes((u[k] * w).sum(axis=0)), to_nodes((v[k] * w).sum(axis=0))
        out[rule] = (un, vn)
    lon, lat = d["lon"][:].data.astype(float) - 360.0, d["lat"][:].data.astype(float)
    return lon, lat, out


def test_sf_bay_current_over_the_draft(cli):
    """issue 23: --current-depth draft (T = 12 m, the Q-Flex's) | surface | depth_mean at nodes of
    the SF Bay file against the numpy oracle, to 1e-9 relative; the rules differ as the data says."""
    T = 12.0
    lon, lat, ref = sf_layer_means(T)
    rng = np.random.default_rng(23)
    nodes = rng.choice(lon.size, 8, replace=False)
    frames = [0, 3, 7]
    pts = []
    for n in nodes:
        for k in frames:
            pts += ["--at", f"{float(lon[n])!r},{float(lat[n])!r},2024-05-23T0{k}:00:00Z"]
    for rule in ("draft", "surface", "depth_mean"):
        info = mesh_json(cli, SF, "--current-depth", rule, "--draft", T, *pts)
        assert f"current_depth={rule}" in info["current_method"], info["current_method"]
        un, vn = ref[rule]
        i = 0
        for n in nodes:
            for k in frames:
                p = info["points"][i]
                i += 1
                assert p["inside"], p
                assert p["current_east_ms"] == pytest.approx(un[k, n], rel=1e-9, abs=1e-10)
                assert p["current_north_ms"] == pytest.approx(vn[k, n], rel=1e-9, abs=1e-10)
    # --draft alone means the draft rule; neither: the depth mean (today's ftsim mesh output).
    assert "current_depth=draft" in mesh_json(cli, SF, "--draft", T)["current_method"]
    assert "current_depth=depth_mean" in mesh_json(cli, SF)["current_method"]
    # The data: over the top 12 m the current differs from the depth mean by up to 0.433 m/s
    # (node 20 1-based, h 36.7 m, 03:00: 0.146 against 0.573 m/s; only 40 of the 551 nodes are
    # deeper than 12 m, elsewhere the two are the same) and from the surface layer by more.
    spd = {r: np.hypot(*ref[r]) for r in ref}
    dv = np.hypot(ref["draft"][0] - ref["depth_mean"][0], ref["draft"][1] - ref["depth_mean"][1])
    ds = np.hypot(ref["draft"][0] - ref["surface"][0], ref["draft"][1] - ref["surface"][1])
    assert 0.43 < dv.max() < 0.44, dv.max()
    assert ds.max() > 0.05, ds.max()
    assert np.all(np.isfinite(spd["draft"]))
    # A draft deeper than every water column is the depth mean.
    deep = mesh_json(cli, SF, "--draft", 500, *pts[:6])["points"]
    shallow = mesh_json(cli, SF, "--current-depth", "depth_mean", *pts[:6])["points"]
    for a, b in zip(deep, shallow):
        assert a["current_east_ms"] == pytest.approx(b["current_east_ms"], rel=1e-12, abs=1e-14)


def test_current_depth_misspelt_and_missing_draft(cli):
    r = cli("mesh", SF, "--current-depth", "draught", "--draft", 12, check=False)
    assert r.returncode == 2 and "current_depth='draught'" in r.stderr and "draft" in r.stderr
    r = cli("mesh", SF, "--current-depth", "draft", check=False)
    assert r.returncode == 2 and "--draft" in r.stderr, r.stderr
    # A 2-D file: every rule is the same value, said in the method (not refused).
    info = mesh_json(cli, SD, "--crs", "EPSG:32611", "--bed-var", "elevation", "--bed-positive",
                     "up", "--total-depth-var", "depth", "--current-depth", "surface")
    if "current_method" in info:
        assert "2-D current" in info["current_method"]


def write_small_fvcom(path, wet_nodes, wet_cells):
    """Two triangles (4 nodes) near 37.8 N, 122.4 W, 2 frames, 2 sigma layers; u = 1 m/s in the
    top layer, 0.2 in the bottom one; the flags as given (time, node) / (time, nele)."""
    d = netCDF4.Dataset(path, "w")
    d.createDimension("node", 4)
    d.createDimension("nele", 2)
    d.createDimension("three", 3)
    d.createDimension("siglay", 2)
    d.createDimension("siglev", 3)
    d.createDimension("time", None)
    d.createDimension("DateStrLen", 26)
    lon = np.array([237.60, 237.61, 237.61, 237.60])
    lat = np.array([37.80, 37.80, 37.81, 37.81])
    d.createVariable("lon", "f4", ("node",))[:] = lon
    d.createVariable("lat", "f4", ("node",))[:] = lat
    d.createVariable("nv", "i4", ("three", "nele"))[:] = np.array([[1, 1], [2, 3], [3, 4]])
    d.createVariable("h", "f4", ("node",))[:] = np.array([20.0, 20.0, 20.0, 20.0])
    d.createVariable("siglev", "f4", ("siglev", "node"))[:] = np.array([[0.0] * 4, [-0.5] * 4,
                                                                        [-1.0] * 4])
    times = d.createVariable("Times", "S1", ("time", "DateStrLen"))
    for k, s in enumerate(["2024-05-23T00:00:00.000000", "2024-05-23T01:00:00.000000"]):
        times[k] = netCDF4.stringtochar(np.array([s], "S26"))
    d.createVariable("zeta", "f4", ("time", "node"))[:] = np.zeros((2, 4))
    u = np.zeros((2, 2, 2))
    u[:, 0, :], u[:, 1, :] = 1.0, 0.2
    d.createVariable("u", "f4", ("time", "siglay", "nele"))[:] = u
    d.createVariable("v", "f4", ("time", "siglay", "nele"))[:] = np.zeros((2, 2, 2))
    if wet_nodes is not None:
        d.createVariable("wet_nodes", "i4", ("time", "node"))[:] = wet_nodes
    if wet_cells is not None:
        d.createVariable("wet_cells", "i4", ("time", "nele"))[:] = wet_cells
    d.close()
    return lon.astype(np.float32).astype(float) - 360.0, lat.astype(np.float32).astype(float)


def test_fvcom_wet_dry_flags(cli, tmp_path):
    """The SF Bay file flags every node and cell wet in all 10 frames (checked here), so a small
    FVCOM file written here carries dry ones: in frame 1 node 3 (1-based 4) and element 2 are dry.
    A dry node has water depth 0 (`dry`: a ship grounds); a dry cell has no current."""
    d = netCDF4.Dataset(SF)
    assert d["wet_nodes"][:].min() == 1 and d["wet_cells"][:].min() == 1
    wn = np.array([[1, 1, 1, 1], [1, 1, 1, 0]])
    wc = np.array([[1, 1], [1, 0]])
    f = tmp_path / "small_fvcom.nc"
    lon, lat = write_small_fvcom(f, wn, wc)
    def at(n, k):
        return ["--at", f"{float(lon[n])!r},{float(lat[n])!r},2024-05-23T0{k}:00:00Z"]

    info = mesh_json(cli, f, "--draft", 5, *at(3, 0), *at(3, 1), *at(0, 1), *at(2, 1))
    p0, p1, q, r = info["points"]
    assert not p0["dry"] and p0["water_depth_m"] == pytest.approx(20.0, abs=1e-4)
    assert p1["dry"] and p1["water_depth_m"] == pytest.approx(0.0, abs=1e-4)
    # Over the draft (5 m of 20, all in the top layer): 1 m/s where wet; node 4 sits only on the
    # dry element 2: no current; node 1 (element 1 wet) keeps it.
    assert p0["current_east_ms"] == pytest.approx(1.0, abs=1e-6)
    assert p1["current_east_ms"] == pytest.approx(0.0, abs=1e-12)
    assert q["current_east_ms"] == pytest.approx(1.0, abs=1e-6) and not q["dry"]
    # Node 3 (1-based) touches both elements: the mean over its wet ones (element 1).
    assert r["current_east_ms"] == pytest.approx(1.0, abs=1e-6)
    assert "wet/dry flags read (1 dry node-frames" in info["current_method"]
    assert "; 1 dry cell-frames" in info["current_method"]
    # wet_cells alone: a node is dry when all its elements are (FVCOM's rule).
    lon, lat = write_small_fvcom(f, None, wc)
    info = mesh_json(cli, f, "--current-depth", "depth_mean", *at(3, 1), *at(2, 1))
    assert info["points"][0]["dry"] and not info["points"][1]["dry"]
    assert info["points"][1]["current_east_ms"] == pytest.approx(0.6, abs=1e-6)
