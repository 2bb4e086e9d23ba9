#pragma once
// The ship-bank interaction open data of Lataire, Vantorre & Eloot (2009) (captive tests A-J of
// an 8000 TEU container carrier model along seven bank geometries, and the squat sweep of
// subset 1; ../shared/data/bank_open_data/README.md from the project root) and the comparison of
// the bank and squat models of model/bank_model.hpp with it (`ftsim bankcheck`).
#include <string>
#include <vector>

#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/model/bank_model.hpp"

namespace ftsim::bankdata {

struct Bank {
  std::string name;       // I .. VII
  bool platform = false;  // submerged platform (S.S.) vs surface piercing (S.P.)
  double h0 = 0;          // platform height above the tank floor (m)
  double slope = 0;       // run per rise (0 = vertical wall)
  double toe = 0;         // y0 of the toe (m)
};

struct Test {
  std::string name, bank;
  double draft = 0, depth = 0, u = 0, v = 0, y0 = 0, psi = 0 /* rad */, rpm = 0, thrust = 0;
  double x_meas = 0, y_meas = 0, n_meas = 0, zf_meas = 0, za_meas = 0;  // N, N m, m
};

struct SinkagePoint {
  double speed = 0, y0 = 0, zf = 0, za = 0;  // m/s, m, m, m
};

struct DataSet {
  std::vector<Bank> banks;
  std::vector<Test> tests;
  std::vector<SinkagePoint> subset1;  // h = 0.243 m, T = 0.180 m, bank V, propeller stopped
};

/// Read csv/banks.csv, csv/subset2_tests.csv and csv/subset1_sinkage.csv under `dir`.
DataSet load(const std::string& dir);

/// The model particulars (README): L_OA 4.332 m, B 0.530 m, C_B 0.66 at T = 0.180 m and 0.65 at
/// 0.1485 m. L_PP is not given; 4.01 m as assumed by the pi-BEM scripts. Propeller D = 0.104 m.
/// Fresh water, rho = 1000 kg/m3.
struct ModelShip {
  double lpp = 4.01, beam = 0.530, diameter = 0.104, rho = 1000.0;
  double block(double draft) const { return draft > 0.165 ? 0.66 : 0.65; }
  Particulars particulars(double draft) const;
};

/// Tank cross-section for a bank (x0 along the tank = ftsim north, y0 = ftsim east, +y0 towards
/// the bank; plain wall at y0 = -3.5 m; platforms run to the wall at +3.5 m).
std::unique_ptr<ConfinedEnvironment> tank(const Bank& b, double depth, double rho);
const Bank& find_bank(const DataSet& d, const std::string& name);

/// What the environment and the models give for one test.
struct Prediction {
  EnvironmentSample env;
  double vt2 = 0;                   // V_T^2 from the measured thrust
  BankForce bank;                   // bank part
  double y_drift = 0, n_drift = 0;  // hull drift part (tests with v != 0)
  double y = 0, n = 0;              // total sway force (N), yaw moment (N m)
  Squat squat;
  double zf = 0, za = 0;  // sinkage at the perpendiculars (m, down)
};

/// Linear hull drift forces for the drift tests (A, G): Clarke et al. (1983) deep-water Y'_v, N'_v
/// with a shallow-water factor 1/(1 - T/h) (rough; see docs/bank_model.md).
void drift_forces(const ModelShip& s, const Test& t, double depth, double& y, double& n);

Prediction predict(const DataSet& d, const Test& t, const BankCoefficients& bc,
                   const SquatCoefficients& sc, const ModelShip& s = {});

/// Least-squares fit of (a_y0, a_y1, a_yT) and (a_n0, a_n1, a_nT) to the zero-drift tests whose
/// names are in `use` (empty = all zero-drift tests).
BankCoefficients fit(const DataSet& d, const std::vector<std::string>& use = {},
                     const ModelShip& s = {});

struct Row {
  std::string test;
  bool drift = false;
  Prediction p;
  double y_loo = 0, n_loo = 0;  // leave-one-out prediction (zero-drift tests; = y, n otherwise)
  const Test* t = nullptr;
};
struct Summary {
  BankCoefficients coeff;
  std::vector<Row> rows;
  int sign_y_ok = 0, sign_n_ok = 0, sign_y_loo_ok = 0, sign_n_loo_ok = 0, n_tests = 0;
  double rms_y = 0, rms_n = 0, rms_y_loo = 0, rms_n_loo = 0;  // zero-drift tests, N and N m
  double rms_y_meas = 0, rms_n_meas = 0;                      // rms of the measured values
  double rms_z_tests = 0, rms_z_subset1 = 0;                  // sinkage (m), zF and zA together
  double mean_z_meas_tests = 0, mean_z_meas_subset1 = 0;
  std::vector<std::pair<SinkagePoint, Squat>> subset1;
};
Summary check(const DataSet& d, const SquatCoefficients& sc = {}, const ModelShip& s = {});

}  // namespace ftsim::bankdata
