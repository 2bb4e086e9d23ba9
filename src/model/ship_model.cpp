#include "ftsim/model/ship_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ftsim {

std::string ShipModel::telegraph_pitch_list() const {
  std::string list;
  for (const auto& t : telegraph) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%d (P/D %.4g)", t.position, t.pitch_ratio);
    list += (list.empty() ? "" : ", ") + std::string(buf);
  }
  return list.empty() ? "none: the ship has no <engine> telegraph table" : list;
}

double ShipModel::telegraph_pitch_ratio(double cell, const SourceLocation& where) const {
  const std::string why =
      ": a controllable-pitch propeller's toeren cell is a telegraph position, not a rate "
      "(thesis 10.2.2.2); the ship's positions are " +
      telegraph_pitch_list();
  if (!(std::abs(cell) < 1e9) || cell != std::round(cell))
    throw InputError(where,
                     "telegraph position " + std::to_string(cell) + " is not a whole number" + why);
  const int pos = static_cast<int>(cell);
  for (const auto& t : telegraph)
    if (t.position == pos && std::isfinite(t.pitch_ratio)) return t.pitch_ratio;
  throw InputError(where, "telegraph position " + std::to_string(pos) +
                              " is not in the ship's "
                              "telegraph table" +
                              why);
}

const char* vertical_term_name(unsigned bit) {
  switch (bit) {
    case kHeaveAddedMass:
      return "heave added mass";
    case kRollAddedMass:
      return "roll added inertia";
    case kPitchAddedMass:
      return "pitch added inertia";
    case kHeaveDamping:
      return "heave damping";
    case kRollDamping:
      return "roll damping";
    case kPitchDamping:
      return "pitch damping";
    default:
      return "?";
  }
}

AxisRef ShipModel::axis_ref(const math::Axis& axis, const math::AxisIndex& index) const {
  for (std::size_t k = 0; k < axes_.size(); ++k)
    if (math::same_axis(*axes_[k], axis)) return {static_cast<int>(k), &axis, &index};
  axes_.push_back(&axis);
  return {static_cast<int>(axes_.size() - 1), &axis, &index};
}

void ShipModel::add_component(std::unique_ptr<ForceComponent> c) {
  c->bind(*this);
  // Dependency order whatever the file order: a producer (propeller) goes before the first
  // consumer (rudder) already in the list; everything else keeps the file's order.
  auto at = components_.end();
  if (c->stage() == 0)
    for (auto it = components_.begin(); it != components_.end(); ++it)
      if ((*it)->stage() == 2) {
        at = it;
        break;
      }
  reads_profile_ = reads_profile_ || c->reads_bank_profile();
  components_.insert(at, std::move(c));
}

double ShipModel::max_t_over_h() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& c : components_) m = std::min(m, c->max_t_over_h());
  return m;
}

const ForceComponent* ShipModel::find_component(std::string_view name) const {
  for (const auto& c : components_)
    if (c->name() == name) return c.get();
  return nullptr;
}

Mat6 ShipModel::rigid_body_mass() const {
  const auto& p = particulars;
  const Vec3 rg(p.xg, 0.0, p.zg);
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = p.mass * Mat3::Identity();
  M.topRightCorner<3, 3>() = -p.mass * skew(rg);
  M.bottomLeftCorner<3, 3>() = p.mass * skew(rg);
  Mat3 I;
  I << p.ixx, 0, -p.ixz, 0, p.iyy, 0, -p.ixz, 0, p.izz;
  M.bottomRightCorner<3, 3>() = I;
  return M;
}

Vec6 ShipModel::rigid_body_coriolis(const Vec6& nu) const {
  // Newton-Euler about the origin: c = [m w x v + m w x (w x r_g); m r_g x (w x v) + w x I w].
  // Component-wise this is thesis (3.39)-(3.44) with y_G = 0.
  const auto& p = particulars;
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  const Vec3 rg(p.xg, 0.0, p.zg);
  Mat3 I;
  I << p.ixx, 0, -p.ixz, 0, p.iyy, 0, -p.ixz, 0, p.izz;
  Vec6 c;
  c.head<3>() = p.mass * (w.cross(v) + w.cross(w.cross(rg)));
  c.tail<3>() = p.mass * rg.cross(w.cross(v)) + w.cross(I * w);
  return c;
}

}  // namespace ftsim
