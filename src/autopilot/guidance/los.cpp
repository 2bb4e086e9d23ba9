#include "ftsim/autopilot/guidance/los.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"

namespace ftsim::autopilot {

double distance_to_track(const std::vector<Waypoint>& pts, double x, double y) {
  // The distance is the hypot of the nearest segment's offset. The squared offsets order the
  // segments the same way to within rounding (~1e-16), so the hypot is taken only for the
  // segments within a relative 1e-9 of the smallest square, in order: the same segment and
  // value as taking it for all.
  auto offset = [&](std::size_t i, double& ex, double& ey) {
    const double ax = pts[i - 1].x, ay = pts[i - 1].y;
    const double dx = pts[i].x - ax, dy = pts[i].y - ay;
    const double l2 = dx * dx + dy * dy;
    const double s = std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0);
    ex = x - (ax + s * dx);
    ey = y - (ay + s * dy);
  };
  // One pass: the segments within the cut of the smallest square so far are kept (few: the
  // nearest one and those meeting it at a vertex); at the end those within the final cut are
  // the ones the definition takes the hypot of, in order. Too many candidates: a second pass.
  constexpr std::size_t kKeep = 8;
  std::size_t cand[kKeep];
  double cand_ex[kKeep], cand_ey[kKeep], cand_e2[kKeep];
  std::size_t kept = 0;
  bool overflow = false;
  double least2 = std::numeric_limits<double>::infinity();
  // A segment is never nearer than its bounding box: the squared box distances (cheap, no
  // division) bound the offsets from below, and the offset of the segment with the nearest box
  // bounds the smallest one from above. Segments whose box is beyond that bound (with a margin
  // far above rounding) cannot be among the final candidates and are skipped: the candidates,
  // their order and the value are those of the full scan.
  constexpr std::size_t kBoxes = 256;
  double box2[kBoxes];
  const bool boxed = pts.size() > 2 && pts.size() <= kBoxes;
  double upper2 = std::numeric_limits<double>::infinity();
  if (boxed) {
    std::size_t nearest_box = 1;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const double bx0 = std::min(pts[i - 1].x, pts[i].x), bx1 = std::max(pts[i - 1].x, pts[i].x);
      const double by0 = std::min(pts[i - 1].y, pts[i].y), by1 = std::max(pts[i - 1].y, pts[i].y);
      const double ddx = std::max({0.0, bx0 - x, x - bx1});
      const double ddy = std::max({0.0, by0 - y, y - by1});
      box2[i] = ddx * ddx + ddy * ddy;
      if (box2[i] < box2[nearest_box]) nearest_box = i;
    }
    double ex, ey;
    offset(nearest_box, ex, ey);
    const double tol = 1e-9 * (1.0 + std::abs(x) + std::abs(y));
    upper2 = (ex * ex + ey * ey) * (1.0 + 1e-6) + tol * tol;
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (boxed && box2[i] > upper2) continue;  // (NaN boxes are not skipped)
    double ex, ey;
    offset(i, ex, ey);
    const double e2 = ex * ex + ey * ey;
    if (e2 < least2) {
      least2 = e2;
      std::size_t w = 0;  // drop the candidates beyond the new cut
      for (std::size_t j = 0; j < kept; ++j) {
        if (cand_e2[j] > least2 * (1.0 + 1e-9)) continue;
        cand[w] = cand[j];
        cand_ex[w] = cand_ex[j];
        cand_ey[w] = cand_ey[j];
        cand_e2[w] = cand_e2[j];
        ++w;
      }
      kept = w;
    }
    if (e2 > least2 * (1.0 + 1e-9)) continue;
    if (kept == kKeep) {
      overflow = true;
      continue;
    }
    cand[kept] = i;
    cand_ex[kept] = ex;
    cand_ey[kept] = ey;
    cand_e2[kept] = e2;
    ++kept;
  }
  const double cut = least2 * (1.0 + 1e-9);
  double best = std::numeric_limits<double>::infinity();
  double signed_best = 0;
  auto consider = [&](std::size_t i, double ex, double ey) {
    const double d = std::hypot(ex, ey);
    if (d < best) {
      best = d;
      // + = starboard of the segment's direction (beyond a segment end: side of its line)
      const double ax = pts[i - 1].x, ay = pts[i - 1].y;
      const double dx = pts[i].x - ax, dy = pts[i].y - ay;
      const double side = dx * (y - ay) - dy * (x - ax);
      signed_best = side < 0 ? -d : d;
    }
  };
  if (!overflow) {
    for (std::size_t j = 0; j < kept; ++j)
      if (!(cand_e2[j] > cut)) consider(cand[j], cand_ex[j], cand_ey[j]);
    return signed_best;
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    double ex, ey;
    offset(i, ex, ey);
    if (ex * ex + ey * ey > cut) continue;
    consider(i, ex, ey);
  }
  return signed_best;
}

double look_ahead_distance(double cross_track, double c, double lpp) {
  const double a = std::abs(cross_track);
  const double r = a + c * lpp;     // radius of the LOS circle around the ship
  return std::sqrt(r * r - a * a);  // thesis (4.15)
}

LosGuidance::LosGuidance(std::vector<Waypoint> points, LosSettings s)
    : pts_(std::move(points)), s_(s) {
  if (pts_.size() < 2) throw InputError("LOS guidance needs a track of at least 2 waypoints");
  if (!(s_.lpp > 0) || !(s_.c_look_ahead > 0) || !(s_.omega > 0))
    throw InputError("LOS guidance needs L > 0, cLookAhead > 0 and WaypointSelect > 0");
  cum_.assign(pts_.size(), 0.0);
  for (std::size_t i = 1; i < pts_.size(); ++i)
    cum_[i] = cum_[i - 1] + std::hypot(pts_[i].x - pts_[i - 1].x, pts_[i].y - pts_[i - 1].y);
}

bool LosGuidance::collinear_at(std::size_t k) const {
  if (k + 1 >= pts_.size()) return false;
  const double ax = pts_[k].x - pts_[k - 1].x, ay = pts_[k].y - pts_[k - 1].y;
  const double bx = pts_[k + 1].x - pts_[k].x, by = pts_[k + 1].y - pts_[k].y;
  const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
  const double sin_turn = (ax * by - ay * bx) / (la * lb);
  const double cos_turn = (ax * bx + ay * by) / (la * lb);
  return cos_turn > 0 && std::abs(sin_turn) < s_.collinear_tol;
}

LosOutput LosGuidance::update(double x, double y) {
  LosOutput out;
  const double rk = acceptance_radius();
  const std::size_t last = pts_.size() - 1;
  // Switching loop: evaluate against the current waypoint, advance while a rule says so.
  double tx = 0, ty = 0, seg = 0, s_along = 0, xa = 0, ya = 0, dist_a_k = 0;
  for (;;) {
    const Waypoint& p0 = pts_[k_ - 1];
    const Waypoint& p1 = pts_[k_];
    seg = std::hypot(p1.x - p0.x, p1.y - p0.y);
    tx = (p1.x - p0.x) / seg;
    ty = (p1.y - p0.y) / seg;
    s_along = (x - p0.x) * tx + (y - p0.y) * ty;  // (4.12)-(4.13): A = P0 + s t
    xa = p0.x + s_along * tx;
    ya = p0.y + s_along * ty;
    dist_a_k = seg - s_along;  // |A P_k| signed (negative once A has passed P_k)
    if (k_ == last) break;
    bool advance = false;
    if (collinear_at(k_)) {
      advance = dist_a_k <= rk;  // |A P_k| <= R_k
    } else {
      advance = std::hypot(x - p1.x, y - p1.y) < 2.0 * rk;  // |P P_k| < 2 R_k
    }
    if (dist_a_k < 0) advance = true;  // ftsim: foot beyond P_k
    if (!advance) break;
    ++k_;
    ++out.passed;
    out.switched = true;
  }
  const Waypoint& pk = pts_[k_];
  out.waypoint = k_;
  // (4.25): determinant of (t, P - A); positive = starboard of the track (north-east frame).
  out.cross_track = tx * (y - ya) - ty * (x - xa);
  out.along_track = cum_[k_ - 1] + s_along;
  out.track_distance = distance_to_track(pts_, x, y);
  out.segment_course = std::atan2(ty, tx);
  const double la = look_ahead_distance(out.cross_track, s_.c_look_ahead, s_.lpp);
  out.look_ahead = la;
  if (k_ < last && la > dist_a_k) {
    // (4.21)-(4.23): carry the LOS point onto the next segment.
    const Waypoint& pn = pts_[k_ + 1];
    const double l2 = std::hypot(pn.x - pk.x, pn.y - pk.y);
    const double rest = la - dist_a_k;
    out.x_los = pk.x + (pn.x - pk.x) / l2 * rest;
    out.y_los = pk.y + (pn.y - pk.y) / l2 * rest;
  } else {
    // (4.16)-(4.17); on the last segment the line is extended beyond the last waypoint.
    out.x_los = xa + tx * la;
    out.y_los = ya + ty * la;
  }
  out.psi_los = std::atan2(out.y_los - y, out.x_los - x);  // (4.18), four-quadrant
  const double end = s_.end_distance > 0 ? std::min(s_.end_distance, cum_[last]) : cum_[last];
  out.finished = out.along_track >= end;
  return out;
}

}  // namespace ftsim::autopilot
