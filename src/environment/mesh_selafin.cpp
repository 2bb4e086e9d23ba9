// TELEMAC SELAFIN (SERAFIN) reader: Fortran sequential records (a 4-byte length before and after
// each), big- or little-endian (detected from the first record's length, 80), single ("SERAFIN ")
// or double ("SERAFIND") precision (taken from the length of the coordinate records). Layout:
// title(80); NBV1, NBV2; NBV1+NBV2 names of 32 chars (16 name + 16 unit); IPARAM(10) ((3), (4):
// x/y origin offsets; (10) = 1: a date record of 6 integers follows); NELEM, NPOIN, NDP, 1; IKLE
// (1-based); IPOBO; X; Y; then per time step a record with the time (s) and NBV1 records of
// NPOIN values. Variables in English or French.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/environment/mesh_data.hpp"

namespace ftsim {

namespace {

class RecordReader {
 public:
  RecordReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw InputError({path, 0, ""}, "SELAFIN file not found");
    unsigned char b[4];
    in_.read(reinterpret_cast<char*>(b), 4);
    if (!in_) throw InputError(where(), "empty file (not SELAFIN)");
    if (b[0] == 0 && b[3] == 80)
      big_ = true;
    else if (b[0] == 80 && b[3] == 0)
      big_ = false;
    else
      throw InputError(where(), "first record is not 80 bytes long (not a SELAFIN file)");
    in_.seekg(0);
  }
  SourceLocation where(const std::string& what = "") const { return {path_, 0, what}; }
  bool at_end() { return in_.peek() == std::char_traits<char>::eof(); }
  /// Next record's bytes; InputError naming `what` if the file ends or the trailer differs.
  std::vector<unsigned char> record(const std::string& what) {
    const std::uint32_t n = u32(what);
    if (n > (1u << 30)) throw InputError(where(what), "implausible record length");
    std::vector<unsigned char> buf(n);
    in_.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n));
    if (!in_) throw InputError(where(what), "file ends inside the record (truncated)");
    if (u32(what) != n) throw InputError(where(what), "record trailer differs from its header");
    return buf;
  }
  std::int32_t i32(const unsigned char* p) const {
    std::uint32_t v = big_ ? (std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                              std::uint32_t(p[2]) << 8 | p[3])
                           : (std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 |
                              std::uint32_t(p[1]) << 8 | p[0]);
    std::int32_t s;
    std::memcpy(&s, &v, 4);
    return s;
  }
  double real(const unsigned char* p, std::size_t size) const {
    unsigned char q[8];
    for (std::size_t i = 0; i < size; ++i) q[i] = big_ ? p[size - 1 - i] : p[i];
    if (size == 4) {
      float f;
      std::memcpy(&f, q, 4);
      return f;
    }
    double d;
    std::memcpy(&d, q, 8);
    return d;
  }
  std::vector<std::int32_t> ints(const std::string& what, std::size_t expect) {
    const auto r = record(what);
    if (r.size() != 4 * expect)
      throw InputError(where(what), "record of " + std::to_string(r.size()) + " bytes, expected " +
                                        std::to_string(4 * expect));
    std::vector<std::int32_t> v(expect);
    for (std::size_t i = 0; i < expect; ++i) v[i] = i32(r.data() + 4 * i);
    return v;
  }
  std::vector<double> reals(const std::string& what, std::size_t expect, std::size_t& size) {
    const auto r = record(what);
    if (size == 0 && expect > 0) size = r.size() / expect;
    if ((size != 4 && size != 8) || r.size() != size * expect)
      throw InputError(where(what), "record of " + std::to_string(r.size()) + " bytes, expected " +
                                        std::to_string(expect) + " reals of 4 or 8 bytes");
    std::vector<double> v(expect);
    for (std::size_t i = 0; i < expect; ++i) v[i] = real(r.data() + size * i, size);
    return v;
  }
  bool big_endian() const { return big_; }

 private:
  std::uint32_t u32(const std::string& what) {
    unsigned char b[4];
    in_.read(reinterpret_cast<char*>(b), 4);
    if (!in_) throw InputError(where(what), "file ends before the record (truncated)");
    const auto v = i32(b);
    return static_cast<std::uint32_t>(v);
  }
  std::string path_;
  std::ifstream in_;
  bool big_ = true;
};

/// A fixed-width SELAFIN text field without its space and NUL padding.
std::string trim_padding(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(0, 1);
  return s;
}

}  // namespace

RawMesh read_selafin(const std::string& path, const MeshReadOptions& opt) {
  RecordReader r(path);
  RawMesh m;
  m.format = "selafin";
  m.where = r.where();
  // The title's last 8 characters should say "SERAFIN " or "SERAFIND", but real files (the
  // Mersey geometry) carry other bytes there: the precision is taken from the record lengths.
  if (r.record("title").size() != 80) throw InputError(r.where("title"), "title is not 80 bytes");
  const auto nbv = r.ints("NBV1, NBV2", 2);
  if (nbv[0] < 0 || nbv[1] < 0 || nbv[0] > 1000)
    throw InputError(r.where("NBV1"), "implausible number of variables");
  std::vector<std::string> names;
  for (int i = 0; i < nbv[0] + nbv[1]; ++i) {
    const auto rec = r.record("variable name");
    if (rec.size() != 32) throw InputError(r.where("variable name"), "expected 32 characters");
    names.push_back(text::upper(trim_padding(std::string(rec.begin(), rec.begin() + 16))));
  }
  const auto ip = r.ints("IPARAM", 10);
  // Time 0: the file's date record (IPARAM(10) = 1), else the reference date given. A file
  // with neither is undated: its bed can be used, its frames cannot (RawMesh::undated).
  double epoch = 0;
  bool dated = false;
  if (ip[9] == 1) {
    const auto d = r.ints("date", 6);
    epoch = utc_seconds(d[0], d[1], d[2], d[3], d[4], d[5], r.where("date"));
    dated = true;
    if (std::isfinite(opt.reference_time) && opt.reference_time != epoch)
      throw InputError(r.where("date"),
                       "the file's date " + format_utc(epoch) + " differs from reference_date " +
                           format_utc(opt.reference_time) + " (drop reference_date)");
  } else if (std::isfinite(opt.reference_time)) {
    epoch = opt.reference_time;
    dated = true;
  }
  const auto dims = r.ints("NELEM, NPOIN, NDP, 1", 4);
  const std::int32_t nelem = dims[0], npoin = dims[1], ndp = dims[2];
  if (nelem <= 0 || npoin < 3 || ndp < 3 || ndp > 4)
    throw InputError(r.where("NELEM"), "NELEM " + std::to_string(nelem) + ", NPOIN " +
                                           std::to_string(npoin) + ", NDP " + std::to_string(ndp) +
                                           " (ftsim reads 2-D triangles or quads)");
  if (nelem > 50'000'000 || npoin > 50'000'000)
    throw InputError(r.where("NELEM"), "NELEM " + std::to_string(nelem) + ", NPOIN " +
                                           std::to_string(npoin) +
                                           ": beyond what ftsim reads (at most 5e7 elements and "
                                           "nodes: node count limit)");
  const auto ikle = r.ints("IKLE", static_cast<std::size_t>(nelem) * static_cast<std::size_t>(ndp));
  r.ints("IPOBO", static_cast<std::size_t>(npoin));
  std::size_t size = 0;
  m.x = r.reals("X", static_cast<std::size_t>(npoin), size);
  m.y = r.reals("Y", static_cast<std::size_t>(npoin), size);
  for (auto& x : m.x) x += ip[2];
  for (auto& y : m.y) y += ip[3];
  m.cell_offsets.assign(1, 0);
  for (std::int32_t e = 0; e < nelem; ++e) {
    for (std::int32_t k = 0; k < ndp; ++k) {
      const std::int32_t n = ikle[static_cast<std::size_t>(e * ndp + k)];
      if (n < 1 || n > npoin)
        throw InputError(r.where("IKLE"), "element " + std::to_string(e + 1) + " refers to node " +
                                              std::to_string(n) + " of " + std::to_string(npoin));
      m.cell_nodes.push_back(n - 1);
    }
    m.cell_offsets.push_back(static_cast<std::int32_t>(m.cell_nodes.size()));
  }
  auto find = [&](std::initializer_list<const char*> candidates) -> int {
    for (const char* c : candidates)
      for (std::size_t i = 0; i < static_cast<std::size_t>(nbv[0]); ++i)
        if (names[i] == c) return static_cast<int>(i);
    return -1;
  };
  const int i_u = find({"VELOCITY U", "VITESSE U"}), i_v = find({"VELOCITY V", "VITESSE V"});
  const int i_h = find({"WATER DEPTH", "HAUTEUR D'EAU"});
  const int i_s = find({"FREE SURFACE", "SURFACE LIBRE"});
  const int i_b = find({"BOTTOM", "FOND"});
  const bool levels = i_s >= 0 || (i_h >= 0 && i_b >= 0);
  const bool currents = i_u >= 0 && i_v >= 0;
  // Frame by frame, keeping only what the fields need and only the frames of the time window
  // (MeshReadOptions::window_from/_to; a dated file): a frame at or before window_from makes the
  // earlier ones unneeded, a frame after one at or beyond window_to is not kept. Every record is
  // still read (and checked).
  const bool windowed = dated && opt.windowed();
  double first_time = 0, last_time = 0;
  std::size_t n_frames = 0;
  while (!r.at_end()) {
    std::size_t tsize = size;
    const double t = epoch + r.reals("time", 1, tsize)[0];
    if ((levels || currents) && n_frames > 0 && !(t > last_time))
      throw InputError(m.where, "time axis not increasing at frame " + std::to_string(n_frames));
    std::vector<std::vector<double>> fr;  // [var][node]
    for (int v = 0; v < nbv[0]; ++v)
      fr.push_back(
          r.reals(names[static_cast<std::size_t>(v)], static_cast<std::size_t>(npoin), size));
    if (n_frames == 0) {
      first_time = t;
      if (i_b >= 0) {
        m.bed = fr[static_cast<std::size_t>(i_b)];  // BOTTOM is a level (up): negate
        for (double& b : m.bed) b = -b;
      }
    }
    last_time = t;
    ++n_frames;
    if (windowed && !m.times.empty() && m.times.back() >= opt.window_to) continue;
    if (windowed && t <= opt.window_from) {
      m.times.clear();
      m.level.clear();
      m.u_east.clear();
      m.v_north.clear();
    }
    m.times.push_back(t);
    if (levels) {
      std::vector<double> lv(static_cast<std::size_t>(npoin));
      for (std::size_t n = 0; n < lv.size(); ++n)
        lv[n] = i_s >= 0 ? fr[static_cast<std::size_t>(i_s)][n]
                         : fr[static_cast<std::size_t>(i_h)][n] - m.bed[n];
      m.level.push_back(std::move(lv));
    }
    if (currents) {
      m.u_east.push_back(std::move(fr[static_cast<std::size_t>(i_u)]));
      m.v_north.push_back(std::move(fr[static_cast<std::size_t>(i_v)]));
    }
  }
  if (m.times.size() < n_frames) m.record = std::make_pair(first_time, last_time);
  if (i_u >= 0 && i_v >= 0) m.current_method = "depth mean (TELEMAC-2D VELOCITY U, V)";
  if (!levels && !(i_u >= 0 && i_v >= 0)) m.times.clear();  // geometry only: no time axis
  m.undated = !dated && !m.times.empty();
  return m;
}

}  // namespace ftsim
