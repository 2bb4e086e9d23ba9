#pragma once
// Heading controllers (thesis chapter 5) behind one interface, created from the autopilot file's
// ControllerType code by a registry: 0 PID (5.2), 10 propeller-adaptive PID (5.4), 20 fuzzy PID
// (5.6), 30 fuzzy controller (5.5), 40 backstepping (5.7, ftsim extension code).
//
// Sign convention: error e = psi_d - psi (wrapped to (-pi, pi]); the output is the rudder order
// in the INTERNAL convention (delta > 0 = starboard helm, turns the ship to starboard, r > 0), so
// a positive error gives a positive rudder. Every controller saturates at +-delta_max and keeps
// its integrators from winding up. Controllers are given dt; they never read a clock.
#include <functional>
#include <memory>
#include <string>

#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/core/registry.hpp"

namespace ftsim::autopilot {

struct ControlInput {
  double error = 0;       // e = psi_d - psi (rad), after the input filter (strategies 10-12)
  double raw_error = 0;   // e before the input filter (rad)
  double r = 0;           // measured yaw rate (rad/s)
  double psi_d_dot = 0;   // rate of the desired heading (rad/s), 0 if unknown
  double psi_d_ddot = 0;  // (rad/s^2)
  double n = 0;           // propeller rate (1/s) of the simulated scale (mean |n| of the props)
  double dt = 0;          // control period (s)
  /// +1 / -1: the steering gear cannot deliver more rudder on that side (its limit flag); the
  /// integrators do not grow in that direction. 0 = not limited.
  int limit = 0;
};

class HeadingController {
 public:
  virtual ~HeadingController() = default;
  /// Rudder order (rad), saturated at +-delta_max.
  virtual double update(const ControlInput& in) = 0;
  virtual void reset() = 0;
  virtual std::string name() const = 0;
};

struct ControllerContext {
  const AutopilotConfig* cfg = nullptr;
  double delta_max = 0;  // rad, rudder limit of the ship
  double scale = 1.0;    // lambda of the simulated ship (1 = full scale)
};

using ControllerFactory =
    std::function<std::unique_ptr<HeadingController>(const ControllerContext&)>;
using ControllerRegistry = Registry<ControllerFactory>;
using ControllerRegistrar = Registrar<ControllerFactory>;

/// The controller for cfg.controller (registry key = the code as text, "0", "10", ...).
std::unique_ptr<HeadingController> make_heading_controller(const ControllerContext& ctx);

// ---- The controllers (public so tests and tools can build them directly) ----

struct PidGains {
  double kp = 0, ki = 0, kd = 0;
};

/// Thesis (5.1): delta = Kp e + Ki int(e) - Kd r  (derivative on the measured yaw rate).
/// Anti-windup: conditional integration (the integral is frozen while the output is saturated
/// and the error drives it further into saturation).
class PidController : public HeadingController {
 public:
  PidController(PidGains g, double delta_max) : g_(g), delta_max_(delta_max) {}
  double update(const ControlInput& in) override;
  void reset() override { integral_ = 0; }
  std::string name() const override { return "PID"; }
  double integral() const { return integral_; }
  /// One PID step with the given gains (used by the adaptive and fuzzy PID).
  double step(const PidGains& g, const ControlInput& in);

 protected:
  PidGains g_;
  double delta_max_;
  double integral_ = 0;
};

/// Thesis (5.24)-(5.26): Kp = Kpn, Ki = Kin n, Kd = Kdn / n, n in rps of the simulated scale;
/// 5.4.2: Kd is limited "below 1.5 rps (model scale)" -> Kd = Kdn / max(n, n_min), with
/// n_min = 1.5 sqrt(lambda / 75) rps at scale 1/lambda (the tank model was 1/75) unless the file
/// gives AdaptiveMinRps.
class AdaptivePidController : public HeadingController {
 public:
  AdaptivePidController(PidGains per_n, double delta_max, double n_min)
      : pid_({}, delta_max), gn_(per_n), n_min_(n_min) {}
  double update(const ControlInput& in) override;
  void reset() override { pid_.reset(); }
  std::string name() const override { return "adaptive PID"; }
  /// The gains at propeller rate n (1/s).
  PidGains gains(double n) const;
  double n_min() const { return n_min_; }

 private:
  PidController pid_;
  PidGains gn_;
  double n_min_;
};

}  // namespace ftsim::autopilot
