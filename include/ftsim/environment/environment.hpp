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
  /// Sample at time t for a ship at eta moving with nu (body, over ground).
  virtual EnvironmentSample sample(double t, const Vec6& eta, const Vec6& nu,
                                   const Particulars& ship) const = 0;
  /// sample() with the bank geometry (BankSample: bank lines, toes, slopes, lateral profile)
  /// given instead of sampled: the run holds it over the stages of a tick (docs/environment.md).
  /// Default: what sample() finds with the bank replaced.
  virtual EnvironmentSample sample_holding_banks(double t, const Vec6& eta, const Vec6& nu,
                                                 const Particulars& ship,
                                                 const BankSample& banks) const {
    EnvironmentSample s = sample(t, eta, nu, ship);
    s.bank = banks;
    return s;
  }
};

/// Open water of constant depth (infinity = deep) with a uniform, steady current and wind.
class UniformEnvironment : public Environment {
 public:
  double depth = std::numeric_limits<double>::infinity();
  double rho = 1025.0;
  Vec3 current = Vec3::Zero();  // earth frame, flowing TOWARDS (north, east, down), m/s
  double wind_speed = 0.0;
  double wind_from = 0.0;

  EnvironmentSample sample(double t, const Vec6& eta, const Vec6& nu,
                           const Particulars& ship) const override;
};

}  // namespace ftsim
