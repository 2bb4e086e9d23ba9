#pragma once
// Gains across speed (thesis 5.4.1, Table 5.1, Fig. 5.7): simulated zigzags of a ship at several
// approach speeds (on the batch thread pool), a first-order Nomoto model identified from each,
// IMC gains at each speed, and the fit of the gains against the self-propulsion rate n that the
// propeller-adaptive PID (5.24)-(5.26) rests on.
#include <string>
#include <vector>

#include "ftsim/analysis/gain_schedule.hpp"
#include "ftsim/analysis/identification.hpp"
#include "ftsim/environment/environment_spec.hpp"

namespace ftsim::analysis {

struct SweepRequest {
  std::string ship;                          // ship folder
  std::vector<double> speeds;                // m/s
  EnvironmentSpec environment;               // e.g. uniform_environment(depth, ukc)
  double rudder_deg = 20, heading_deg = 20;  // zigzag a/b
  double beta_c = 0;                         // IMC design parameter at the simulated scale (s), or
  double beta_ratio = 0;  // > 0: beta_c = beta_ratio T at each speed (closed loop
                          // as fast relative to the ship at every speed)
  IdentMethod method = IdentMethod::NonlinearLeastSquares;
  std::string out_dir;  // zigzag runs go to out_dir/<id>/ (required)
  int jobs = 2;
};

struct SweepPoint {
  double speed = 0, n = 0;  // m/s, rps (self-propulsion)
  SteeringFit fit;          // nomoto1
  double kp = 0, ki = 0, kd = 0;
  double beta_c = 0;  // s, used at this speed
  std::string id;
};

struct SweepResult {
  std::vector<SweepPoint> points;
  AdaptiveFit fit;
};

/// SimulationError naming the speed when a zigzag run fails.
SweepResult sweep_gains(const SweepRequest& req);

}  // namespace ftsim::analysis
