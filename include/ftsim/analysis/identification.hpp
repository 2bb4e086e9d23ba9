#pragma once
// Identification of ship steering models from a zigzag or rudder-step record (thesis 3.3,
// 3.4.2, 5.2.2, 10.2 eq. 10.2):
//   nomoto1    T r' + r = K (delta + delta0)                           (3.124)
//   nomoto2    T1 T2 r'' + (T1 + T2) r' + r = K (delta + delta0 + T3 delta')
//   nonlinear  T r' + r + alpha r^3 = K (delta + delta0)                (3.125)
// delta0 is a rudder offset that absorbs a small asymmetry. Methods:
//   ls          equation-error linear least squares (3.88) with r' from central differences,
//               after a zero-phase Gaussian prefilter applied to r and delta alike (its width
//               chosen by the RMSE of the simulated yaw rate, none among the candidates);
//   nls         output-error nonlinear least squares (Ceres): simulate r(t) from the measured
//               delta(t) and minimise the yaw-rate error; standard errors from the covariance;
//   nlssvm-bas  the NLSSVM of 3.3.4 (an RBF least-squares SVM fit of r(t) gives r and its
//               derivatives analytically, (3.99)-(3.102); the parameters then solve (3.103) as a
//               linear least-squares problem), with the kernel width sigma and the penalty factor
//               gamma chosen by the beetle antennae search of 3.3.5 minimising the RMSE of the
//               simulated yaw rate (3.105).
// SI inside: r in rad/s, delta in rad (starboard helm > 0, so K > 0 for a normal ship), alpha in
// s^2/rad^2.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ftsim::analysis {

enum class SteeringModel { Nomoto1, Nomoto2, Nonlinear };
enum class IdentMethod { LeastSquares, NonlinearLeastSquares, NlssvmBas };

/// "nomoto1" | "nomoto2" | "nonlinear"; InputError (with a suggestion) otherwise.
SteeringModel parse_steering_model(const std::string& s);
/// "ls" | "nls" | "nlssvm-bas"; InputError otherwise.
IdentMethod parse_ident_method(const std::string& s);
std::string to_string(SteeringModel m);
std::string to_string(IdentMethod m);

struct SteeringRecord {
  std::vector<double> t;      // s, increasing
  std::vector<double> r;      // rad/s
  std::vector<double> delta;  // rad, starboard helm > 0
};

struct RecordColumns {
  std::string time = "time", yaw_rate = "r", rudder = "rudder1";  // name, or "name [unit]"
  bool rudder_positive_port = false;  // the file's rudder is positive to port (thesis XML)
  double from = -1e300, to = 1e300;   // time window (s)
};
/// Read time, yaw rate and rudder from a CSV with named columns (ftsim's trajectory.csv or any
/// CSV whose header cells are "name [unit]" or bare names). Units from the header: s; deg/s or
/// rad/s; deg or rad (bare names: s, deg/s, deg). InputError naming the missing column with the
/// columns the file has, or an unknown unit.
SteeringRecord read_steering_record(const std::string& csv, const RecordColumns& cols = {});

struct SteeringParams {
  double K = 0;                   // 1/s
  double T = 0;                   // s (nomoto1, nonlinear; nomoto2: T1 + T2 - T3)
  double T1 = 0, T2 = 0, T3 = 0;  // s (nomoto2)
  double alpha = 0;               // s^2/rad^2 (nonlinear)
  double delta0 = 0;              // rad
};

struct SteeringFit {
  SteeringModel model = SteeringModel::Nomoto1;
  IdentMethod method = IdentMethod::NonlinearLeastSquares;
  SteeringParams p;
  std::map<std::string, double> std_error;  // nls: 1-sigma of "K", "T", "T1".., "alpha", "delta0"
  double rmse = 0;                          // rad/s, simulated response vs record
  double amplitude = 0;                     // rad/s, max |r| of the record
  // nlssvm-bas: the chosen hyper-parameters (sigma in s) and the search length
  double gamma = 0, sigma = 0;
  int iterations = 0;
  double prefilter = 0;  // ls: the Gaussian prefilter width used (s), 0 = none
};

struct IdentOptions {
  int bas_iterations = 60;           // BAS iterations (thesis 3.4.2.3.1: converged after ~40)
  unsigned seed = 1;                 // BAS random directions (repeatable)
  std::size_t max_svm_points = 300;  // LSSVM training points (bin means of the record)
  double ls_prefilter = -1;  // ls: Gaussian prefilter width (s); 0 none; < 0 chosen by the RMSE
};

/// Yaw rate of the model driven by delta(t) (linear between samples) from r(t0) = r0, at rest
/// otherwise (r'(t0) = 0 for nomoto2).
std::vector<double> simulate_steering(SteeringModel m, const SteeringParams& p,
                                      const std::vector<double>& t,
                                      const std::vector<double>& delta, double r0);

/// Identify the model. InputError for records that are too short, not increasing in time, or
/// carry no rudder action; SimulationError when the fit gives a non-physical model (T <= 0, or
/// complex T1, T2 from least squares).
SteeringFit identify_steering(const SteeringRecord& rec, SteeringModel m, IdentMethod method,
                              const IdentOptions& opt = {});

/// Froude scaling of a model identified at scale 1/lambda to full scale: times x sqrt(lambda),
/// K / sqrt(lambda) (K in 1/s), alpha x lambda (alpha r^3 has the units of r), delta0 unchanged.
SteeringParams steering_to_full_scale(const SteeringParams& p, double lambda);

/// The beetle antennae search of thesis 3.3.5 minimising f over R^n from x0.
struct BasOptions {
  double step0 = 1.0;        // l0
  double c1 = 0.95;          // step attenuation (3.116)
  double c2 = 0.95;          // antenna length d = l / c2 (3.117)
  double step_floor = 0.01;  // constant term of (3.116), see the .cpp
  int iterations = 60;
  unsigned seed = 1;
};
struct BasResult {
  std::vector<double> x;
  double f = 0;
  int evaluations = 0;
};
BasResult beetle_antennae_search(const std::function<double(const std::vector<double>&)>& f,
                                 std::vector<double> x0, const BasOptions& opt);

}  // namespace ftsim::analysis
