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
#include "ftsim/model/ship_loader.hpp"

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

const ComponentRegistrar kReg("lateral_thruster", [](const io::XmlSection& sec,
                                                     const ShipModel& m) {
  auto c = std::make_unique<LateralThruster>();
  const auto id = sec.attribute("propeller");
  if (!id) throw InputError(sec.where(), "lateral_thruster needs a propeller=\"<id>\" attribute");
  const long k = io::parse_integer(*id, sec.where());
  if (k < 1 || k > static_cast<long>(m.propellers.size()))
    throw InputError(sec.where(), "propeller " + *id + " is not defined in the ship");
  const PropellerSpec& p = m.propellers[static_cast<std::size_t>(k - 1)];
  if (p.kind != PropellerKind::Bow && p.kind != PropellerKind::Stern)
    throw InputError(sec.where(), "lateral_thruster on propeller " + *id +
                                      ", whose kind is not bow or stern (set <coeff name=\"kind\" "
                                      "type=\"string\" value=\"bow\"/> in the <propeller>)");
  c->index = static_cast<int>(k - 1);
  c->bollard = sec.real("bollard_thrust", "N", "N");
  if (!(c->bollard > 0)) throw InputError(sec.where(), "bollard_thrust must be > 0");
  if (const io::XmlTable* t = sec.find_table("speed_factor")) {
    math::Axis a;
    a.name = "speed_factor:U/u_jet";
    a.breakpoints = t->column("U/u_jet", "-");
    c->speed_factor = math::Table1D(a, t->column("factor", "-"), t->where());
  }
  return std::unique_ptr<ForceComponent>(std::move(c));
});

}  // namespace

}  // namespace ftsim
