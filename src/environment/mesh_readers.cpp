// Readers of mesh files: UGRID-1.0 NetCDF (and D-Flow FM map files), the D-Flow FM network file
// and FVCOM NetCDF through libnetcdf; SELAFIN in mesh_selafin.cpp. Each gives a RawMesh in the
// file's CRS; mesh_data.cpp projects it. Anything a reader cannot interpret is an InputError
// naming the file and the variable.
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <set>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/nearest_name.hpp"
#include "ftsim/core/registry.hpp"
#include "ftsim/core/shared_library.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/environment/mesh_data.hpp"

namespace ftsim {

namespace {

// libnetcdf is opened when the first NetCDF file is read, not at program start (core/
// shared_library.hpp); the calls below go through these wrappers of the same names.
const SharedLibrary& netcdf() {
  static const SharedLibrary lib(FTSIM_NETCDF_LIBRARY, "NetCDF");
  return lib;
}
FTSIM_LAZY_FUNCTION(netcdf(), nc_close)
FTSIM_LAZY_FUNCTION(netcdf(), nc_free_string)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_att_double)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_att_string)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_att_text)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_var_double)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_var_longlong)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_var_text)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_vara_double)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_vara_float)
FTSIM_LAZY_FUNCTION(netcdf(), nc_get_vara_longlong)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_vartype)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_att)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_dimlen)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_dimname)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_nvars)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_vardimid)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_varid)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_varname)
FTSIM_LAZY_FUNCTION(netcdf(), nc_inq_varndims)
FTSIM_LAZY_FUNCTION(netcdf(), nc_open)
FTSIM_LAZY_FUNCTION(netcdf(), nc_strerror)

}  // namespace

RawMesh read_selafin(const std::string& path, const MeshReadOptions& opt);  // mesh_selafin.cpp

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxMeshValues = 2e8;  // per variable (nodes x times, cells x nodes per cell)

class NcFile {
 public:
  NcFile(const std::string& path) : path_(path) {
    const int rc = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (rc != NC_NOERR)
      throw InputError({path, 0, ""}, std::string("cannot open as NetCDF: ") + nc_strerror(rc));
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  SourceLocation where(const std::string& var = "") const {
    return {path_, 0, var.empty() ? "" : "variable '" + var + "'"};
  }
  bool has(const std::string& name) const {
    int v;
    return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR;
  }
  int var(const std::string& name) const {
    int v;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR)
      throw InputError(where(), "missing variable '" + name + "'");
    return v;
  }
  std::vector<std::string> var_names() const {
    int n = 0;
    nc_inq_nvars(id_, &n);
    std::vector<std::string> out;
    char buf[NC_MAX_NAME + 1];
    for (int v = 0; v < n; ++v)
      if (nc_inq_varname(id_, v, buf) == NC_NOERR) out.emplace_back(buf);
    return out;
  }
  std::vector<std::size_t> shape(const std::string& name) const {
    const int v = var(name);
    int nd = 0;
    nc_inq_varndims(id_, v, &nd);
    std::vector<int> dims(static_cast<std::size_t>(nd));
    nc_inq_vardimid(id_, v, dims.data());
    std::vector<std::size_t> out;
    for (int d : dims) {
      std::size_t len = 0;
      nc_inq_dimlen(id_, d, &len);
      out.push_back(len);
    }
    return out;
  }
  std::vector<std::string> dim_names(const std::string& name) const {
    const int v = var(name);
    int nd = 0;
    nc_inq_varndims(id_, v, &nd);
    std::vector<int> dims(static_cast<std::size_t>(nd));
    nc_inq_vardimid(id_, v, dims.data());
    std::vector<std::string> out;
    char buf[NC_MAX_NAME + 1];
    for (int d : dims) {
      nc_inq_dimname(id_, d, buf);
      out.emplace_back(buf);
    }
    return out;
  }
  std::optional<std::string> text_att(const std::string& var_name, const std::string& att) const {
    const int v = var_name.empty() ? NC_GLOBAL : var(var_name);
    nc_type type;
    std::size_t len = 0;
    if (nc_inq_att(id_, v, att.c_str(), &type, &len) != NC_NOERR) return std::nullopt;
    if (type == NC_CHAR) {
      std::string s(len, '\0');
      nc_get_att_text(id_, v, att.c_str(), s.data());
      while (!s.empty() && s.back() == '\0') s.pop_back();
      return s;
    }
    if (type == NC_STRING && len == 1) {
      char* p = nullptr;
      nc_get_att_string(id_, v, att.c_str(), &p);
      std::string s = p ? p : "";
      nc_free_string(1, &p);
      return s;
    }
    return std::nullopt;
  }
  std::optional<double> num_att(const std::string& var_name, const std::string& att) const {
    const int v = var_name.empty() ? NC_GLOBAL : var(var_name);
    nc_type type;
    std::size_t len = 0;
    if (nc_inq_att(id_, v, att.c_str(), &type, &len) != NC_NOERR || len < 1) return std::nullopt;
    if (type == NC_CHAR || type == NC_STRING) return std::nullopt;
    std::vector<double> vals(len);
    if (nc_get_att_double(id_, v, att.c_str(), vals.data()) != NC_NOERR) return std::nullopt;
    return vals[0];
  }
  /// The whole variable as doubles; _FillValue / missing_value and non-finite values -> NaN.
  std::vector<double> doubles(const std::string& name) const {
    const std::size_t n = values(name, shape(name));
    std::vector<double> out(n);
    const int rc = nc_get_var_double(id_, var(name), out.data());
    if (rc != NC_NOERR)
      throw InputError(where(name), std::string("cannot read as numbers: ") + nc_strerror(rc));
    mask(name, out);
    return out;
  }
  /// Slab [start, start+count) of a variable as doubles (masked as doubles()).
  std::vector<double> slab(const std::string& name, const std::vector<std::size_t>& start,
                           const std::vector<std::size_t>& count) const {
    const std::size_t n = values(name, count);
    std::vector<double> out(n);
    const int rc = nc_get_vara_double(id_, var(name), start.data(), count.data(), out.data());
    if (rc != NC_NOERR)
      throw InputError(where(name), std::string("cannot read: ") + nc_strerror(rc));
    mask(name, out);
    return out;
  }
  /// Whether a variable is stored as float: float_slab() then reads it in half the memory of
  /// slab() with the same values (a float converts to double exactly).
  bool is_float(const std::string& name) const {
    nc_type t = NC_NAT;
    nc_inq_vartype(id_, var(name), &t);
    return t == NC_FLOAT;
  }
  /// Slab of a float variable as floats, masked as doubles() (NaN).
  std::vector<float> float_slab(const std::string& name, const std::vector<std::size_t>& start,
                                const std::vector<std::size_t>& count) const {
    const std::size_t n = values(name, count);
    std::vector<float> out(n);
    const int rc = nc_get_vara_float(id_, var(name), start.data(), count.data(), out.data());
    if (rc != NC_NOERR)
      throw InputError(where(name), std::string("cannot read: ") + nc_strerror(rc));
    const auto fill = num_att(name, "_FillValue");
    const auto miss = num_att(name, "missing_value");
    for (float& x : out) {
      const double d = x;
      if (!std::isfinite(d) || (fill && d == *fill) || (miss && d == *miss))
        x = std::numeric_limits<float>::quiet_NaN();
    }
    return out;
  }
  std::vector<long long> integer_slab(const std::string& name,
                                      const std::vector<std::size_t>& start,
                                      const std::vector<std::size_t>& count) const {
    const std::size_t n = values(name, count);
    std::vector<long long> out(n);
    const int rc = nc_get_vara_longlong(id_, var(name), start.data(), count.data(), out.data());
    if (rc != NC_NOERR)
      throw InputError(where(name), std::string("cannot read as integers: ") + nc_strerror(rc));
    return out;
  }
  std::vector<long long> integers(const std::string& name) const {
    const std::size_t n = values(name, shape(name));
    std::vector<long long> out(n);
    const int rc = nc_get_var_longlong(id_, var(name), out.data());
    if (rc != NC_NOERR)
      throw InputError(where(name), std::string("cannot read as integers: ") + nc_strerror(rc));
    return out;
  }
  /// char(time, len) strings.
  std::vector<std::string> strings(const std::string& name) const {
    const auto sh = shape(name);
    if (sh.size() != 2) throw InputError(where(name), "expected a 2-D char variable");
    std::vector<char> buf(values(name, sh));
    if (nc_get_var_text(id_, var(name), buf.data()) != NC_NOERR)
      throw InputError(where(name), "cannot read as text");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < sh[0]; ++i) {
      std::string s(buf.data() + i * sh[1], sh[1]);
      while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
      out.push_back(s);
    }
    return out;
  }
  const std::string& path() const { return path_; }

 private:
  /// The number of values of a read, at most kMaxMeshValues (node and cell count limit): a
  /// header may declare dimensions whose product no memory holds (or that overflow size_t).
  std::size_t values(const std::string& name, const std::vector<std::size_t>& dims) const {
    double n = 1;
    for (auto d : dims) n *= static_cast<double>(d);
    if (n > kMaxMeshValues)
      throw InputError(where(name), "variable of " + std::to_string(n) +
                                        " values is beyond what ftsim reads (at most 2e8 values "
                                        "per variable: node and cell count limit)");
    return static_cast<std::size_t>(n);
  }
  void mask(const std::string& name, std::vector<double>& v) const {
    const auto fill = num_att(name, "_FillValue");
    const auto miss = num_att(name, "missing_value");
    for (double& x : v)
      if (!std::isfinite(x) || (fill && x == *fill) || (miss && x == *miss)) x = kNaN;
  }
  std::string path_;
  int id_ = -1;
};

/// Cells from a (cells x max_nodes) connectivity with a fill value and a start index.
void cells_from_table(const std::vector<long long>& table, std::size_t n_cells,
                      std::size_t max_nodes, long long start, std::optional<long long> fill,
                      bool transposed, std::size_t n_nodes, RawMesh& m, const SourceLocation& w) {
  m.cell_offsets.assign(1, 0);
  for (std::size_t c = 0; c < n_cells; ++c) {
    for (std::size_t k = 0; k < max_nodes; ++k) {
      const long long v = transposed ? table[k * n_cells + c] : table[c * max_nodes + k];
      if ((fill && v == *fill) || v < start) continue;  // absent node of a smaller cell
      const long long idx = v - start;
      if (idx >= static_cast<long long>(n_nodes))
        throw InputError(w, "cell " + std::to_string(c) + " refers to node " + std::to_string(v) +
                                " but the mesh has " + std::to_string(n_nodes) + " nodes (start " +
                                std::to_string(start) + ")");
      m.cell_nodes.push_back(static_cast<std::int32_t>(idx));
    }
    m.cell_offsets.push_back(static_cast<std::int32_t>(m.cell_nodes.size()));
  }
}

/// Average face values onto the nodes (mean of the finite values of the faces around a node;
/// NaN where none).
std::vector<double> faces_to_nodes(const std::vector<double>& face, const RawMesh& m) {
  std::vector<double> sum(m.x.size(), 0.0), cnt(m.x.size(), 0.0);
  for (std::size_t c = 0; c + 1 < m.cell_offsets.size(); ++c) {
    if (!std::isfinite(face[c])) continue;
    for (auto k = m.cell_offsets[c]; k < m.cell_offsets[c + 1]; ++k) {
      const auto n = static_cast<std::size_t>(m.cell_nodes[static_cast<std::size_t>(k)]);
      sum[n] += face[c];
      cnt[n] += 1;
    }
  }
  for (std::size_t n = 0; n < sum.size(); ++n) sum[n] = cnt[n] > 0 ? sum[n] / cnt[n] : kNaN;
  return sum;
}

std::string epsg_of(const NcFile& f, const std::string& mapping_var) {
  if (mapping_var.empty() || !f.has(mapping_var)) return "";
  for (const char* a : {"epsg", "EPSG"})
    if (auto e = f.num_att(mapping_var, a)) return "EPSG:" + std::to_string(std::lround(*e));
  if (auto e = f.text_att(mapping_var, "EPSG_code")) {
    // D-Flow FM writes "EPSG:28992" (or the misspelt "EPGS:28992"): take the digits.
    std::string digits;
    for (char c : *e)
      if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
    if (!digits.empty()) return "EPSG:" + digits;
  }
  if (auto wkt = f.text_att(mapping_var, "crs_wkt"); wkt && !wkt->empty()) return *wkt;
  return "";
}

// ---------------------------------------------------------------- D-Flow FM network file
RawMesh read_dflowfm_net(const NcFile& f) {
  RawMesh m;
  m.format = "dflowfm_net";
  m.where = f.where();
  m.x = f.doubles("NetNode_x");
  m.y = f.doubles("NetNode_y");
  if (m.x.size() != m.y.size())
    throw InputError(f.where("NetNode_y"), "size differs from NetNode_x");
  for (std::size_t i = 0; i < m.x.size(); ++i)
    if (!std::isfinite(m.x[i]) || !std::isfinite(m.y[i]))
      throw InputError(f.where("NetNode_x"), "node " + std::to_string(i) + " has no coordinate");
  m.crs = epsg_of(f, "projected_coordinate_system");
  if (auto gm = f.text_att("NetNode_x", "grid_mapping"); m.crs.empty() && gm)
    m.crs = epsg_of(f, *gm);
  if (f.has("NetNode_z")) {
    // Bed LEVEL, positive up (NetNode_z:positive = "up"): depth = -z.
    const auto z = f.doubles("NetNode_z");
    const auto pos = f.text_att("NetNode_z", "positive").value_or("up");
    if (pos != "up" && pos != "down")
      throw InputError(f.where("NetNode_z"), "positive='" + pos + "' (expected up or down)");
    m.bed.resize(z.size());
    for (std::size_t i = 0; i < z.size(); ++i) m.bed[i] = pos == "up" ? -z[i] : z[i];
  }
  const auto sh = f.shape("NetElemNode");
  if (sh.size() != 2)
    throw InputError(f.where("NetElemNode"), "expected (nNetElem, nNetElemMaxNode)");
  const auto table = f.integers("NetElemNode");
  std::optional<long long> fill = -2147483647LL;  // the D-Flow FM default fill
  if (auto fv = f.num_att("NetElemNode", "_FillValue")) fill = std::llround(*fv);
  const long long start = std::llround(f.num_att("NetElemNode", "start_index").value_or(1.0));
  cells_from_table(table, sh[0], sh[1], start, fill, false, m.x.size(), m, f.where("NetElemNode"));
  return m;
}

// ---------------------------------------------------------------- UGRID-1.0
std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string find_topology(const NcFile& f) {
  for (const auto& v : f.var_names())
    if (f.text_att(v, "cf_role").value_or("") == "mesh_topology" &&
        std::lround(f.num_att(v, "topology_dimension").value_or(2)) == 2)
      return v;
  return "";
}

/// Times of a data variable's first dimension (its coordinate variable), as epoch seconds.
std::vector<double> time_axis(const NcFile& f, const std::string& var) {
  const std::string dim = f.dim_names(var).front();
  if (!f.has(dim))
    throw InputError(f.where(var), "time dimension '" + dim + "' has no coordinate variable");
  const auto units = f.text_att(dim, "units");
  if (!units) throw InputError(f.where(dim), "time variable has no units");
  const auto [scale, ref] = parse_cf_time_units(*units, f.where(dim));
  auto t = f.doubles(dim);
  for (double& x : t) {
    if (!std::isfinite(x)) throw InputError(f.where(dim), "time axis has missing values");
    x = ref + scale * x;
  }
  return t;
}

/// The frames of a file's time axis that opt's window needs (MeshReadOptions::window_from/_to).
/// The whole axis must increase (checked here, before frames are left out); m.times becomes the
/// frames kept and m.record the file's first and last frame when some are left out.
FrameRange keep_window(RawMesh& m, const MeshReadOptions& opt, const SourceLocation& w) {
  for (std::size_t k = 1; k < m.times.size(); ++k)
    if (!(m.times[k] > m.times[k - 1]))
      throw InputError(w, "time axis not increasing at frame " + std::to_string(k));
  const FrameRange r = frames_in_window(m.times, opt.window_from, opt.window_to);
  if (r.size() < m.times.size()) {
    m.record = std::make_pair(m.times.front(), m.times.back());
    m.times = std::vector<double>(m.times.begin() + static_cast<long>(r.first),
                                  m.times.begin() + static_cast<long>(r.last));
  }
  return r;
}

/// A UGRID data variable on nodes or faces, static (node) or (time, node): frames of node or face
/// values as the variable's `location` says (*on_faces; face values are not moved to the nodes).
/// Of a time-varying variable only the frames of `window` (a range of the file's time axis,
/// which *times receives whole).
std::vector<std::vector<double>> node_frames(const NcFile& f, const std::string& var,
                                             const RawMesh& m, std::vector<double>* times,
                                             bool* on_faces, const MeshReadOptions& opt) {
  const auto sh = f.shape(var);
  const std::size_t n_nodes = m.x.size(), n_faces = m.cell_offsets.size() - 1;
  const std::size_t n = sh.back();
  std::string loc = f.text_att(var, "location").value_or("");
  if (loc.empty()) loc = n == n_nodes ? "node" : (n == n_faces ? "face" : "");
  if (loc != "node" && loc != "face")
    throw InputError(f.where(var), "location '" + loc + "' (ftsim reads node or face data)");
  if ((loc == "node" && n != n_nodes) || (loc == "face" && n != n_faces))
    throw InputError(f.where(var), "has " + std::to_string(n) + " values per frame, the mesh " +
                                       std::to_string(loc == "node" ? n_nodes : n_faces) + " " +
                                       loc + "s");
  std::vector<std::vector<double>> frames;
  if (sh.size() == 1) {
    frames.push_back(f.doubles(var));
  } else if (sh.size() == 2) {
    const auto t = time_axis(f, var);
    if (times) {
      if (!times->empty() && *times != t)
        throw InputError(f.where(var), "time axis differs from the other variables'");
      *times = t;
    }
    const FrameRange r = frames_in_window(t, opt.window_from, opt.window_to);
    for (std::size_t k = r.first; k < r.last; ++k) frames.push_back(f.slab(var, {k, 0}, {1, n}));
  } else {
    throw InputError(f.where(var), "expected (node|face) or (time, node|face) dimensions");
  }
  *on_faces = loc == "face";
  return frames;
}

bool layer_weights(const std::string& rule, const double* sig, std::size_t nl, double depth,
                   double draft, double* w);

/// How a UGRID / D-Flow FM file gives the current: east and north components, or a speed and a
/// direction (D-Flow FM's mesh2d_ucmag, mesh2d_ucdir).
struct UgridCurrent {
  std::string a, b;  // u, v or speed, direction
  bool speed_direction = false;
  bool direction_from = false;   // the direction the flow comes from (else goes to)
  double direction_scale = 1.0;  // to rad
};

/// The sigma interfaces of a layered variable's nl layers, top first (0 at the free surface,
/// decreasing to -1 at the bed): a variable of nl + 1 values with standard_name
/// ocean_sigma_coordinate (D-Flow FM mesh2d_interface_sigma, given bed first). Z layers
/// (D-Flow FM mesh2d_interface_z) are refused by name: their water column moves through them.
std::vector<double> sigma_interfaces(const NcFile& f, const std::string& var, std::size_t nl) {
  std::string found;
  for (const auto& name : f.var_names()) {
    const auto sh = f.shape(name);
    if (sh.size() != 1 || sh[0] != nl + 1) continue;
    const std::string sn = f.text_att(name, "standard_name").value_or("");
    if (sn == "ocean_sigma_coordinate") found = name;
    if (sn == "altitude" || name.find("interface_z") != std::string::npos)
      if (found.empty())
        throw InputError(f.where(var),
                         "layers in z (" + name +
                             "): ftsim reads sigma layers (ocean_sigma_coordinate interfaces); "
                             "give the depth-averaged velocities (u_variable=\"mesh2d_ucxa\", "
                             "v_variable=\"mesh2d_ucya\")");
  }
  if (found.empty())
    throw InputError(f.where(var), std::to_string(nl) + " layers but no variable of their " +
                                       std::to_string(nl + 1) +
                                       " sigma interfaces (standard_name ocean_sigma_coordinate)");
  std::vector<double> sig = f.doubles(found);
  if (sig.front() < sig.back()) std::reverse(sig.begin(), sig.end());
  if (!(std::abs(sig.front()) < 1e-9 && std::abs(sig.back() + 1) < 1e-9))
    throw InputError(f.where(found), "sigma interfaces must run from -1 (bed) to 0 (surface)");
  for (std::size_t l = 0; l < nl; ++l)
    if (!(sig[l] > sig[l + 1])) throw InputError(f.where(found), "sigma interfaces not monotonic");
  return sig;
}

/// The current of a UGRID / D-Flow FM file on faces or nodes, 2-D (time, n) or layered (time, n,
/// layer) or (time, layer, n): per frame of the window, east and north (from a speed and a
/// direction where the file gives those), the layers combined by opt.current_depth (the rule of
/// FVCOM's layers: layer_weights; the water depth for "draft" from the level and the bed).
void read_ugrid_current(const NcFile& f, const UgridCurrent& c, const MeshReadOptions& opt,
                        RawMesh& m) {
  const auto sa = f.shape(c.a), sb = f.shape(c.b);
  if (sa != sb) throw InputError(f.where(c.b), "has other dimensions than '" + c.a + "'");
  const std::size_t n_nodes = m.x.size(), n_faces = m.cell_offsets.size() - 1;
  std::string loc = f.text_att(c.a, "location").value_or("");
  const auto dims = f.dim_names(c.a);
  if (sa.size() < 2 || sa.size() > 3)
    throw InputError(f.where(c.a), "expected (time, node|face) or (time, node|face, layer)");
  // The horizontal dimension: the one of the location's size.
  std::size_t hd = 1;
  if (sa.size() == 3 && sa[1] != n_faces && sa[1] != n_nodes) hd = 2;
  const std::size_t n = sa[hd];
  if (loc.empty()) loc = n == n_nodes ? "node" : (n == n_faces ? "face" : "");
  if ((loc != "node" && loc != "face") || n != (loc == "node" ? n_nodes : n_faces))
    throw InputError(f.where(c.a), "location '" + loc + "' with " + std::to_string(n) +
                                       " values per frame (the mesh has " +
                                       std::to_string(n_nodes) + " nodes, " +
                                       std::to_string(n_faces) + " faces)");
  m.current_on_faces = loc == "face";
  const auto t = time_axis(f, c.a);
  if (!m.times.empty() && m.times != t)
    throw InputError(f.where(c.a), "time axis differs from the other variables'");
  m.times = t;
  const FrameRange r = frames_in_window(t, opt.window_from, opt.window_to);
  const std::size_t nl = sa.size() == 3 ? sa[hd == 1 ? 2 : 1] : 1;
  const std::vector<double> sig =
      sa.size() == 3 ? sigma_interfaces(f, c.a, nl) : std::vector<double>{0.0, -1.0};
  const std::string& rule = opt.current_depth;
  if (sa.size() == 3 && rule == "draft" && !(opt.draft > 0))
    throw InputError(f.where(c.a),
                     "current_depth=draft needs the ship's draft (ftsim mesh: --draft T), or "
                     "current_depth=\"surface\"|\"depth_mean\"");
  if (sa.size() == 3 && rule == "draft" && (m.bed.empty() || m.level.empty()))
    throw InputError(f.where(c.a), "current_depth=draft needs the bed and the water level");
  std::vector<double> w(nl, 1.0);
  for (std::size_t k = r.first; k < r.last; ++k) {
    const std::size_t kk = k - r.first;  // in m.level (read for the same window)
    std::vector<std::size_t> start(sa.size(), 0), count(sa);
    start[0] = k;
    count[0] = 1;
    const auto va = f.slab(c.a, start, count), vb = f.slab(c.b, start, count);
    std::vector<double> east(n, 0.0), north(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (sa.size() == 3) {
        double depth = 0;  // water depth at this node or face (m)
        if (rule == "draft") {
          auto at = [&](const std::vector<double>& v, bool on_faces) {
            if (on_faces == m.current_on_faces) return v[i];
            if (!m.current_on_faces) return kNaN;  // a node's value from faces: not defined here
            double acc = 0;
            const auto k0 = m.cell_offsets[i], k1 = m.cell_offsets[i + 1];
            for (auto j = k0; j < k1; ++j)
              acc += v[static_cast<std::size_t>(m.cell_nodes[static_cast<std::size_t>(j)])];
            return acc / (k1 - k0);
          };
          depth = at(m.level[kk], m.level_on_faces) + at(m.bed, m.bed_on_faces);
        }
        if (!layer_weights(rule, sig.data(), nl, depth, opt.draft, w.data()))
          throw InputError(f.where(c.a), "zero water column");
      }
      for (std::size_t l = 0; l < nl; ++l) {  // l from the top
        if (w[l] == 0) continue;
        const std::size_t lf = nl - 1 - l;  // the file's layers: the bed first (D-Flow FM)
        const std::size_t idx = sa.size() == 2 ? i : (hd == 1 ? i * nl + lf : lf * n + i);
        double e = va[idx], no = vb[idx];
        if (c.speed_direction) {
          const double dir =
              vb[idx] * c.direction_scale + (c.direction_from ? std::numbers::pi : 0.0);
          e = va[idx] * std::sin(dir);  // clockwise from north, towards
          no = va[idx] * std::cos(dir);
        }
        east[i] += w[l] * e;  // NaN propagates: no data
        north[i] += w[l] * no;
      }
    }
    m.u_east.push_back(std::move(east));
    m.v_north.push_back(std::move(north));
  }
  std::string what = c.speed_direction
                         ? "speed " + c.a + " and direction " + c.b + " (" +
                               (c.direction_from ? "from" : "towards") + ", clockwise from north)"
                         : "components " + c.a + ", " + c.b;
  if (sa.size() == 3) {
    std::string r2 = rule == "draft" ? "current_depth=draft: mean over the draft (0.." +
                                           std::to_string(opt.draft) + " m below the surface)"
                     : rule == "surface"
                         ? "current_depth=surface: the top layer"
                         : "current_depth=depth_mean: depth mean (thickness-weighted)";
    m.current_method = r2 + " of the " + std::to_string(nl) + " sigma layers of the " + what;
  } else {
    m.current_method = "as in the file (" + what + ")";
  }
}

RawMesh read_ugrid(const NcFile& f, const std::string& topo, const MeshReadOptions& opt) {
  RawMesh m;
  m.format = "ugrid";
  m.where = f.where(topo);
  const auto coords = split_ws(f.text_att(topo, "node_coordinates").value_or(""));
  if (coords.size() != 2)
    throw InputError(f.where(topo), "node_coordinates must name two variables (x y)");
  m.x = f.doubles(coords[0]);
  m.y = f.doubles(coords[1]);
  for (std::size_t i = 0; i < m.x.size(); ++i)
    if (!std::isfinite(m.x[i]) || !std::isfinite(m.y[i]))
      throw InputError(f.where(coords[0]), "node " + std::to_string(i) + " has no coordinate");
  const std::string sx = f.text_att(coords[0], "standard_name").value_or("");
  if (sx == "longitude") m.crs = "EPSG:4326";
  if (auto gm = f.text_att(coords[0], "grid_mapping")) m.crs = epsg_of(f, *gm);
  if (m.crs.empty())
    if (auto gm = f.text_att(topo, "grid_mapping")) m.crs = epsg_of(f, *gm);
  const auto conn = f.text_att(topo, "face_node_connectivity");
  if (!conn) throw InputError(f.where(topo), "no face_node_connectivity (ftsim needs 2-D faces)");
  const auto sh = f.shape(*conn);
  if (sh.size() != 2) throw InputError(f.where(*conn), "expected 2 dimensions");
  bool transposed = false;
  if (auto fd = f.text_att(topo, "face_dimension")) transposed = f.dim_names(*conn).front() != *fd;
  const std::size_t n_faces = transposed ? sh[1] : sh[0], max_nodes = transposed ? sh[0] : sh[1];
  std::optional<long long> fill;
  if (auto fv = f.num_att(*conn, "_FillValue")) fill = std::llround(*fv);
  const long long start = std::llround(f.num_att(*conn, "start_index").value_or(0.0));
  cells_from_table(f.integers(*conn), n_faces, max_nodes, start, fill, transposed, m.x.size(), m,
                   f.where(*conn));

  // Data: the names given, or the D-Flow FM map names.
  auto pick = [&](const std::string& given, std::initializer_list<const char*> defaults) {
    if (!given.empty()) {
      if (!f.has(given)) throw InputError(f.where(), "no variable '" + given + "' in the file");
      return given;
    }
    for (const char* d : defaults)
      if (f.has(d)) return std::string(d);
    return std::string();
  };
  const std::string bed = pick(opt.bed_variable, {"mesh2d_node_z", "mesh2d_flowelem_bl"});
  const std::string level = pick(opt.level_variable, {"mesh2d_s1"});
  const std::string total = pick(opt.total_depth_variable, {});
  const std::string u = pick(opt.u_variable, {"mesh2d_ucx"});
  const std::string v = pick(opt.v_variable, {"mesh2d_ucy"});
  if (!bed.empty()) {
    const auto fr = node_frames(f, bed, m, nullptr, &m.bed_on_faces, MeshReadOptions{});
    if (fr.size() != 1) throw InputError(f.where(bed), "bed must be static (no time dimension)");
    std::string pos = opt.bed_positive;
    if (pos.empty()) pos = f.text_att(bed, "positive").value_or("");
    if (pos.empty())
      throw InputError(f.where(bed),
                       "say whether the bed is positive up (a level) or down (a "
                       "depth): bed_positive=\"up\"|\"down\"");
    if (pos != "up" && pos != "down")
      throw InputError(f.where(bed), "positive='" + pos + "' (expected up or down)");
    m.bed = fr.front();
    if (pos == "up")
      for (double& b : m.bed) b = -b;
  }
  if (!level.empty() && !total.empty())
    throw InputError(f.where(), "give either a water-level or a total-depth variable, not both");
  if (!level.empty()) m.level = node_frames(f, level, m, &m.times, &m.level_on_faces, opt);
  if (!total.empty()) {
    if (m.bed.empty()) throw InputError(f.where(total), "total depth needs the bed variable too");
    m.level = node_frames(f, total, m, &m.times, &m.level_on_faces, opt);
    if (m.level_on_faces != m.bed_on_faces)
      throw InputError(f.where(total), "total depth and bed are at different locations (" +
                                           std::string(m.level_on_faces ? "face" : "node") +
                                           " vs " + (m.bed_on_faces ? "face" : "node") + ")");
    for (auto& fr : m.level)
      for (std::size_t i = 0; i < fr.size(); ++i) fr[i] -= m.bed[i];  // level = depth - bed depth
  }
  if (u.empty() != v.empty())
    throw InputError(f.where(), "give both velocity components (u east, v north) or neither");
  const std::string speed = u.empty() ? pick(opt.speed_variable, {"mesh2d_ucmag"}) : "";
  const std::string dir = u.empty() ? pick(opt.direction_variable, {"mesh2d_ucdir"}) : "";
  if (!u.empty() && (!opt.speed_variable.empty() || !opt.direction_variable.empty()))
    throw InputError(f.where(),
                     "give the current as components (u_variable, v_variable) or as "
                     "speed and direction (speed_variable, direction_variable), not both");
  if (speed.empty() != dir.empty())
    throw InputError(f.where(),
                     "a current by speed and direction needs both variables (" +
                         (speed.empty() ? std::string("speed_variable") : "direction_variable") +
                         ")");
  if (!u.empty() && f.shape(u).size() == 3) {
    UgridCurrent c;
    c.a = u;
    c.b = v;
    read_ugrid_current(f, c, opt, m);
  } else if (!u.empty()) {
    bool v_faces = false;
    m.u_east = node_frames(f, u, m, &m.times, &m.current_on_faces, opt);
    m.current_method = "as in the file (" + u + ", " + v + ")";
    m.v_north = node_frames(f, v, m, &m.times, &v_faces, opt);
    if (v_faces != m.current_on_faces)
      throw InputError(f.where(v), "velocity components at different locations");
  } else if (!speed.empty()) {
    UgridCurrent c;
    c.a = speed;
    c.b = dir;
    c.speed_direction = true;
    const std::string sn = f.text_att(dir, "standard_name").value_or("");
    std::string conv = opt.direction_convention;
    if (conv.empty()) {
      if (sn == "sea_water_velocity_to_direction") conv = "to";
      if (sn == "sea_water_velocity_from_direction") conv = "from";
    }
    if (conv != "to" && conv != "from")
      throw InputError(f.where(dir),
                       "the direction's convention is not stated (standard_name '" + sn +
                           "'): give direction_convention=\"to\" (where the flow goes, "
                           "clockwise from north) or \"from\"");
    c.direction_from = conv == "from";
    const std::string units = text::lower(f.text_att(dir, "units").value_or(""));
    if (units == "degree" || units == "degrees" || units == "degree_north" || units == "deg")
      c.direction_scale = std::numbers::pi / 180.0;
    else if (units != "rad" && units != "radian" && units != "radians")
      throw InputError(f.where(dir), "direction units '" + units + "' (expected degree or rad)");
    read_ugrid_current(f, c, opt, m);
  }
  if (m.level.size() == 1 && m.times.empty()) m.times = {0.0};
  if (m.u_east.size() == 1 && m.times.empty()) m.times = {0.0};
  keep_window(m, opt, m.where);  // the frames node_frames kept
  return m;
}

// ---------------------------------------------------------------- FVCOM
/// A (time, X) variable as the frames `r` of `n` values, or none when the file lacks it.
std::vector<std::vector<long long>> int_frames(const NcFile& f, const std::string& name,
                                               std::size_t nt, std::size_t n, FrameRange r) {
  std::vector<std::vector<long long>> out;
  if (!f.has(name)) return out;
  const auto sh = f.shape(name);
  if (sh.size() != 2 || sh[0] != nt || sh[1] != n)
    throw InputError(f.where(name), "expected (time, " + std::to_string(n) + " values)");
  for (std::size_t k = r.first; k < r.last; ++k)
    out.push_back(f.integer_slab(name, {k, 0}, {1, n}));
  return out;
}

/// FVCOM's wet/dry flags (wet_nodes, wet_cells: 1 water, 0 land) per frame kept. Without
/// wet_nodes a node is dry when every element around it is (FVCOM's own rule); without both, all
/// wet.
struct WetDry {
  std::vector<std::vector<long long>> nodes, cells;  // [frame][node], [frame][element]
  bool any() const { return !nodes.empty() || !cells.empty(); }
};
WetDry read_wet_dry(const NcFile& f, const RawMesh& m, std::size_t nt, std::size_t ne,
                    FrameRange r) {
  WetDry w;
  const std::size_t nn = m.x.size();
  w.nodes = int_frames(f, "wet_nodes", nt, nn, r);
  w.cells = int_frames(f, "wet_cells", nt, ne, r);
  if (w.nodes.empty() && !w.cells.empty())
    for (const auto& wc : w.cells) {
      std::vector<long long> wn(nn, 0);
      for (std::size_t e = 0; e < ne; ++e)
        if (wc[e] != 0)
          for (int k = 0; k < 3; ++k)
            wn[static_cast<std::size_t>(m.cell_nodes[3 * e + static_cast<std::size_t>(k)])] = 1;
      w.nodes.push_back(std::move(wn));
    }
  return w;
}

/// Element values onto the nodes: the mean over the node's wet elements; a node with none is 0
/// (no flow on land).
std::vector<double> wet_faces_to_nodes(const std::vector<double>& face,
                                       const std::vector<long long>* wet, const RawMesh& m) {
  if (!wet) return faces_to_nodes(face, m);
  std::vector<double> masked(face);
  bool all_dry = true;
  for (std::size_t e = 0; e < masked.size(); ++e) {
    if ((*wet)[e] == 0) masked[e] = kNaN;
    all_dry = all_dry && (*wet)[e] == 0;
  }
  std::vector<double> out =
      all_dry ? std::vector<double>(m.x.size(), kNaN) : faces_to_nodes(masked, m);
  for (double& v : out)
    if (std::isnan(v)) v = 0.0;
  return out;
}

/// The sigma levels of each element (mean of its nodes' siglev; 0 at the surface, -1 at the
/// bed), [element][level]; equal layers when the file has no siglev.
std::vector<double> element_levels(const NcFile& f, const RawMesh& m, std::size_t nl,
                                   std::size_t ne) {
  const std::size_t nn = m.x.size();
  std::vector<double> sig((nl + 1) * ne);
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t l = 0; l <= nl; ++l)
      sig[e * (nl + 1) + l] = -static_cast<double>(l) / static_cast<double>(nl);
  if (!f.has("siglev")) return sig;
  const auto lev = f.doubles("siglev");
  if (lev.size() != (nl + 1) * nn) throw InputError(f.where("siglev"), "expected (siglev, node)");
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t l = 0; l <= nl; ++l) {
      double s = 0;
      for (int k = 0; k < 3; ++k)
        s += lev[l * nn +
                 static_cast<std::size_t>(m.cell_nodes[3 * e + static_cast<std::size_t>(k)])];
      sig[e * (nl + 1) + l] = s / 3.0;
    }
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t l = 0; l < nl; ++l)
      if (!(sig[e * (nl + 1) + l] >= sig[e * (nl + 1) + l + 1]))
        throw InputError(f.where("siglev"), "sigma levels not decreasing");
  return sig;
}

/// The weights of one element's layers under the current's vertical rule (they sum to 1).
/// `sig` = its nl + 1 sigma levels, `depth` = h + zeta there (m), `draft` (m). depth_mean: each
/// layer by its thickness; surface: the top layer; draft: each layer by its overlap with
/// [0, min(draft, depth)] below the free surface (sigma z = zeta + sigma (h + zeta)), i.e. the
/// mean current over the ship's draft. A dry column (depth <= 0) takes the top layer. False when
/// the sigma levels enclose no water column (depth_mean's weights are all zero).
bool layer_weights(const std::string& rule, const double* sig, std::size_t nl, double depth,
                   double draft, double* w) {
  double tot = 0;
  for (std::size_t l = 0; l < nl; ++l) {
    if (rule == "surface") {
      w[l] = l == 0 ? 1.0 : 0.0;
    } else if (rule == "draft") {
      const double reach = depth > 0 ? std::min(draft / depth, 1.0) : 0.0;  // in sigma, down
      w[l] = std::max(0.0, std::min(-sig[l + 1], reach) - std::max(-sig[l], 0.0));
    } else {
      w[l] = sig[l] - sig[l + 1];
    }
    tot += w[l];
  }
  if (!(tot > 0)) {
    if (rule == "depth_mean") return false;
    for (std::size_t l = 0; l < nl; ++l) w[l] = l == 0 ? 1.0 : 0.0;
    return true;
  }
  for (std::size_t l = 0; l < nl; ++l) w[l] /= tot;
  return true;
}

/// What the current is, for output descriptions (summary.json current_method, ftsim mesh).
std::string layered_method(const std::string& rule, double draft, std::size_t nl) {
  const std::string layers = std::to_string(nl) + " sigma layers";
  std::string r;
  if (rule == "draft") {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "current_depth=draft: mean over the draft (0..%.3f m below the free surface) "
                  "of the %s, each weighted by its overlap",
                  draft, layers.c_str());
    r = buf;
  } else if (rule == "surface") {
    r = "current_depth=surface: the top of the " + layers;
  } else {
    r = "current_depth=depth_mean: depth mean of the " + layers + " (thickness-weighted)";
  }
  return r + ", element values averaged onto the nodes";
}

RawMesh read_fvcom(const NcFile& f, const MeshReadOptions& opt) {
  RawMesh m;
  m.format = "fvcom";
  m.where = f.where();
  m.crs = "EPSG:4326";
  m.x = f.doubles("lon");
  m.y = f.doubles("lat");
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    if (!std::isfinite(m.x[i]) || !std::isfinite(m.y[i]))
      throw InputError(f.where("lon"), "node " + std::to_string(i) + " has no coordinate");
    if (m.x[i] > 180) m.x[i] -= 360;  // FVCOM gives 0..360 east
  }
  const auto sh = f.shape("nv");
  if (sh.size() != 2 || sh[0] != 3) throw InputError(f.where("nv"), "expected nv(three, nele)");
  cells_from_table(f.integers("nv"), sh[1], 3, 1, std::nullopt, true, m.x.size(), m, f.where("nv"));
  if (f.has("h")) m.bed = f.doubles("h");  // positive down (FVCOM h:positive = "down")
  // Times: the Times strings (exact) when present, else the float time axis.
  if (f.has("Times")) {
    for (const auto& s : f.strings("Times")) m.times.push_back(parse_utc(s, f.where("Times")));
  } else if (f.has("time")) {
    m.times = time_axis(f, "zeta");
  }
  const std::size_t nn = m.x.size(), ne = sh[1], nt = m.times.size();
  // Only the frames of the window, each read on its own (issue 23 item 6): frame k of the file
  // is frame k - r.first of m.
  const FrameRange r = keep_window(m, opt, m.where);
  const std::size_t nk = r.size();
  if (f.has("zeta")) {
    const auto zs = f.shape("zeta");
    if (zs.size() != 2 || zs[0] != nt || zs[1] != nn)
      throw InputError(f.where("zeta"), "expected (time, node)");
    for (std::size_t k = r.first; k < r.last; ++k)
      m.level.push_back(f.slab("zeta", {k, 0}, {1, nn}));
  }
  const WetDry wet = read_wet_dry(f, m, nt, ne, r);
  auto wet_cells = [&](std::size_t k) { return wet.cells.empty() ? nullptr : &wet.cells[k]; };
  const bool layered = f.has("u") && f.has("v");
  if (!layered && f.has("ua") && f.has("va")) {  // depth-averaged velocities written by FVCOM
    m.current_method =
        "depth mean (FVCOM ua, va: one layer, so current_depth=" + opt.current_depth +
        " is the same value), element values averaged onto the nodes";
    for (const char* c : {"ua", "va"}) {
      const auto cs = f.shape(c);
      if (cs.size() != 2 || cs[0] != nt || cs[1] != ne)
        throw InputError(f.where(c), "expected (time, nele)");
    }
    for (std::size_t k = 0; k < nk; ++k) {
      const auto fu = f.slab("ua", {r.first + k, 0}, {1, ne});
      const auto fv = f.slab("va", {r.first + k, 0}, {1, ne});
      m.u_east.push_back(wet_faces_to_nodes(fu, wet_cells(k), m));
      m.v_north.push_back(wet_faces_to_nodes(fv, wet_cells(k), m));
    }
  } else if (layered) {
    // Per element and frame: the layers weighted by the vertical rule (layer_weights).
    const auto su = f.shape("u");
    if (su.size() != 3 || su[0] != nt || su[2] != ne)
      throw InputError(f.where("u"), "expected u(time, siglay, nele)");
    const std::size_t nl = su[1];
    const std::string& rule = opt.current_depth;
    if (rule == "draft" && !(opt.draft > 0))
      throw InputError(f.where("u"),
                       "current_depth=draft needs the ship's draft (ftsim mesh: --draft T), or "
                       "current_depth=\"surface\"|\"depth_mean\"");
    if (rule == "draft" && (m.bed.empty() || m.level.empty()))
      throw InputError(f.where("u"), "current_depth=draft needs h and zeta (the water column)");
    const std::vector<double> sig = element_levels(f, m, nl, ne);
    m.current_method = layered_method(rule, opt.draft, nl);
    const auto sv = f.shape("v");
    if (sv != su) throw InputError(f.where("v"), "expected v(time, siglay, nele) as u");
    // One frame of the layers at a time, as float when the file's are (a whole model output
    // of u and v as doubles is GBs); the layers are reduced to the vertical rule at once.
    const bool as_float = f.is_float("u") && f.is_float("v");
    std::vector<double> ud, vd;
    std::vector<float> uf, vf;
    std::vector<double> w(nl);
    for (std::size_t k = 0; k < nk; ++k) {
      const std::size_t fk = r.first + k;
      if (as_float) {
        uf = f.float_slab("u", {fk, 0, 0}, {1, nl, ne});
        vf = f.float_slab("v", {fk, 0, 0}, {1, nl, ne});
      } else {
        ud = f.slab("u", {fk, 0, 0}, {1, nl, ne});
        vd = f.slab("v", {fk, 0, 0}, {1, nl, ne});
      }
      auto u = [&](std::size_t i) { return as_float ? static_cast<double>(uf[i]) : ud[i]; };
      auto v = [&](std::size_t i) { return as_float ? static_cast<double>(vf[i]) : vd[i]; };
      std::vector<double> fu(ne, 0.0), fv(ne, 0.0);
      for (std::size_t e = 0; e < ne; ++e) {
        double depth = 0;  // h + zeta, mean of the element's nodes
        if (rule == "draft")
          for (int j = 0; j < 3; ++j) {
            const auto n =
                static_cast<std::size_t>(m.cell_nodes[3 * e + static_cast<std::size_t>(j)]);
            depth += (m.bed[n] + m.level[k][n]) / 3.0;
          }
        if (!layer_weights(rule, &sig[e * (nl + 1)], nl, depth, opt.draft, w.data()))
          throw InputError(f.where("siglev"), "zero water column at element " + std::to_string(e));
        for (std::size_t l = 0; l < nl; ++l) {
          if (w[l] == 0) continue;
          fu[e] += w[l] * u(l * ne + e);  // NaN propagates: no data
          fv[e] += w[l] * v(l * ne + e);
        }
      }
      m.u_east.push_back(wet_faces_to_nodes(fu, wet_cells(k), m));
      m.v_north.push_back(wet_faces_to_nodes(fv, wet_cells(k), m));
    }
  }
  // A dry node (wet_nodes 0): the free surface at the bed, water depth 0, so the sampled depth
  // says dry there (a ship grounds, as on any dry cell); linear in time to the wet frames.
  if (wet.any()) {
    std::size_t dry_nodes = 0, dry_cells = 0;
    for (std::size_t k = 0; k < nk; ++k) {
      for (std::size_t n = 0; n < nn; ++n)
        if (wet.nodes[k][n] == 0) {
          ++dry_nodes;
          if (!m.level.empty() && !m.bed.empty()) m.level[k][n] = -m.bed[n];
        }
      if (!wet.cells.empty())
        for (std::size_t e = 0; e < ne; ++e) dry_cells += wet.cells[k][e] == 0;
    }
    m.current_method += "; FVCOM wet/dry flags read (" + std::to_string(dry_nodes) +
                        " dry node-frames: water depth 0; " + std::to_string(dry_cells) +
                        " dry cell-frames: no current)";
  }
  return m;
}

bool is_selafin(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(b), 4);
  return in && ((b[0] == 0 && b[1] == 0 && b[2] == 0 && b[3] == 80) ||
                (b[0] == 80 && b[1] == 0 && b[2] == 0 && b[3] == 0));
}

/// A mesh format by name (MeshReadOptions::format): how "auto" recognises it and how it is read.
/// NetCDF formats see the opened file; the others only the path (probed before NetCDF opens it).
struct MeshFormat {
  bool netcdf = true;
  std::function<bool(const std::string& path, const NcFile* f, const std::string& topo)> detect;
  std::function<RawMesh(const std::string& path, const NcFile* f, const std::string& topo,
                        const MeshReadOptions& opt)>
      read;
};
using MeshFormatRegistry = Registry<MeshFormat>;

const bool kMeshFormatsRegistered = [] {
  auto& r = MeshFormatRegistry::instance();
  r.add("selafin", {false,
                    [](const std::string& path, const NcFile*, const std::string&) {
                      return is_selafin(path);
                    },
                    [](const std::string& path, const NcFile*, const std::string&,
                       const MeshReadOptions& opt) { return read_selafin(path, opt); }});
  r.add("dflowfm_net", {true,
                        [](const std::string&, const NcFile* f, const std::string&) {
                          return f->has("NetNode_x") && f->has("NetElemNode");
                        },
                        [](const std::string&, const NcFile* f, const std::string&,
                           const MeshReadOptions&) { return read_dflowfm_net(*f); }});
  r.add("fvcom", {true,
                  [](const std::string&, const NcFile* f, const std::string& topo) {
                    return topo.empty() && f->has("nv") && f->has("lon");
                  },
                  [](const std::string&, const NcFile* f, const std::string&,
                     const MeshReadOptions& opt) { return read_fvcom(*f, opt); }});
  r.add("ugrid",
        {true,
         [](const std::string&, const NcFile*, const std::string& topo) { return !topo.empty(); },
         [](const std::string&, const NcFile* f, const std::string& topo,
            const MeshReadOptions& opt) {
           if (topo.empty())
             throw InputError(f->where(),
                              "no variable with cf_role = \"mesh_topology\" (not UGRID)");
           return read_ugrid(*f, topo, opt);
         }});
  return true;
}();

}  // namespace

namespace {
RawMesh read_raw_mesh_as_given(const std::string& path, const MeshReadOptions& opt) {
  (void)kMeshFormatsRegistered;
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw InputError({path, 0, ""}, "mesh file not found");
  const std::string fmt = text::lower(opt.format);
  const auto& formats = MeshFormatRegistry::instance();
  if (fmt != "auto") {
    const MeshFormat& m = formats.get(fmt, "mesh format (or auto)", {path, 0, "format"});
    if (!m.netcdf) return m.read(path, nullptr, "", opt);
    const NcFile f(path);
    return m.read(path, &f, find_topology(f), opt);
  }
  // auto: the non-NetCDF formats by their magic first, then the NetCDF ones by their variables
  // (the conditions exclude each other).
  for (const auto& name : formats.keys()) {
    const MeshFormat& m = formats.get(name, "mesh format");
    if (!m.netcdf && m.detect(path, nullptr, "")) return m.read(path, nullptr, "", opt);
  }
  const NcFile f(path);
  const std::string topo = find_topology(f);
  for (const auto& name : formats.keys()) {
    const MeshFormat& m = formats.get(name, "mesh format");
    if (m.netcdf && m.detect(path, &f, topo)) return m.read(path, &f, topo, opt);
  }
  throw InputError(f.where(),
                   "not a mesh ftsim can read (no UGRID mesh_topology, no D-Flow FM "
                   "NetNode_x/NetElemNode, no FVCOM nv/lon/lat)");
}

}  // namespace

void check_current_depth(const std::string& rule, const SourceLocation& where) {
  static const std::set<std::string> known = {"draft", "surface", "depth_mean"};
  if (!known.count(rule))
    throw InputError(where, "current_depth='" + rule + "'" + text::did_you_mean(rule, known) +
                                " (known: draft, surface, depth_mean)");
}

namespace {
/// A 2-D current (one value over the water column: UGRID / D-Flow FM 2-D, SELAFIN, FVCOM ua/va)
/// is the same under every vertical rule: said, not refused.
RawMesh note_vertical_rule(RawMesh m, const MeshReadOptions& opt) {
  if (!m.u_east.empty() && m.format != "fvcom")
    m.current_method +=
        "; a 2-D current (one layer), so current_depth=" + opt.current_depth + " is the same value";
  return m;
}
}  // namespace

RawMesh read_raw_mesh(const std::string& path, const MeshReadOptions& opt) {
  check_current_depth(opt.current_depth, {path, 0, "current_depth"});
  return note_vertical_rule(read_raw_mesh_as_given(path, opt), opt);
}

}  // namespace ftsim
