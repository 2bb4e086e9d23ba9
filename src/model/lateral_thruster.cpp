// Lateral (bow / stern tunnel) thruster: a side force at the thruster's position.
//   T = T_bollard (n / n_max) |n / n_max|     (thrust ~ n^2, the sign of n: n > 0 pushes the
//                                               ship to starboard)
//   Y = f(U / u_jet) T,  K = -z_T Y,  N = x_T Y
// with the momentum-theory jet speed u_jet = sqrt(|T| / (rho pi D^2 / 4)) (actuator disc,
// T = rho A u_jet^2) and f the effectiveness with forward speed U through the water, an optional
// table of the ship file (e.g. read from Brix 1993, Manoeuvring Technical Manual, thruster
// effectiveness vs U / u_jet); without it f = 1 (valid near zero speed only). The rate is the
// actuator of the ship's propeller entry with kind bow / stern (docs/tabular_model.md).
#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/force_components.hpp"

namespace ftsim {

namespace {

class LateralThruster : public ForceComponent {
 public:
  std::string_view name() const override { return name_; }
  int stage() const override { return 0; }
  void bind(const ShipModel& m) override {
    spec_ = m.propellers.at(static_cast<std::size_t>(index));
    name_ = (spec_.kind == PropellerKind::Stern ? "stern_thruster" : "bow_thruster") +
            std::to_string(spec_.id);
  }
  Vec6 forces(const ForceInput& in, ForceScratch&) const override {
    const double n = in.act->rps[static_cast<std::size_t>(index)];
    const double s = n / spec_.max_rps;
    const double t = bollard * s * std::abs(s);
    double f = 1.0;
    if (!speed_factor.empty() && t != 0.0) {
      const double area = 0.25 * units::pi * spec_.diameter * spec_.diameter;
      const double u_jet = std::sqrt(std::abs(t) / (in.env->rho * area));
      f = speed_factor(std::hypot(in.nu_r[kSurge], in.nu_r[kSway]) / u_jet);
    }
    Vec6 out = Vec6::Zero();
    out[kSway] = f * t;
    out[kRoll] = -spec_.z * out[kSway];
    out[kYaw] = spec_.x * out[kSway];
    return out;
  }

  int index = 0;
  double bollard = 0;  // N at max_rps
  math::Table1D speed_factor;

 private:
  PropellerSpec spec_;
  std::string name_ = "bow_thruster";
};

}  // namespace

std::unique_ptr<ForceComponent> make_lateral_thruster(LateralThrusterCoefficients c) {
  auto t = std::make_unique<LateralThruster>();
  t->index = static_cast<int>(c.propeller);
  t->bollard = c.bollard_thrust;
  t->speed_factor = std::move(c.speed_factor);
  return t;
}

}  // namespace ftsim
