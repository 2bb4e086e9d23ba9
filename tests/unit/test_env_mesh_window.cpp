// Meshes read for a time window only (issue 23 item 6, MeshReadOptions::window_from/_to): on the
// real multi-frame files of ../shared/data/waterways (FVCOM SF Bay, 10 hourly frames; AdH San
// Diego UGRID, 49 frames; TELEMAC Mersey SELAFIN, 2 frames 12.4 h apart) the windowed read keeps
// exactly the frames that bracket the window, with the values of the whole read bit for bit, and
// names the file's own record when asked for a time it left out.
#include <gtest/gtest.h>

#include <string>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/environment/mesh_data.hpp"

using namespace ftsim;

namespace {

std::string data(const std::string& rel) {
  return std::string(FTSIM_SOURCE_DIR) + "/../shared/data/waterways/" + rel;
}

struct WindowCase {
  const char* name;
  std::string file;
  MeshReadOptions opt;
};

std::vector<WindowCase> cases() {
  std::vector<WindowCase> c;
  c.push_back({"fvcom", data("sf_central_bay/sfbofs_fvcom_20240523.nc"), {}});
  MeshReadOptions sd;
  sd.crs = "EPSG:32611";
  sd.bed_variable = "elevation";
  sd.bed_positive = "up";
  sd.total_depth_variable = "depth";
  c.push_back({"ugrid", data("san_diego_bay/adh_san_diego_ugrid.nc"), sd});
  MeshReadOptions slf;
  slf.crs = "EPSG:27700";
  slf.reference_time = parse_utc("2020-01-01T00:00:00Z");
  c.push_back({"selafin", data("selafin/f2d_mersey.slf"), slf});
  return c;
}

void expect_same_frames(const MeshData& whole, const MeshData& part, std::size_t first,
                        const char* name) {
  for (std::size_t k = 0; k < part.times.size(); ++k) {
    EXPECT_EQ(part.times[k], whole.times[first + k]) << name;
    if (whole.has_level()) {
      EXPECT_EQ(part.level[k], whole.level[first + k]) << name << " " << k;
    }
    if (whole.has_current()) {
      EXPECT_EQ(part.u_north[k], whole.u_north[first + k]) << name << " " << k;
      EXPECT_EQ(part.v_east[k], whole.v_east[first + k]) << name << " " << k;
    }
  }
  EXPECT_EQ(part.bed, whole.bed) << name;
  EXPECT_EQ(part.record_first, whole.times.front()) << name;
  EXPECT_EQ(part.record_last, whole.times.back()) << name;
}

}  // namespace

TEST(EnvMeshWindow, FramesInWindowBracketTheWindow) {
  const std::vector<double> t = {0, 10, 20, 30, 40};
  auto range = [&](double a, double b) {
    const FrameRange r = frames_in_window(t, a, b);
    return std::make_pair(r.first, r.last);
  };
  EXPECT_EQ(range(15, 25), std::make_pair(std::size_t{1}, std::size_t{4}));
  EXPECT_EQ(range(10, 30), std::make_pair(std::size_t{1}, std::size_t{4}));  // on frames
  EXPECT_EQ(range(-5, 5), std::make_pair(std::size_t{0}, std::size_t{2}));
  EXPECT_EQ(range(35, 99), std::make_pair(std::size_t{3}, std::size_t{5}));
  EXPECT_EQ(range(-1e300, 1e300), std::make_pair(std::size_t{0}, std::size_t{5}));
  EXPECT_EQ(frames_in_window({}, 0, 1).size(), 0u);
}

TEST(EnvMeshWindow, EachReaderKeepsTheBracketingFramesWithTheWholeReadsValues) {
  for (const auto& c : cases()) {
    const auto whole = load_mesh(c.file, c.opt);
    ASSERT_GE(whole->times.size(), 2u) << c.name;
    const std::size_t n = whole->times.size();
    // A window inside one interval (or two, where there are enough frames): its bracket only.
    const std::size_t k = n >= 6 ? 2 : 0;
    const std::size_t k_end = n >= 6 ? 4 : 1;
    MeshReadOptions o = c.opt;
    o.window_from = whole->times[k] + 1.0;
    o.window_to = whole->times[k_end] - 1.0;
    const auto part = load_mesh(c.file, o);
    ASSERT_EQ(part->times.size(), k_end - k + 1) << c.name;
    expect_same_frames(*whole, *part, k, c.name);
    // The same interpolation inside the window.
    std::size_t kw = 0, kp = 0;
    double ww = 0, wp = 0;
    const double t = 0.5 * (o.window_from + o.window_to);
    whole->bracket(t, kw, ww);
    part->bracket(t, kp, wp);
    EXPECT_EQ(kw, kp + k) << c.name;
    EXPECT_EQ(ww, wp) << c.name;
    if (k_end + 1 < n) {
      // A time the window left out: refused, naming the file's whole record.
      try {
        part->bracket(whole->times[k_end + 1], kp, wp);
        ADD_FAILURE() << c.name << ": no error";
      } catch (const SimulationError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("the file has " + format_utc(whole->times.front())), std::string::npos)
            << m;
      }
    }
  }
}

TEST(EnvMeshWindow, AWindowBeyondEitherEndKeepsTheEndFrames) {
  for (const auto& c : cases()) {
    const auto whole = load_mesh(c.file, c.opt);
    MeshReadOptions o = c.opt;
    o.window_from = whole->times.back() + 3600;
    o.window_to = whole->times.back() + 7200;
    const auto late = load_mesh(c.file, o);
    ASSERT_EQ(late->times.size(), 1u) << c.name;
    expect_same_frames(*whole, *late, whole->times.size() - 1, c.name);
    // One frame left by the window is not a steady field: the window's times are refused as
    // the whole file's are (no silent hold of the last frame).
    std::size_t k = 0;
    double w = 0;
    EXPECT_THROW(late->bracket(o.window_from, k, w), SimulationError) << c.name;
    EXPECT_THROW(whole->bracket(o.window_from, k, w), SimulationError) << c.name;
    o.window_from = whole->times.front() - 7200;
    o.window_to = whole->times.front() - 3600;
    const auto early = load_mesh(c.file, o);
    ASSERT_EQ(early->times.size(), 1u) << c.name;
    expect_same_frames(*whole, *early, 0, c.name);
  }
}
