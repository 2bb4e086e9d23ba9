#include "gis_export.hpp"

#include <cpl_string.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/output_error.hpp"
#include "ftsim/core/shared_library.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim::cli {

namespace {

// libgdal (and its ~100 libraries) is opened by the first export, not at program start
// (core/shared_library.hpp, issue 9). Calls are written (name)(...): no argument-dependent lookup
// of the global declarations.
const SharedLibrary& gdal() {
  static const SharedLibrary lib(FTSIM_GDAL_LIBRARY, "GDAL (Debian libgdal32; tools/setup.sh)");
  return lib;
}
FTSIM_LAZY_FUNCTION(gdal(), GDALAllRegister)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetDriverByName)
FTSIM_LAZY_FUNCTION(gdal(), GDALCreate)
FTSIM_LAZY_FUNCTION(gdal(), GDALClose)
FTSIM_LAZY_FUNCTION(gdal(), GDALDatasetCreateLayer)
FTSIM_LAZY_FUNCTION(gdal(), GDALDatasetStartTransaction)
FTSIM_LAZY_FUNCTION(gdal(), GDALDatasetCommitTransaction)
FTSIM_LAZY_FUNCTION(gdal(), CPLGetLastErrorMsg)
FTSIM_LAZY_FUNCTION(gdal(), CPLSetErrorHandler)
FTSIM_LAZY_FUNCTION(gdal(), CPLErrorReset)
FTSIM_LAZY_FUNCTION(gdal(), CPLGetLastErrorType)
FTSIM_LAZY_FUNCTION(gdal(), CSLSetNameValue)
FTSIM_LAZY_FUNCTION(gdal(), CSLDestroy)
FTSIM_LAZY_FUNCTION(gdal(), OSRNewSpatialReference)
FTSIM_LAZY_FUNCTION(gdal(), OSRSetFromUserInput)
FTSIM_LAZY_FUNCTION(gdal(), OSRSetAxisMappingStrategy)
FTSIM_LAZY_FUNCTION(gdal(), OSRRelease)
FTSIM_LAZY_FUNCTION(gdal(), OGR_Fld_Create)
FTSIM_LAZY_FUNCTION(gdal(), OGR_Fld_Destroy)
FTSIM_LAZY_FUNCTION(gdal(), OGR_L_CreateField)
FTSIM_LAZY_FUNCTION(gdal(), OGR_L_GetLayerDefn)
FTSIM_LAZY_FUNCTION(gdal(), OGR_L_CreateFeature)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_Create)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_Destroy)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_SetFieldDouble)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_SetFieldString)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_SetFieldInteger)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_SetFieldNull)
FTSIM_LAZY_FUNCTION(gdal(), OGR_F_SetGeometryDirectly)
FTSIM_LAZY_FUNCTION(gdal(), OGR_G_CreateGeometry)
FTSIM_LAZY_FUNCTION(gdal(), OGR_G_AddPoint_2D)
FTSIM_LAZY_FUNCTION(gdal(), OGR_G_SetPoint_2D)

/// One attribute value: a number (NaN: null), an integer or a text.
struct Value {
  enum Kind { number, integer, text } kind = number;
  double d = 0;
  int i = 0;
  std::string s;
  Value(double v) : d(v) {}                              // NOLINT
  Value(int v) : kind(integer), i(v) {}                  // NOLINT
  Value(std::string v) : kind(text), s(std::move(v)) {}  // NOLINT
  Value(const char* v) : kind(text), s(v) {}             // NOLINT
};

struct Field {
  std::string name;
  OGRFieldType type;
};

/// A feature: geometry in the local frame (north, east; one point for a Point) and attributes.
struct Feature {
  std::vector<double> north, east;
  std::vector<Value> values;
};

struct Layer {
  std::string name;
  OGRwkbGeometryType geom;
  std::vector<Field> fields;
  std::vector<Feature> features;
};

class Srs {
 public:
  explicit Srs(const std::string& crs) : h_((OSRNewSpatialReference)(nullptr)) {
    if ((OSRSetFromUserInput)(h_, crs.c_str()) != OGRERR_NONE) {
      (OSRRelease)(h_);
      throw InputError("GDAL cannot resolve the CRS '" + crs + "' of the waterway");
    }
    (OSRSetAxisMappingStrategy)(h_, OAMS_TRADITIONAL_GIS_ORDER);  // lon/lat, easting/northing
  }
  ~Srs() { (OSRRelease)(h_); }
  Srs(const Srs&) = delete;
  Srs& operator=(const Srs&) = delete;
  OGRSpatialReferenceH get() const { return h_; }

 private:
  OGRSpatialReferenceH h_;
};

[[noreturn]] void gdal_failed(const std::string& file, const std::string& what) {
  throw OutputError(file, "GDAL: " + what + ": " + (CPLGetLastErrorMsg)());
}

/// Write `layers` into a new file `path` with the GDAL driver `driver`, each in `crs`; `suffix`
/// is appended to the layer names.
/// One set of layers in one CRS; `suffix` is appended to the layer names.
struct LayerSet {
  const std::vector<Layer>* layers;
  std::string crs, suffix;
};

/// Write `sets` into a new file `path` with the GDAL driver `driver`, the coordinates converted
/// from the local frame by ftsim's own PROJ path (LocalFrame::from_local: those the run used).
void write_dataset(const std::string& path, const char* driver, const std::vector<LayerSet>& sets,
                   const LocalFrame& frame, char** layer_options) {
  GDALDriverH drv = (GDALGetDriverByName)(driver);
  if (!drv) gdal_failed(path, std::string("no driver ") + driver);
  GDALDatasetH ds = (GDALCreate)(drv, path.c_str(), 0, 0, 0, GDT_Unknown, nullptr);
  if (!ds) gdal_failed(path, "cannot create the file");
  struct Closer {
    GDALDatasetH& d;
    ~Closer() {
      if (d) (GDALClose)(d);
    }
  } closer{ds};
  const bool transaction = (GDALDatasetStartTransaction)(ds, 0) == OGRERR_NONE;  // GPKG
  for (const LayerSet& set : sets) {
    const Srs srs(set.crs);
    for (const Layer& l : *set.layers) {
      const std::string lname = l.name + set.suffix;
      OGRLayerH h = (GDALDatasetCreateLayer)(ds, lname.c_str(), srs.get(), l.geom, layer_options);
      if (!h) gdal_failed(path, "cannot create the layer " + lname);
      for (const Field& f : l.fields) {
        OGRFieldDefnH fd = (OGR_Fld_Create)(f.name.c_str(), f.type);
        const OGRErr e = (OGR_L_CreateField)(h, fd, 1);
        (OGR_Fld_Destroy)(fd);
        if (e != OGRERR_NONE) gdal_failed(path, "cannot create the field " + f.name);
      }
      // Every position of the layer in one conversion (one PROJ transformation).
      std::vector<double> all_n, all_e, all_x, all_y;
      for (const Feature& ft : l.features) {
        all_n.insert(all_n.end(), ft.north.begin(), ft.north.end());
        all_e.insert(all_e.end(), ft.east.begin(), ft.east.end());
      }
      if (!all_n.empty()) frame.from_local(set.crs, all_n, all_e, all_x, all_y);
      std::size_t at = 0;
      for (const Feature& ft : l.features) {
        const auto first = static_cast<std::ptrdiff_t>(at);
        const auto last = static_cast<std::ptrdiff_t>(at + ft.north.size());
        const std::vector<double> x(all_x.begin() + first, all_x.begin() + last);
        const std::vector<double> y(all_y.begin() + first, all_y.begin() + last);
        at += ft.north.size();
        OGRFeatureH fh = (OGR_F_Create)((OGR_L_GetLayerDefn)(h));
        for (std::size_t k = 0; k < ft.values.size(); ++k) {
          const Value& v = ft.values[k];
          const int idx = static_cast<int>(k);
          if (v.kind == Value::text)
            (OGR_F_SetFieldString)(fh, idx, v.s.c_str());
          else if (v.kind == Value::integer)
            (OGR_F_SetFieldInteger)(fh, idx, v.i);
          else if (std::isfinite(v.d))
            (OGR_F_SetFieldDouble)(fh, idx, v.d);
          else
            (OGR_F_SetFieldNull)(fh, idx);
        }
        OGRGeometryH g = (OGR_G_CreateGeometry)(l.geom);
        if (l.geom == wkbPoint)
          (OGR_G_SetPoint_2D)(g, 0, x[0], y[0]);
        else
          for (std::size_t k = 0; k < x.size(); ++k) (OGR_G_AddPoint_2D)(g, x[k], y[k]);
        (OGR_F_SetGeometryDirectly)(fh, g);
        const OGRErr e = (OGR_L_CreateFeature)(h, fh);
        (OGR_F_Destroy)(fh);
        if (e != OGRERR_NONE) gdal_failed(path, "cannot write a feature of " + lname);
      }
    }
  }
  if (transaction && (GDALDatasetCommitTransaction)(ds) != OGRERR_NONE)
    gdal_failed(path, "cannot commit");
  (CPLErrorReset)();
  (GDALClose)(ds);  // (GeoJSON is written here)
  ds = nullptr;
  if ((CPLGetLastErrorType)() >= CE_Failure) gdal_failed(path, "cannot write the file");
}

std::string utc_at(const std::string& departure, double t) {
  if (departure.empty() || !std::isfinite(t)) return "";
  return format_utc(parse_utc(departure) + t);
}

std::vector<Layer> make_layers(const OutputsModel& m) {
  std::vector<Layer> out;
  Layer track{"track",
              wkbLineString,
              {{"case", OFTString},
               {"departure", OFTString},
               {"status", OFTString},
               {"end_reason", OFTString},
               {"min_ukc_m", OFTReal},
               {"max_abs_cross_track_error_m", OFTReal},
               {"duration_s", OFTReal}},
              {}};
  Layer points{"track_points",
               wkbPoint,
               {{"case", OFTString},
                {"departure", OFTString},
                {"time_s", OFTReal},
                {"utc", OFTString},
                {"ukc_m", OFTReal},
                {"ukc_pct", OFTReal},
                {"cross_track_error_m", OFTReal},
                {"speed_kn", OFTReal},
                {"heading_deg", OFTReal},
                {"rudder_deg", OFTReal},
                {"distance_m", OFTReal}},
               {}};
  Layer events{"events",
               wkbPoint,
               {{"case", OFTString},
                {"departure", OFTString},
                {"kind", OFTString},
                {"detail", OFTString},
                {"time_s", OFTReal},
                {"utc", OFTString},
                {"ukc_m", OFTReal}},
               {}};
  for (const RunTrack& r : m.runs) {
    if (r.t.size() >= 2)
      track.features.push_back({r.north,
                                r.east,
                                {r.id, r.departure, r.status, r.end_reason, r.min_ukc_m,
                                 r.max_abs_xte_m, r.t.back() - r.t.front()}});
    for (std::size_t i = 0; i < r.t.size(); ++i)
      points.features.push_back(
          {{r.north[i]},
           {r.east[i]},
           {r.id, r.departure, r.t[i], utc_at(r.departure, r.t[i]), r.ukc[i], r.ukc_pct[i],
            r.xte[i], r.speed_kn[i], r.heading_deg[i], r.rudder_deg[i], r.along[i]}});
    for (const TrackEvent& e : r.events)
      events.features.push_back(
          {{e.north},
           {e.east},
           {r.id, r.departure, e.kind, e.detail, e.t, utc_at(r.departure, e.t), e.value}});
  }
  out.push_back(std::move(track));
  out.push_back(std::move(points));
  out.push_back(std::move(events));
  if (m.plan_north.size() >= 2) {
    double len = 0;
    for (std::size_t k = 1; k < m.plan_north.size(); ++k)
      len += std::hypot(m.plan_north[k] - m.plan_north[k - 1], m.plan_east[k] - m.plan_east[k - 1]);
    out.push_back({"planned_track",
                   wkbLineString,
                   {{"length_m", OFTReal}, {"waypoints", OFTInteger}},
                   {{m.plan_north, m.plan_east, {len, static_cast<int>(m.plan_north.size())}}}});
  }
  if (!m.along_route.empty() && m.plan_north.size() >= 2) {
    // One feature per running-distance bin: the bin's part of the planned track (running distance
    // from its first waypoint), with the percentiles of every quantity in that bin.
    Layer st{"route_stats",
             wkbLineString,
             {{"distance_from_m", OFTReal}, {"distance_to_m", OFTReal}, {"cases", OFTInteger}},
             {}};
    for (const RouteStat& q : m.along_route)
      for (const char* p : {"p5", "p25", "p50", "p75", "p95", "min", "max"})
        st.fields.push_back({q.quantity + "_" + p, OFTReal});
    const RouteStat& b = m.along_route.front();
    for (std::size_t i = 0; i < b.from.size(); ++i) {
      Feature f;
      polyline_part(m.plan_north, m.plan_east, b.from[i], b.to[i], f.north, f.east);
      f.values = {b.from[i], b.to[i], static_cast<int>(b.cases[i])};
      for (const RouteStat& q : m.along_route) {
        const bool same = i < q.from.size() && q.from[i] == b.from[i];
        for (const auto* v : {&q.p5, &q.p25, &q.p50, &q.p75, &q.p95, &q.min, &q.max})
          f.values.push_back(same ? (*v)[i] : std::numeric_limits<double>::quiet_NaN());
      }
      st.features.push_back(std::move(f));
    }
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace

std::string gis_problem(const OutputsModel& m) {
  if (m.crs.empty() || !m.origin)
    return m.folder +
           ": the waterway has no geographic CRS (a local frame only: no bathymetry mesh with a "
           "CRS, e.g. an analytic channel or a canal), so its coordinates cannot be placed on the "
           "earth; GIS layers need a scenario on a mesh with a CRS (docs/gis.md)";
  if (m.runs.empty()) return m.folder + ": no run to export (every case failed)";
  return "";
}

std::vector<std::string> write_gis(const OutputsModel& m, const std::string& dir,
                                   const GisFormats& f) {
  if (const std::string p = gis_problem(m); !p.empty()) throw InputError(p);
  (GDALAllRegister)();
  (CPLSetErrorHandler)(gdal().function<CPLErrorHandler>(
      "CPLQuietErrorHandler"));  // errors are thrown with CPLGetLastErrorMsg
  const std::vector<Layer> layers = make_layers(m);
  const LocalFrame frame(m.origin->lat, m.origin->lon);
  std::vector<std::string> files;
  if (f.geojson) {
    char** opts = nullptr;
    opts = (CSLSetNameValue)(opts, "RFC7946", "YES");
    for (const Layer& l : layers) {
      const std::string name = l.name + ".geojson";
      const std::vector<Layer> one{l};
      try {
        write_dataset(output::inside(dir, name), "GeoJSON", {{&one, "EPSG:4326", ""}}, frame, opts);
      } catch (...) {
        (CSLDestroy)(opts);
        throw;
      }
      files.push_back(name);
    }
    (CSLDestroy)(opts);
  }
  if (f.gpkg) {
    // Every layer in the waterway's CRS, and again in WGS 84 ("<layer>_wgs84").
    const std::string name = output::safe_name(m.name) + ".gpkg";
    write_dataset(output::inside(dir, name), "GPKG",
                  {{&layers, m.crs, ""}, {&layers, "EPSG:4326", "_wgs84"}}, frame, nullptr);
    files.push_back(name);
  }
  return files;
}

}  // namespace ftsim::cli
