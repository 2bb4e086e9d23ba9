#pragma once
// The prediction model of the PMTC (thesis 7.2.1, Fig. 7.3): from a COPY of the measured state,
// the ship's own model (ShipDynamics on the run's ShipModel and Environment, so currents, depth
// and banks are sampled at the predicted positions) is integrated over the horizon for one
// control action (rudder order, propeller rate), with an integrator from the project's registry
// (make_integrator). The main run is never disturbed: model and environment are read-only, the
// state and the actuators are copies, and each predictor owns its integrator.
//
// Actuators over the horizon follow the run's actuator model (Simulation::run): every rudder
// executes the order given `delay` s earlier (orders given before the decision are still in the
// pipeline and are replayed), moving at its rate limit (status 1 half rate, 0 defect); the
// propellers move to the candidate rate at max_rps_rate (or at once).
//
// Model "horizontal" (default): surge, sway and yaw are integrated with all force components;
// heave, roll and pitch are held at their measured values (w = p = q = 0). This lets the
// prediction take steps of 20 s (the heave/pitch periods of ~10 s would need < 3 s with RK4);
// against the full 6-DOF model at 0.1 s the predicted eta differ by <= 0.15 m (midship) and
// 0.30 m (FP/AP) over 90 s in the canal (test_pmtc.cpp, bench_pmtc.cpp, docs/autopilot.md).
// Model "full": all six degrees of freedom.
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/autopilot/guidance/los.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/integrator.hpp"

namespace ftsim::autopilot {

struct PredictorSettings {
  double step = 20.0;              // largest integration step (s)
  std::string integrator = "rk4";  // registry name
  bool full_6dof = false;
};

/// The cost (7.1) C = c_F eta_F^2 + c_M eta_M^2 + c_A eta_A^2 (+ the speed-term extension).
struct PmtcWeights {
  double c_fore = 1, c_mid = 0.5, c_aft = 0;
  double speed_weight = 0;  // extension, not in the thesis: + c_u (u - u_ref)^2
  double u_ref = 0;         // m/s
};

/// What a decision starts from; shared by all candidates of that decision.
struct PredictionStart {
  double t = 0;
  StateVector x = StateVector::Zero();
  std::vector<double> rudder;  // actual angles (rad)
  std::vector<double> rps;     // actual rates (1/s)
  std::vector<int> status;     // steering-gear status per rudder (0, 1, 2)
  /// Rudder orders given before t, (time given, order), oldest first; the one in force at t
  /// included. The gear with dead time d executes at tau the order in force at tau - d.
  std::vector<std::pair<double, double>> history;
  double initial_rudder = 0;  // what the gear holds before the oldest order is `delay` old
  /// When the candidate order is given (normally t; later starts made by advance() keep it).
  double order_time = 0;
};

/// Result of one prediction.
struct Prediction {
  double cost = 0;
  double eta_fore = 0, eta_mid = 0, eta_aft = 0;  // signed distances to the track at the end
  double u_end = 0;                               // surge speed over ground at the end (m/s)
  StateVector x_end = StateVector::Zero();
  bool aborted = false;  // integrated cost only: stopped once it exceeded the bound
};

class PmtcPredictor {
 public:
  PmtcPredictor(const ShipModel& model, const Environment& env, const std::vector<Waypoint>& track,
                PredictorSettings s);

  /// Predict holding rudder order `delta` and propeller rate `rps` from s.t to s.t + horizon.
  /// integrated: the cost is the mean of (7.1) over the horizon (trapezoidal over the steps;
  /// extension, not in the thesis); the prediction stops early once that mean must exceed
  /// `bound`. Otherwise (7.1) at the end of the horizon (the thesis).
  Prediction predict(const PredictionStart& s, double delta, double rps, double horizon,
                     const PmtcWeights& w, bool integrated = false,
                     double bound = std::numeric_limits<double>::infinity());

  /// The part of the horizon every rudder candidate shares: from s.t to s.t + the smallest
  /// steering dead time the rudders only execute orders given before the decision. Returns the
  /// start at that time (propeller at `rps`), for predict() to continue with each candidate.
  PredictionStart advance_shared(const PredictionStart& s, double rps);

  /// The cost terms of a pose (x at midship): eta of FP, midship and AP, and the cost.
  Prediction evaluate(const StateVector& x, const PmtcWeights& w) const;

  long evaluations() const { return integrator_->evaluations(); }

 private:
  const ShipModel& model_;
  const std::vector<Waypoint>& track_;
  ShipDynamics dyn_;
  PredictorSettings s_;
  std::unique_ptr<Integrator> integrator_;
};

}  // namespace ftsim::autopilot
