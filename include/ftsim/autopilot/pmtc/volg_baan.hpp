#pragma once
// VOLG_BAAN: the prescience model based track controller (PMTC) of FHR/UGent (Vantorre et al.
// 1997) as thesis 7.2.1 describes it. At discrete intervals it predicts, with the ship's own
// model (PmtcPredictor), the position after a lapse of time dt (fixed, or xi / u) for a discrete
// set of control actions and keeps the one of least cost (7.1)
//   C = c_F eta_F^2 + c_M eta_M^2 + c_A eta_A^2
// (eta = distances of the fore perpendicular, midship and aft perpendicular to the reference
// track at the end of the horizon). Rudder candidates: hard port to hard starboard in steps
// d_delta (multiples of d_delta plus hard over), decided every dt_delta; propeller candidates:
// the four telegraph positions dead slow, slow, half, harbour full (the ship's telegraph table,
// or telegraaf_toeren), decided every dt_n, JOINTLY with the rudder when both are due. The run
// frequency (RunFreq) is the control period of the run. Defaults: thesis Table 7.8.
//
// Search: candidates are ordered from the current action outwards, in two directions per
// propeller candidate. "pruned" (default) closes a direction once a lower bound on the cost of
// every further candidate in it reaches the best cost so far: a weighted distance that moved
// away from the track from one candidate to the next keeps growing (the predicted end position
// is monotone in the rudder order: an assumption about the dynamics, checked against
// "exhaustive" in test_pmtc.cpp and the benchmark), one that moved towards it may reach zero. With
// the integrated cost (extension) a prediction stops once its partial mean exceeds the best so far
// (exact). The first seconds of the horizon, in which the steering gear still executes earlier
// orders (its dead time), are predicted once and shared by all rudder candidates of a propeller
// candidate. With jobs > 1 the directions and propeller candidates run on threads; the result is
// the same as serial (the tasks are independent and ties are broken by candidate rank, not by
// finishing order).
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/autopilot/pmtc/pmtc_predictor.hpp"

namespace ftsim::autopilot {

/// The typed spec of a VOLG_BAAN file (read once by its registered reader).
struct VolgBaanSpec final : ConfigSpec<VolgBaanSpec> {
  Track track;
  std::string type() const override { return "VOLG_BAAN"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
};

class VolgBaanPilot : public Pilot {
 public:
  VolgBaanPilot(AutopilotConfig cfg, const PilotContext& ctx, Track track);
  void start(const Measurement& m, Commands& cmd) override;
  void update(const Measurement& m, double dt, Commands& cmd) override;
  bool finished() const override { return finished_; }
  std::string finish_reason() const override { return "end of track"; }
  std::vector<Column> columns() const override;
  void values(std::vector<double>& row) const override;
  std::vector<Event> take_events() override;

  /// One decision.
  struct Choice {
    double delta = 0;    // rudder order (rad)
    int telegraph = -1;  // index into telegraph() (-1: the propeller is not searched)
    double rps = 0;      // propeller order (1/s)
    double cost = 0;     // (7.1) of the choice
    int evaluated = 0;   // predictions made
  };
  /// The joint search from measurement m: rudder candidates if `rudder`, else the current
  /// order; telegraph candidates if `propeller`, else the current rate (thesis 7.2.1).
  Choice search(const Measurement& m, bool rudder, bool propeller);
  /// For comparison only (not 7.2.1): the rudder with the propeller held, then the propeller
  /// with that rudder held.
  Choice search_decoupled(const Measurement& m);
  /// Cost (7.1) of holding rudder order `delta` and rate `rps` from m.
  Prediction predict(const Measurement& m, double delta, double rps);

  const std::vector<double>& telegraph() const { return telegraph_; }
  const std::vector<std::string>& telegraph_names() const { return telegraph_names_; }
  const std::vector<double>& rudder_candidates() const { return rudders_; }
  double horizon(const Measurement& m) const;
  long predictions() const { return predictions_; }
  long evaluations() const;

 private:
  PredictionStart start_from(const Measurement& m) const;
  PmtcWeights weights() const;

  AutopilotConfig cfg_;
  const ShipModel* model_;
  Track track_;
  LosGuidance los_;  // bookkeeping: cross-track, along-track, end of track
  std::optional<SpeedController> speed_;
  std::vector<std::unique_ptr<PmtcPredictor>> predictors_;  // one per job
  std::vector<double> rudders_;                             // candidates, ascending (rad)
  std::vector<double> telegraph_;                           // dead slow .. harbour full (1/s)
  std::vector<std::string> telegraph_names_;
  std::vector<int> telegraph_positions_;  // the ship table's position numbers (0 = override)
  std::vector<double> rps_;
  double order_ = 0;                                // rudder order (rad)
  int tele_ = -1;                                   // current telegraph index
  std::vector<std::pair<double, double>> history_;  // rudder orders (time, order)
  double initial_rudder_ = 0;
  std::vector<int> status_;
  double next_rudder_t_ = 0, next_prop_t_ = 0;
  LosOutput g_;
  double last_error_ = 0, last_cost_ = std::nan(""), desired_speed_ = std::nan("");
  int last_evaluated_ = 0;
  long predictions_ = 0;
  bool finished_ = false;
  std::vector<Event> events_;
};

}  // namespace ftsim::autopilot
