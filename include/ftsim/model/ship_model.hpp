#pragma once
// The ship model: constant after load, shared read-only by every run and thread (model constant,
// state separate). It is the particulars, the actuator layout, and a list of force components
// (hull, propellers, rudders, hydrostatics, squat, banks, wind, ...), each with one job.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/core/types.hpp"
#include "ftsim/environment/sample.hpp"
#include "ftsim/math/table.hpp"

namespace ftsim {

struct Particulars {
  std::string name;
  double lpp = 0;         // length between perpendiculars (m)
  double beam = 0;        // B (m)
  double draft = 0;       // mean draft T_M (m)
  double draft_fore = 0;  // T_F (m)
  double draft_aft = 0;   // T_A (m)
  double volume = 0;      // displacement volume (m3)
  double mass = 0;        // m (kg) = rho * volume
  double rho = 1025.0;    // design water density (kg/m3)
  double xg = 0;          // centre of gravity forward of midship (m)
  double zg = 0;  // centre of gravity below the waterline (m, z down: KG above keel -> zg = T - KG)
  double ixx = 0, iyy = 0, izz = 0, ixz = 0;  // moments of inertia ABOUT THE ORIGIN (kg m2)
  double waterplane_area = 0;                 // A_w (m2)
  double gm_t = 0;                            // transverse metacentric height (m)
  double gm_l = 0;                            // longitudinal metacentric height (m)
  double scale = 1.0;                         // lambda: 1 for full scale, 75 for a 1/75 model
  double block_coefficient() const { return volume / (lpp * beam * draft); }
};

struct RudderSpec {
  int id = 0;
  double x = 0, y = 0, z = 0;  // position of the rudder stock / centre of pressure (m), body axes
  double area = 0;             // A_R (m2)
  double span = 0;             // H_R (m)
  double max_angle = 0;        // rad
  double max_rate = 0;         // rad/s at status 2 (normal)
  double delay = 0;  // steering dead time (s): the gear acts on the order given this long ago
};

/// What a <propeller> entry is: a main propeller (thrust, thesis 3.68) or a lateral tunnel
/// thruster at the bow or the stern (component lateral_thruster; its rate is never set by the
/// engine or speed orders: the speed controllers and the self-propulsion solver act on the main
/// propellers only).
enum class PropellerKind { Main, Bow, Stern };

/// How a main propeller's thrust is set: by its rate (fixed pitch), or by its blade pitch at a
/// constant shaft rate (controllable pitch, CPP; thesis 10.2.2.2: the autopilot's `toeren` cell
/// is then a telegraph position). Ship file coeff `pitch_control` = fixed | cpp.
enum class PitchControl { Fixed, Cpp };

struct PropellerSpec {
  int id = 0;
  PropellerKind kind = PropellerKind::Main;
  bool is_main() const { return kind == PropellerKind::Main; }
  double x = 0, y = 0, z = 0;  // propeller position (m), body axes
  double diameter = 0;         // D_P (m)
  double max_rps = 0;          // n_max (1/s)
  double max_rps_rate = 0;     // engine acceleration limit (1/s^2)
  bool right_handed = true;    // seen from aft, turning clockwise going ahead
  PitchControl pitch_control = PitchControl::Fixed;
  bool is_cpp() const { return pitch_control == PitchControl::Cpp; }
  /// P/D at 0.7 R of the blades the open-water tables were measured with (a CPP: required; a
  /// fixed-pitch propeller: documentation only, 0 when not given).
  double design_pitch_ratio = 0;
  double shaft_rps = 0;       // CPP: the constant shaft rate (1/s)
  double max_pitch_rate = 0;  // CPP: pitch actuator rate limit (P/D per second)
};

/// One engine telegraph position (ship file <engine><table name="telegraph">): the rate the
/// engine order gives at the ship's own scale (the thesis's PMTC picks among these, 7.2.1).
struct TelegraphPosition {
  int position = 0;     // 1 = full ahead, ... (file order)
  std::string name;     // e.g. "half", from telegraph_names when given
  double rps = 0;       // 1/s at the scale of this ship file (a CPP ship: the shaft rate)
  double fraction = 0;  // of full ahead
  /// P/D of a controllable-pitch propeller at this position (column pitch_ratio; NaN without).
  double pitch_ratio = std::numeric_limits<double>::quiet_NaN();
};

/// Instantaneous actuator values (the states, not the commands).
struct Actuators {
  std::vector<double> rudder;  // rad, positive = starboard helm (turns the ship to starboard)
  std::vector<double> rps;     // propeller rate (1/s)
  /// Blade pitch ratio P/D of each propeller: the actuator state of a controllable-pitch
  /// propeller (its rate stays at shaft_rps). May be empty on a ship without one; a fixed-pitch
  /// propeller's entry is not read.
  std::vector<double> pitch = {};
};

/// A table axis of a ship and its id: equal axes (math::same_axis) of all the ship's tables get
/// one id when the components are bound (ShipModel::axis_ref), so a bracket located on one
/// serves every table on an equal axis (ForceScratch::locate). id -1: located every time.
struct AxisRef {
  int id = -1;
  const math::Axis* axis = nullptr;
  const math::AxisIndex* index = nullptr;
};

/// Per-evaluation values that one component computes and a later one needs (propeller loading
/// for the rudder inflow, for instance). Sized by the ship model.
struct ForceScratch {
  std::vector<double> thrust;         // T_P of each propeller (N)
  std::vector<double> advance_angle;  // eps* of each propeller (rad)
  std::vector<double> inflow_speed;   // axial inflow to each propeller u_P (m/s)
  /// Set (by the dynamics, only for evaluations that are recorded) to room for the terms of the
  /// component being evaluated (ForceComponent::term_names()); the component writes each term.
  Vec6* terms = nullptr;
  void resize(std::size_t n_prop) {
    thrust.assign(n_prop, 0.0);
    advance_angle.assign(n_prop, 0.0);
    inflow_speed.assign(n_prop, 0.0);
    angles_seen_ = 0;
  }
  /// std::atan2(y, x), bit for bit, remembering the last few arguments of this evaluation: twin
  /// propellers at the same x and rate have the same inflow angles (beta_P, phi*), taken once.
  /// math::locate(*a.axis, *a.index, x), bit for bit, remembering the last argument located on
  /// each axis id: hull, propellers and rudders at the same T/h (or angle) locate it once per
  /// evaluation, and an argument unchanged since the last evaluation is not located again (the
  /// bracket is a function of the axis and the argument's bits only).
  math::Bracket locate(const AxisRef& a, double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    if (a.id < 0 || static_cast<std::size_t>(a.id) >= brackets.size())
      return math::locate(*a.axis, *a.index, x);
    BracketMemo& m = brackets[static_cast<std::size_t>(a.id)];
    if (!m.valid || m.x != bits) m = {bits, math::locate(*a.axis, *a.index, x), true};
    return m.bracket;
  }
  /// Room for the brackets of `n_axes` axis ids (ShipModel::axis_count()); without it locate()
  /// locates every time.
  void reserve_axes(std::size_t n_axes) { brackets.assign(n_axes, BracketMemo{}); }
  double atan2(double y, double x) {
    const auto by = std::bit_cast<std::uint64_t>(y), bx = std::bit_cast<std::uint64_t>(x);
    const int n = angles_seen_ < kAngleMemo ? angles_seen_ : kAngleMemo;
    for (int k = 0; k < n; ++k)
      if (angle_memo_[k].y == by && angle_memo_[k].x == bx) return angle_memo_[k].value;
    const double v = std::atan2(y, x);
    angle_memo_[angles_seen_ % kAngleMemo] = {by, bx, v};
    ++angles_seen_;
    return v;
  }

 private:
  static constexpr int kAngleMemo = 4;
  struct AngleMemo {
    std::uint64_t y = 0, x = 0;  // the arguments' bits (+0 and -0 differ in atan2)
    double value = 0;
  };
  AngleMemo angle_memo_[kAngleMemo];
  int angles_seen_ = 0;
  struct BracketMemo {
    std::uint64_t x = 0;  // the argument's bits
    math::Bracket bracket;
    bool valid = false;
  };
  std::vector<BracketMemo> brackets;  // by axis id
};

/// Everything a force component may read.
struct ForceInput {
  double t = 0;
  Vec6 eta = Vec6::Zero();   // earth frame position/attitude
  Vec6 nu = Vec6::Zero();    // body velocity over ground
  Vec6 nu_r = Vec6::Zero();  // body velocity relative to the water (hydrodynamics use this)
  const Actuators* act = nullptr;
  const EnvironmentSample* env = nullptr;
};

class ShipModel;

/// Heave/roll/pitch added masses and linear damping: which component gives them (one place
/// decides, docs/tabular_model.md). Bits of ForceComponent::provides().
enum VerticalTerm : unsigned {
  kHeaveAddedMass = 1u << 0,
  kRollAddedMass = 1u << 1,
  kPitchAddedMass = 1u << 2,
  kHeaveDamping = 1u << 3,
  kRollDamping = 1u << 4,
  kPitchDamping = 1u << 5,
};
/// Names of the VerticalTerm bits, in bit order (e.g. "heave added mass").
const char* vertical_term_name(unsigned bit);

/// One force/moment contributor. Forces act at the body origin (midship) in body axes.
class ForceComponent {
 public:
  virtual ~ForceComponent() = default;
  /// Output name of the force term (e.g. "hull", "propeller1", "rudder2", "bank").
  virtual std::string_view name() const = 0;
  /// Acceleration-proportional (added-mass) part: tau_a = -A nu_r_dot; add A into `mass`.
  virtual void add_mass(const ForceInput&, Mat6& /*mass*/) const {}
  /// Everything else. Components run in model order (propellers before rudders).
  virtual Vec6 forces(const ForceInput& in, ForceScratch& scratch) const = 0;
  /// Called once when the component is added to a model (e.g. to take the particulars).
  virtual void bind(const ShipModel&) {}
  /// The deepest-water-to-shallowest range its tables cover ends at this T/h (infinity = no
  /// depth tables). Beyond it the tables are clamped: a start there is refused (run guards).
  virtual double max_t_over_h() const { return std::numeric_limits<double>::infinity(); }
  /// Evaluation stage: producers of ForceScratch values (propellers, 0) run before the
  /// components that read them (rudders, 2); everything else is 1. ShipModel orders by stage.
  virtual int stage() const { return 1; }
  /// Whether forces() reads the lateral depth profile of EnvironmentSample::bank (bank forces,
  /// channel blockage): the environment samples it only for a model with such a component.
  virtual bool reads_bank_profile() const { return false; }
  /// Names of the terms forces() is the sum of, for the output columns ("beta", "damping",
  /// ...); empty when the component is a single term. When ForceScratch::terms is set, forces()
  /// writes term k there (the terms sum to the returned force, except the acceleration term).
  virtual std::vector<std::string> term_names() const { return {}; }
  /// The VerticalTerm bits this component gives (a ship where two components give the same
  /// one is refused at load: it would be counted twice).
  virtual unsigned provides() const { return 0; }
  /// Forces that depend on the accelerations other than linearly through the added mass
  /// (retardation, thesis 3.52-3.53, with |v_dot|). The dynamics solves once without them,
  /// evaluates them with that nu_dot (relative to the water) and solves again. The result is
  /// the instantaneous value; with a kernel (acceleration_kernel()) the dynamics applies
  /// F(t) = integral_0^T k(s) F_inst(t - s) ds over the recorded history.
  virtual bool has_acceleration_forces() const { return false; }
  virtual Vec6 acceleration_forces(const ForceInput&, const Vec6& /*nu_r_dot*/) const {
    return Vec6::Zero();
  }
  /// Kernel k(s) (1/s, unit integral) over the time lag s, or nullptr (instantaneous).
  virtual const math::Table1D* acceleration_kernel() const { return nullptr; }
  /// Index of the acceleration term in term_names() (-1: none or not listed).
  virtual int acceleration_term() const { return -1; }
};

class ShipModel {
 public:
  Particulars particulars;
  std::vector<RudderSpec> rudders;
  std::vector<PropellerSpec> propellers;
  std::vector<TelegraphPosition> telegraph;  // empty when the ship file has no <engine> table
  std::string source_dir;                    // folder the model was loaded from
  std::string provenance;                    // where the data come from (cited in the ship file)

  void add_component(std::unique_ptr<ForceComponent> c);
  const std::vector<std::unique_ptr<ForceComponent>>& components() const { return components_; }
  const ForceComponent* find_component(std::string_view name) const;
  /// The smallest max_t_over_h() of the components: tables cover T/h in [0, this].
  double max_t_over_h() const;
  /// Whether any component reads the banks' lateral depth profile.
  bool reads_bank_profile() const { return reads_profile_; }
  /// Set the rate of every main propeller to n (lateral thrusters keep theirs).
  void set_main_rps(std::vector<double>& rps, double n) const {
    for (std::size_t i = 0; i < rps.size() && i < propellers.size(); ++i)
      if (propellers[i].is_main()) rps[i] = n;
  }
  /// Whether the main propellers are controllable-pitch (load_ship refuses a ship that mixes
  /// controllable- and fixed-pitch main propellers).
  bool has_cpp() const {
    for (const auto& p : propellers)
      if (p.is_main() && p.is_cpp()) return true;
    return false;
  }
  /// Thesis 10.2.2.2: the `toeren` cell of a controllable-pitch propeller is a telegraph
  /// position. Its pitch ratio; an InputError at `where` when `cell` is not a whole number or no
  /// position of the ship's telegraph table (the message lists the valid ones).
  double telegraph_pitch_ratio(double cell, const SourceLocation& where) const;
  /// "1 (P/D 1.0), 2 (P/D 0.8), ..." for messages.
  std::string telegraph_pitch_list() const;
  /// Design pitch ratios of the propellers (the pitch state a run starts from before
  /// self-propulsion or orders set it).
  std::vector<double> design_pitch() const {
    std::vector<double> p;
    for (const auto& pr : propellers) p.push_back(pr.design_pitch_ratio);
    return p;
  }
  /// Mean |rate| of the main propellers (0 without).
  double mean_main_rps(const std::vector<double>& rps) const {
    double s = 0;
    int k = 0;
    for (std::size_t i = 0; i < rps.size() && i < propellers.size(); ++i)
      if (propellers[i].is_main()) s += std::abs(rps[i]), ++k;
    return k ? s / k : 0.0;
  }

  /// Rigid-body mass matrix about the origin (Fossen 2011, 3.44), with r_g = (xg, 0, zg).
  Mat6 rigid_body_mass() const;
  /// Rigid-body Coriolis/centripetal forces c_RB(nu) (the nonlinear part of thesis 3.39-3.44).
  Vec6 rigid_body_coriolis(const Vec6& nu) const;

  /// The id of `axis` (with its index, both owned by a component of this model, alive as long
  /// as the model): equal axes get one id. Called by the components' bind(), at load.
  AxisRef axis_ref(const math::Axis& axis, const math::AxisIndex& index) const;
  /// The number of axis ids (ForceScratch::reserve_axes).
  std::size_t axis_count() const { return axes_.size(); }

  double weight() const { return particulars.mass * units_g(); }
  static constexpr double units_g() { return 9.80665; }

 private:
  std::vector<std::unique_ptr<ForceComponent>> components_;
  bool reads_profile_ = false;
  // One representative axis per id (axis_ref). Filled while the components are bound (load,
  // one thread), read-only afterwards.
  mutable std::vector<const math::Axis*> axes_;
};

}  // namespace ftsim
