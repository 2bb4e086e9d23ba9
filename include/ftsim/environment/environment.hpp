#pragma once
// The environment a run takes place in: water depth / bathymetry, banks, current, wind, water
// level. Sampled at the ship's position by the dynamics at every right-hand-side evaluation.
#include <limits>
#include <string>
#include <vector>

#include "ftsim/environment/sample.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

class Environment {
 public:
  virtual ~Environment() = default;
  /// Sample at time t for a ship at eta moving with nu (body, over ground): everything,
  /// banks with their lines and lateral profile included.
  EnvironmentSample sample(double t, const Vec6& eta, const Vec6& nu,
                           const Particulars& ship) const {
    EnvironmentSample s;
    sample_into(t, eta, nu, ship, SampleNeeds{}, s);
    return s;
  }
  /// The same into `out` (reset first, so one sample serves every evaluation of a run), with
  /// only the bank quantities `needs` asks for; every other value is what sample() gives.
  virtual void sample_into(double t, const Vec6& eta, const Vec6& nu, const Particulars& ship,
                           const SampleNeeds& needs, EnvironmentSample& out) const = 0;
};

/// Open water of constant depth (infinity = deep) with a uniform, steady current and wind.
class UniformEnvironment : public Environment {
 public:
  double depth = std::numeric_limits<double>::infinity();
  double rho = 1025.0;
  Vec3 current = Vec3::Zero();  // earth frame, flowing TOWARDS (north, east, down), m/s
  double wind_speed = 0.0;
  double wind_from = 0.0;

  void sample_into(double t, const Vec6& eta, const Vec6& nu, const Particulars& ship,
                   const SampleNeeds& needs, EnvironmentSample& out) const override;
};

}  // namespace ftsim
