// Force component `wind`: wind force and moment from windage coefficient tables in the style of
// Isherwood (1972) / Fujiwara et al. (1998):
//   X = 1/2 rho_a V_a^2 A_F C_X(gamma),  Y = 1/2 rho_a V_a^2 A_L C_Y(gamma),
//   N = 1/2 rho_a V_a^2 A_L L_OA C_N(gamma)
// with the apparent wind speed V_a and angle gamma (direction the apparent wind COMES FROM,
// relative to the bow, positive from starboard; 0 = head wind). Coefficients are given for
// gamma = 0..180 deg in body-axis signs (X forward, Y starboard, N bow to starboard) and
// mirrored for the port side: C_X(-g) = C_X(g), C_Y(-g) = -C_Y(g), C_N(-g) = -C_N(g).
//
//   <component type="wind">
//     <coeff name="frontal_area" unit="m2" value="..."/> <coeff name="lateral_area" unit="m2" .../>
//     <coeff name="length" unit="m" value="..."/>  (L_OA for the moment; default L_PP)
//     <table name="windage"> <col name="angle" unit="deg"/> <col name="cx"/> <col name="cy"/>
//       <col name="cn"/> <row>0; -0.6; 0; 0</row> ... </table>
//   </component>
#include <cmath>
#include <numbers>

#include "ftsim/math/table.hpp"
#include "ftsim/model/force_components.hpp"

namespace ftsim {
namespace {

class WindComponent : public ForceComponent {
 public:
  WindComponent(double af, double al, double len, math::Table1D cx, math::Table1D cy,
                math::Table1D cn)
      : af_(af), al_(al), len_(len), cx_(std::move(cx)), cy_(std::move(cy)), cn_(std::move(cn)) {}
  std::string_view name() const override { return "wind"; }
  Vec6 forces(const ForceInput& in, ForceScratch&) const override {
    Vec6 tau = Vec6::Zero();
    if (!in.env || in.env->wind_speed <= 0) return tau;
    const double psi = in.eta[kYaw];
    // True wind velocity (blowing towards), earth frame, then body frame; minus ship velocity.
    const double wn = -in.env->wind_speed * std::cos(in.env->wind_from);
    const double we = -in.env->wind_speed * std::sin(in.env->wind_from);
    const double c = std::cos(psi), s = std::sin(psi);
    const double ax = c * wn + s * we - in.nu[kSurge];
    const double ay = -s * wn + c * we - in.nu[kSway];
    const double va2 = ax * ax + ay * ay;
    if (va2 <= 0) return tau;
    const double gamma = std::atan2(-ay, -ax);  // coming from, relative to the bow
    const double g = std::abs(gamma), sg = gamma < 0 ? -1.0 : 1.0;
    const double q = 0.5 * in.env->rho_air * va2;
    tau[kSurge] = q * af_ * cx_(g);
    tau[kSway] = q * al_ * sg * cy_(g);
    tau[kYaw] = q * al_ * len_ * sg * cn_(g);
    return tau;
  }

 private:
  double af_, al_, len_;
  math::Table1D cx_, cy_, cn_;
};

}  // namespace

std::unique_ptr<ForceComponent> make_wind_component(WindageCoefficients c) {
  return std::make_unique<WindComponent>(c.frontal_area, c.lateral_area, c.length, std::move(c.cx),
                                         std::move(c.cy), std::move(c.cn));
}

}  // namespace ftsim
