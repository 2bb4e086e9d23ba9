"""Waterway meshes from Python: a mesh file read once (`ftsim.Environment`) and sampled at points
as `ftsim mesh FILE --at X,Y[,TIME] --at-crs CRS --json` samples them: the same library call
(environment/mesh_sample.hpp, python/src/mesh.cpp), the CLI's JSON key names."""
from __future__ import annotations

import datetime as _dt
import json
import math
import numbers
import os
from typing import Any, Optional, Union

from . import _native
from ._docs import PARAMS, doc
from ._errors import in_python_terms

PathLike = Union[str, "os.PathLike[str]"]

#: The keys of `Environment.sample` (those of a point of `ftsim mesh --json`); a key the point
#: has no value for (outside the mesh, no such data in the file, undated frames) is None.
SAMPLE_KEYS = (
    "inside", "x_north_m", "y_east_m", "crs", "crs_operation", "cell", "cell_nodes", "rule",
    "time", "bed_depth_m", "bed_rule", "water_level_m", "water_depth_m", "dry",
    "current_north_ms", "current_east_ms", "current_speed_ms", "current_method", "note",
)

PARAMS.update({
    "path": ("path", "A mesh file: UGRID / D-Flow FM NetCDF, FVCOM NetCDF or TELEMAC SELAFIN "
                     "(docs/environment.md, 'Meshes')."),
    "format": ("str", "'auto', 'dflowfm_net', 'ugrid', 'fvcom' or 'selafin'."),
    "bed_variable": ("str, optional", "UGRID: the bed level or depth variable."),
    "bed_positive": ("{'up', 'down'}, optional", "UGRID: the bed variable is positive up "
                                                 "(a level) or down (a depth)."),
    "level_variable": ("str, optional", "UGRID: the water level variable."),
    "total_depth_variable": ("str, optional",
                             "UGRID: the total water depth variable (level = depth - bed)."),
    "u_variable": ("str, optional", "UGRID: the east velocity variable."),
    "v_variable": ("str, optional", "UGRID: the north velocity variable."),
    "bedlevtype": ("int, optional", "D-Flow FM BedlevType (1, 3, 4, 5, 6)."),
    "reference_date": ("str, optional",
                       "SELAFIN: the UTC time of the file's time 0 when it has no date."),
    "current_depth": ("{'draft', 'surface', 'depth_mean'}, optional",
                      "Layered files: the current over the draft (needs draft), the top layer or "
                      "the depth mean. Default: 'draft' with a draft, else 'depth_mean'."),
    "draft": ("float, optional", "The ship's draft T (m) for current_depth 'draft'."),
    "start_time": ("str or datetime, optional",
                   "UTC time of t = 0 (as a scenario's start_time): a number t is seconds after "
                   "it."),
    "x": ("float", "The point's x in crs (easting or longitude)."),
    "y": ("float", "The point's y in crs (northing or latitude)."),
})
_ORIGIN = ("(float, float), optional",
           "The local frame's origin (lat, lon in degrees). Default: the nodes' centroid.")
_CRS_FILE = ("str, optional", "The CRS of the file's coordinates when it states none (e.g. "
             "'EPSG:27700'; 'local': metres, x east, y north).")
_CRS_POINT = ("str, optional", "The CRS of x, y, in GIS order ('EPSG:4326': lon, lat; 'local': "
              "the frame's metres, x east, y north). Default: the file's CRS.")
_T = ("float, str, datetime or None",
      "The time: UTC text ('2024-05-23T03:00:00Z'), a timezone-aware datetime, or seconds after "
      "start_time (an undated file: the file's seconds). None: the file's first frame.")

_RETURNS = (
    "dict\n    The keys of Environment.SAMPLE_KEYS (a point of `ftsim mesh --json`), SI: inside "
    "(bool), x_north_m / y_east_m (the point in ftsim's frame), bed_depth_m (below the datum, + "
    "down), water_level_m (above it), water_depth_m, dry (water depth <= 0), current_north_ms / "
    "current_east_ms / current_speed_ms (flowing towards; the file's v / u) with current_method, "
    "the cell and its interpolation rule; None where the point has no value (outside the mesh: "
    "only inside, the position and the CRS).")


def _number(v: Any, what: str) -> float:
    if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(float(v)):
        raise _native.InputError(f"{what} must be a finite number, got {v!r}")
    return float(v)


def _text(v: Any, what: str) -> str:
    if v is None:
        return ""
    if not isinstance(v, str):
        raise _native.InputError(f"{what} must be a string, got {v!r}")
    return v


def _utc(v: Any, what: str) -> float:
    """UTC s since 1970 of UTC text or an aware datetime."""
    if isinstance(v, str):
        return _native.parse_utc(v, what)
    if isinstance(v, _dt.datetime):
        if v.tzinfo is None or v.utcoffset() is None:
            raise _native.InputError(f"{what}: the datetime {v!r} has no time zone (give tzinfo, "
                                     "e.g. datetime.timezone.utc)")
        return v.timestamp()
    raise _native.InputError(f"{what} must be UTC text (2024-05-23T03:00:00Z) or a datetime, "
                             f"got {v!r}")


class Environment:
    """A waterway mesh file read once into ftsim's local frame (x north, y east, m), sampled at
    points as `ftsim mesh FILE --at X,Y[,TIME] --json` samples them (the same library code).

    Attributes: `file`, `format`, `crs`, `crs_operation` (the PROJ operations that placed the
    nodes), `frame_origin` ((lat, lon) deg), `nodes`, `cells`, `times` (of the frames: UTC s
    since 1970, or the file's seconds when `undated`), `warnings`, `start_time` (UTC s since
    1970, or None).
    """

    SAMPLE_KEYS = SAMPLE_KEYS

    @in_python_terms
    @doc(crs=_CRS_FILE, origin=_ORIGIN)
    def __init__(self, path: PathLike, *, crs: Optional[str] = None, format: str = "auto",
                 origin: Optional[tuple[float, float]] = None,
                 bed_variable: Optional[str] = None, bed_positive: Optional[str] = None,
                 level_variable: Optional[str] = None,
                 total_depth_variable: Optional[str] = None, u_variable: Optional[str] = None,
                 v_variable: Optional[str] = None, bedlevtype: Optional[int] = None,
                 reference_date: Optional[str] = None, current_depth: Optional[str] = None,
                 draft: Optional[float] = None,
                 start_time: Optional[Union[str, _dt.datetime]] = None):
        """Read a mesh file (as `ftsim mesh FILE` with the same options)."""
        o = _native.MeshReadOptions()
        o.format = _text(format, "format") or "auto"
        o.crs = _text(crs, "crs")
        for k, v in (("bed_variable", bed_variable), ("bed_positive", bed_positive),
                     ("level_variable", level_variable),
                     ("total_depth_variable", total_depth_variable),
                     ("u_variable", u_variable), ("v_variable", v_variable)):
            setattr(o, k, _text(v, k))
        if bedlevtype is not None:
            if isinstance(bedlevtype, bool) or not isinstance(bedlevtype, numbers.Integral):
                raise _native.InputError(f"bedlevtype must be an integer, got {bedlevtype!r}")
            o.bedlevtype = int(bedlevtype)
        if draft is not None:
            o.draft = _number(draft, "draft")
            if not o.draft > 0:
                raise _native.InputError(f"draft must be > 0 (m), got {draft!r}")
        org = None
        if origin is not None:
            try:
                lat, lon = origin
            except (TypeError, ValueError):
                raise _native.InputError(f"origin must be (lat, lon) in degrees, got {origin!r}") \
                    from None
            org = (_number(lat, "origin latitude"), _number(lon, "origin longitude"))
            if not (-90 <= org[0] <= 90 and -180 <= org[1] <= 360):
                raise _native.InputError(f"origin (lat, lon) out of range: {origin!r}")
        self._m = _native.open_mesh(os.fspath(path), o, _text(current_depth, "current_depth"),
                                    org, reference_date)
        self.start_time: Optional[float] = None
        if start_time is not None:
            if self._m.undated:
                raise _native.InputError("start_time: the file has no date (give reference_date, "
                                         "the UTC time of its time 0)")
            self.start_time = _utc(start_time, "start_time")

    file = property(lambda self: self._m.file)
    format = property(lambda self: self._m.format)
    crs = property(lambda self: self._m.crs)
    crs_operation = property(lambda self: self._m.crs_operation)
    frame_origin = property(lambda self: self._m.frame_origin)
    nodes = property(lambda self: self._m.nodes)
    cells = property(lambda self: self._m.cells)
    times = property(lambda self: self._m.times)
    undated = property(lambda self: self._m.undated)
    warnings = property(lambda self: self._m.warnings)

    def __repr__(self) -> str:
        return (f"Environment('{self.file}': {self.format}, {self.nodes} nodes, "
                f"{len(self.times)} frames, CRS {self.crs})")

    @in_python_terms
    @doc(crs=_CRS_POINT, t=_T, returns_=_RETURNS)
    def sample(self, x: float, y: float, t: Any = None, crs: Optional[str] = None) -> dict:
        """The water at one point: bed depth, water level, water depth, dry flag and current
        (with the method), inside / outside the mesh (outside is not an error)."""
        x, y = _number(x, "x"), _number(y, "y")
        t_abs, t_text = self._time(t)
        j = json.loads(self._m.sample(x, y, t_abs, t_text, _text(crs, "crs")))
        out: dict[str, Any] = dict.fromkeys(SAMPLE_KEYS)
        out.update(j)
        return out

    def _time(self, t: Any) -> tuple[Optional[float], Optional[str]]:
        if t is None:
            return None, None
        if isinstance(t, str):
            return None, t
        if isinstance(t, _dt.datetime):
            if self.undated:
                raise _native.InputError("t: the file has no date: t is its seconds (or give "
                                         "reference_date)")
            return _utc(t, "t"), None
        t = _number(t, "t")
        if self.undated:
            return t, None
        if self.start_time is None:
            raise _native.InputError("t: a number is seconds after start_time, and none was "
                                     "given; give start_time= or t as UTC text / a datetime")
        return self.start_time + t, None
