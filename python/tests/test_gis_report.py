"""GIS layers and the study report (issue 26 items 5 and 6, docs/gis.md), checked with independent
tools: GDAL's own `ogrinfo` (Debian gdal-bin) reads the GeoPackage and the GeoJSON back (CRS,
layers, feature counts, attribute ranges), pyproj (python/requirements.txt) recomputes the
WGS 84 and RD New coordinates of track points from the local frame, and headless Chromium (Debian
chromium) loads report.html: its DOM has every section, one table row per case, and no console
error; the screenshot is kept in $FTSIM_ARTIFACTS (ctest: build/test_artifacts/).

The study: four departures of the first 900 s of the Western Scheldt transit
(tests/data/gis/western_scheldt_short_study.xml, about 12 s on two threads)."""
import csv
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pyproj
import pytest

ROOT = Path(__file__).resolve().parents[2]
STUDY = "tests/data/gis/western_scheldt_short_study.xml"
SETUP = "run tools/setup.sh (it installs the Debian packages gdal-bin and chromium)"


def tool(name):
    exe = shutil.which(name)
    assert exe, f"{name} is not installed: {SETUP}"
    return exe


def ogrinfo(*args):
    p = subprocess.run([tool("ogrinfo"), "-ro", *map(str, args)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def layers_of(path):
    """{layer: (feature count, summary text)} from `ogrinfo -so -al`."""
    out = ogrinfo("-so", "-al", path)
    res = {}
    for block in out.split("Layer name: ")[1:]:
        name = block.split("\n", 1)[0].strip()
        count = int(re.search(r"Feature Count: (\d+)", block).group(1))
        res[name] = (count, block)
    return res


def epsg_of(block):
    """The CRS's EPSG code: the last top-level ID["EPSG",N] of the WKT (or the AUTHORITY)."""
    ids = re.findall(r'ID\["EPSG",(\d+)\]\]\s*$', block, re.M)
    if not ids:
        ids = re.findall(r'(?:ID|AUTHORITY)\["EPSG",\s*"?(\d+)"?\]', block)
    return int(ids[-1])


def trajectory(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def frame(summary):
    g = summary["geo"]
    return pyproj.CRS.from_proj4(
        f"+proj=tmerc +lat_0={g['frame_origin_lat_deg']:.10f} +lon_0={g['frame_origin_lon_deg']:.10f} "
        "+k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m")


@pytest.fixture(scope="module")
def study(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("gis") / "study"
    p = cli("study", STUDY, "--out", out, "--jobs", "2", "--quiet", "--report")
    assert "report in" in p.stdout, p.stdout
    return out


def test_geopackage_layers_crs_and_counts(study):
    gpkg = study / "report" / "western_scheldt_short_study.gpkg"
    layers = layers_of(gpkg)
    names = ["track", "track_points", "events", "planned_track", "route_stats"]
    assert set(layers) == set(names) | {n + "_wgs84" for n in names}
    for n in names:
        assert epsg_of(layers[n][1]) == 28992, n  # RD New, the Western Scheldt mesh's CRS
        assert epsg_of(layers[n + "_wgs84"][1]) == 4326, n
        assert layers[n][0] == layers[n + "_wgs84"][0], n
    rows = [trajectory(study / f"c000{k}" / "trajectory.csv") for k in range(4)]
    assert layers["track"][0] == 4
    assert layers["track_points"][0] == sum(len(r) for r in rows)
    assert layers["planned_track"][0] == 1
    with open(study / "stats" / "along_route_ukc.csv") as f:
        assert layers["route_stats"][0] == len(f.readlines()) - 1
    # Events: every case has its minimum-UKC point; no grounding or bank contact in 900 s.
    assert layers["events"][0] == 4
    for attr in ("time_s", "ukc_m", "cross_track_error_m", "speed_kn", "heading_deg", "rudder_deg"):
        assert re.search(rf"^{attr}: Real", layers["track_points"][1], re.M), attr


def test_attribute_ranges_match_the_trajectories(study):
    gpkg = study / "report" / "western_scheldt_short_study.gpkg"
    out = ogrinfo("-q", "-sql", "SELECT MIN(ukc_m) AS a, MAX(ukc_m) AS b, MIN(speed_kn) AS c, "
                  "MAX(speed_kn) AS d, MAX(ABS(cross_track_error_m)) AS e, MIN(time_s) AS f, "
                  "MAX(time_s) AS g FROM track_points", gpkg)
    got = {k: float(v) for k, v in re.findall(r"^\s+(\w) \(Real\) = (\S+)", out, re.M)}
    rows = [r for k in range(4) for r in trajectory(study / f"c000{k}" / "trajectory.csv")]
    ukc = [min(float(r["ukc [m]"]), float(r["ukc_bow [m]"]), float(r["ukc_stern [m]"])) for r in rows]
    speed = [float(r["speed [kn]"]) for r in rows]
    xte = [abs(float(r["cross_track [m]"])) for r in rows]
    assert got["a"] == pytest.approx(min(ukc), rel=1e-12)
    assert got["b"] == pytest.approx(max(ukc), rel=1e-12)
    assert got["c"] == pytest.approx(min(speed), rel=1e-12)
    assert got["d"] == pytest.approx(max(speed), rel=1e-12)
    assert got["e"] == pytest.approx(max(xte), rel=1e-12)
    assert (got["f"], got["g"]) == (0.0, 900.0)
    # Physically: a 12 kn transit with water under the keel all the way (the whole transit's
    # minimum is 0.6 m at the Bath sill; here the first 5.5 km near Vlissingen).
    assert 0 < got["a"] < got["b"] and 10 < got["c"] < got["d"] < 13


def test_coordinates_against_pyproj(study):
    summary = json.loads((study / "c0002" / "summary.json").read_text())
    rows = trajectory(study / "c0002" / "trajectory.csv")
    local = frame(summary)
    to_wgs = pyproj.Transformer.from_crs(local, "EPSG:4326", always_xy=True)
    to_rd = pyproj.Transformer.from_crs("EPSG:4326", "EPSG:28992", always_xy=True)
    gj = json.loads((study / "report" / "track_points.geojson").read_text())
    assert gj["type"] == "FeatureCollection" and "crs" not in gj  # RFC 7946: WGS 84 implied
    feats = [f for f in gj["features"] if f["properties"]["case"] == "c0002"]
    assert len(feats) == len(rows)
    gpkg = study / "report" / "western_scheldt_short_study.gpkg"
    for i in (0, 17, 45, len(rows) - 1):
        north, east = float(rows[i]["x [m]"]), float(rows[i]["y [m]"])
        lon, lat = to_wgs.transform(east, north)
        glon, glat = feats[i]["geometry"]["coordinates"]
        assert feats[i]["properties"]["time_s"] == float(rows[i]["time [s]"])
        assert abs(glon - lon) < 2e-7 and abs(glat - lat) < 2e-7  # RFC 7946's 7 decimals: 1 cm
        rx, ry = to_rd.transform(lon, lat)
        out = ogrinfo("-q", "-where", f"\"case\" = 'c0002' AND time_s = {rows[i]['time [s]']}",
                      gpkg, "track_points")
        px, py = map(float, re.search(r"POINT \(([-\d.e]+) ([-\d.e]+)\)", out).groups())
        assert abs(px - rx) < 1.0 and abs(py - ry) < 1.0  # issue 23's 1 m: datum shift choice
        # and near Vlissingen (RD New x ~ 30 km, y ~ 385 km)
        assert 20e3 < px < 50e3 and 375e3 < py < 400e3


def test_export_of_a_run_folder_and_of_a_local_frame(cli, tmp_path):
    run = tmp_path / "run"
    cli("run", "tests/data/gis/western_scheldt_short.xml", "--out", run, "--duration", "120")
    cli("export", run, "--out", tmp_path / "gis", "--format", "geojson")
    files = sorted(p.name for p in (tmp_path / "gis").iterdir())
    assert files == [".ftsim-output", "events.geojson", "planned_track.geojson",
                     "track.geojson", "track_points.geojson"]
    layers = layers_of(tmp_path / "gis" / "track_points.geojson")
    assert layers["track_points"][0] == len(trajectory(run / "trajectory.csv"))
    assert epsg_of(layers["track_points"][1]) == 4326
    # A scenario in a local frame only (an analytic channel): no coordinates on the earth.
    local = tmp_path / "local"
    cli("run", "config/scenarios/default.xml", "--out", local, "--duration", "60")
    p = cli("export", local, "--out", tmp_path / "nogis", check=False)
    assert p.returncode == 2, p.stderr
    assert "has no geographic CRS" in p.stderr
    assert not (tmp_path / "nogis").exists()


def test_report_in_headless_chromium(study, tmp_path):
    page = study / "report" / "report.html"
    html = page.read_text()
    # Self-contained: nothing is fetched (no src/href to anything; the only URL is the SVG
    # namespace).
    assert not re.search(r"(src|href)\s*=", html)
    assert set(re.findall(r"https?://[^\s\"']+", html)) == {"http://www.w3.org/2000/svg"}
    chromium = tool("chromium")
    base = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            f"--user-data-dir={tmp_path / 'profile'}", "--enable-logging=stderr", "--v=0"]
    p = subprocess.run(base + ["--dump-dom", page.as_uri()], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    dom = p.stdout
    assert "Uncaught" not in p.stderr and "ERROR:CONSOLE" not in p.stderr, p.stderr
    for id_ in ("track", "track-map", "along-route", "along-ukc", "along-cross-track", "windows",
                "windows-timeline", "cases", "case-table", "kpis", "kpi-min-ukc", "kpi-max-xte",
                "kpi-max-rudder"):
        assert f'id="{id_}"' in dom, id_
    with open(study / "cases.csv") as f:
        n_cases = len(f.readlines()) - 1
    assert n_cases == 4
    assert dom.count('class="case-row"') == n_cases
    assert dom.count('class="case-track"') == 4
    assert dom.count('class="planned-track"') == 1
    assert dom.count("departure admissible") + dom.count("departure inadmissible") == 4
    # One window, 05:00-08:00 (all four): its bar on the timeline and its line in the list.
    assert dom.count('<rect class="window"') == 1 and dom.count('<li class="window">') == 1
    assert dom.count('class="event event-min_ukc"') == 4
    assert dom.count('class="median"') == 2  # UKC and cross-track bands
    art = Path(os.environ.get("FTSIM_ARTIFACTS", tmp_path))
    art.mkdir(parents=True, exist_ok=True)
    shot = art / "study_report.png"
    if shot.exists():
        shot.unlink()
    p = subprocess.run(base + [f"--screenshot={shot}", "--window-size=1200,2600",
                               "--hide-scrollbars", page.as_uri()],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "Uncaught" not in p.stderr and "ERROR:CONSOLE" not in p.stderr, p.stderr
    png = shot.read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20000
