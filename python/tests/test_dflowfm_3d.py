"""D-Flow FM 3-D map output (issue 23 item 5): sigma layers of mesh2d_ucx/ucy (time, face,
layer), and the current given as speed and direction (mesh2d_ucmag, mesh2d_ucdir).

Small D-Flow FM style map files are written here with netCDF4 (2 x 2 quads, 10 m cells, metric
coordinates, 3 hourly frames, 4 sigma layers of unequal thickness given bed first as D-Flow FM
writes them) and `ftsim mesh --at` is checked against numpy: each face's value is a tile (the
finite-volume cell value), linear in time; the layers combined by the rule of `current_depth`
(depth_mean: by thickness; surface: the top layer; draft T: by the overlap of each layer with
[0, T] below the free surface, the water depth s1 - bl of the face and frame)."""
import datetime
import json

import netCDF4
import numpy as np
import pytest

INTERFACES = np.array([-1.0, -0.6, -0.3, -0.1, 0.0])  # bed first
NL = 4
T0 = 1_700_000_000  # s since 1970 (2023-11-14T22:13:20Z)


def field(k, face, layer):
    """East and north (m/s) in the file's layer `layer` (0 = at the bed) of a face and frame."""
    e = 0.1 * (1 + face) + 0.05 * layer + 0.01 * k
    n = -0.2 + 0.03 * face - 0.04 * layer + 0.02 * k
    return e, n


def write_map(path, speed_direction=False, direction_name="sea_water_velocity_to_direction",
              z_layers=False):
    d = netCDF4.Dataset(path, "w")
    d.createDimension("mesh2d_nNodes", 9)
    d.createDimension("mesh2d_nFaces", 4)
    d.createDimension("mesh2d_nMax_face_nodes", 4)
    d.createDimension("mesh2d_nLayers", NL)
    d.createDimension("mesh2d_nInterfaces", NL + 1)
    d.createDimension("time", None)
    topo = d.createVariable("mesh2d", "i4")
    topo.cf_role = "mesh_topology"
    topo.topology_dimension = 2
    topo.node_coordinates = "mesh2d_node_x mesh2d_node_y"
    topo.face_node_connectivity = "mesh2d_face_nodes"
    topo.face_dimension = "mesh2d_nFaces"
    xs, ys = np.meshgrid([0.0, 10.0, 20.0], [0.0, 10.0, 20.0])
    d.createVariable("mesh2d_node_x", "f8", ("mesh2d_nNodes",))[:] = xs.ravel()
    d.createVariable("mesh2d_node_y", "f8", ("mesh2d_nNodes",))[:] = ys.ravel()
    faces = [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]]
    fn = d.createVariable("mesh2d_face_nodes", "i4", ("mesh2d_nFaces", "mesh2d_nMax_face_nodes"))
    fn.start_index = 0
    fn[:] = np.array(faces)
    bl = d.createVariable("mesh2d_flowelem_bl", "f8", ("mesh2d_nFaces",))
    bl.location = "face"
    bl.positive = "up"
    bl[:] = np.array([-12.0, -15.0, -9.0, -20.0])
    t = d.createVariable("time", "f8", ("time",))
    t.units = "seconds since 1970-01-01 00:00:00"
    t[:] = T0 + 3600.0 * np.arange(3)
    s1 = d.createVariable("mesh2d_s1", "f8", ("time", "mesh2d_nFaces"))
    s1.location = "face"
    s1[:] = np.array([[0.5, 0.4, 0.3, 0.2], [1.0, 0.9, 0.8, 0.7], [-0.5, -0.4, -0.3, -0.2]])
    if z_layers:
        zi = d.createVariable("mesh2d_interface_z", "f8", ("mesh2d_nInterfaces",))
        zi.standard_name = "altitude"
        zi[:] = np.array([-20.0, -10.0, -5.0, -2.0, 0.0])
    else:
        si = d.createVariable("mesh2d_interface_sigma", "f8", ("mesh2d_nInterfaces",))
        si.standard_name = "ocean_sigma_coordinate"
        si[:] = INTERFACES
    e = np.zeros((3, 4, NL))
    n = np.zeros((3, 4, NL))
    for k in range(3):
        for f in range(4):
            for layer in range(NL):
                e[k, f, layer], n[k, f, layer] = field(k, f, layer)
    dims = ("time", "mesh2d_nFaces", "mesh2d_nLayers")
    if speed_direction:
        mag = d.createVariable("mesh2d_ucmag", "f8", dims)
        mag.location = "face"
        mag[:] = np.hypot(e, n)
        ucdir = d.createVariable("mesh2d_ucdir", "f8", dims)
        ucdir.location = "face"
        ucdir.units = "degree"
        if direction_name:
            ucdir.standard_name = direction_name
        to = np.degrees(np.arctan2(e, n)) % 360.0  # clockwise from north, towards
        ucdir[:] = to if direction_name != "sea_water_velocity_from_direction" else (to + 180) % 360
    else:
        for name, val in (("mesh2d_ucx", e), ("mesh2d_ucy", n)):
            v = d.createVariable(name, "f8", dims)
            v.location = "face"
            v[:] = val
    d.close()


def expected(face, k, rule, draft=None):
    """numpy: the layers top first with their sigma thicknesses; the draft's overlap in metres."""
    sig_top = INTERFACES[::-1]  # 0 .. -1
    bl = [-12.0, -15.0, -9.0, -20.0][face]
    s1 = [[0.5, 0.4, 0.3, 0.2], [1.0, 0.9, 0.8, 0.7], [-0.5, -0.4, -0.3, -0.2]][k][face]
    depth = s1 - bl
    w = np.zeros(NL)
    for lt in range(NL):
        top, bot = -sig_top[lt] * depth, -sig_top[lt + 1] * depth  # m below the surface
        if rule == "depth_mean":
            w[lt] = bot - top
        elif rule == "surface":
            w[lt] = 1.0 if lt == 0 else 0.0
        else:
            w[lt] = max(0.0, min(bot, min(draft, depth)) - max(top, 0.0))
    w /= w.sum()
    e = sum(w[lt] * field(k, face, NL - 1 - lt)[0] for lt in range(NL))
    n = sum(w[lt] * field(k, face, NL - 1 - lt)[1] for lt in range(NL))
    return e, n


CENTRES = [(5.0, 5.0), (15.0, 5.0), (5.0, 15.0), (15.0, 15.0)]  # x east, y north of each face


def sample(cli, path, *args, times=(0.0, 1800.0, 7200.0)):
    pts = []
    for x, y in CENTRES:
        for t in times:
            when = datetime.datetime.fromtimestamp(T0 + t, datetime.timezone.utc)
            pts += ["--at", f"{x},{y},{when:%Y-%m-%dT%H:%M:%SZ}"]
    p = cli("mesh", path, "--crs", "local", "--at-crs", "local", *args, *pts, "--json")
    return json.loads(p.stdout)


@pytest.mark.parametrize("rule,extra", [("depth_mean", []), ("surface", []),
                                        ("draft", ["--draft", "6"])])
def test_sigma_layers_by_the_current_depth_rule(cli, tmp_path, rule, extra):
    f = tmp_path / "map3d.nc"
    write_map(f)
    info = sample(cli, f, "--current-depth", rule, *extra)
    assert "4 sigma layers" in info["current_method"] and rule in info["current_method"]
    k_of = {0.0: (0, 0.0), 1800.0: (0, 0.5), 7200.0: (2, 0.0)}
    for i, p in enumerate(info["points"]):
        face, t = divmod(i, 3)
        k, w = k_of[(0.0, 1800.0, 7200.0)[t]]
        draft = 6.0 if rule == "draft" else None
        e0, n0 = expected(face, k, rule, draft)
        e1, n1 = expected(face, min(k + 1, 2), rule, draft)
        assert p["inside"], p
        assert p["current_east_ms"] == pytest.approx(e0 + w * (e1 - e0), abs=1e-9), (rule, i)
        assert p["current_north_ms"] == pytest.approx(n0 + w * (n1 - n0), abs=1e-9), (rule, i)


@pytest.mark.parametrize("name", ["sea_water_velocity_to_direction",
                                  "sea_water_velocity_from_direction"])
def test_speed_and_direction_give_the_components(cli, tmp_path, name):
    comp, magdir = tmp_path / "uv.nc", tmp_path / "magdir.nc"
    write_map(comp)
    write_map(magdir, speed_direction=True, direction_name=name)
    a = sample(cli, comp, "--current-depth", "depth_mean")
    b = sample(cli, magdir, "--current-depth", "depth_mean")
    assert "speed mesh2d_ucmag and direction mesh2d_ucdir" in b["current_method"]
    for p, q in zip(a["points"], b["points"]):
        assert q["current_east_ms"] == pytest.approx(p["current_east_ms"], abs=1e-9)
        assert q["current_north_ms"] == pytest.approx(p["current_north_ms"], abs=1e-9)


def test_a_direction_without_its_convention_is_refused_and_the_option_gives_it(cli, tmp_path):
    f = tmp_path / "magdir_nameless.nc"
    write_map(f, speed_direction=True, direction_name="")
    r = cli("mesh", f, "--crs", "local", "--at-crs", "local", "--at", "5,5", check=False)
    assert r.returncode == 2 and "direction_convention" in r.stderr, r.stderr
    ref = tmp_path / "uv.nc"
    write_map(ref)
    a = sample(cli, ref, "--current-depth", "depth_mean")
    b = sample(cli, f, "--current-depth", "depth_mean", "--direction-convention", "to")
    for p, q in zip(a["points"], b["points"]):
        assert q["current_east_ms"] == pytest.approx(p["current_east_ms"], abs=1e-9)


def test_z_layers_are_refused_by_name(cli, tmp_path):
    f = tmp_path / "map3d_z.nc"
    write_map(f, z_layers=True)
    r = cli("mesh", f, "--crs", "local", "--at-crs", "local", "--at", "5,5", check=False)
    assert r.returncode == 2 and "mesh2d_interface_z" in r.stderr and "mesh2d_ucxa" in r.stderr, \
        r.stderr
