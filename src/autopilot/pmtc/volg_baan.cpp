#include "ftsim/autopilot/pmtc/volg_baan.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"

namespace ftsim::autopilot {

namespace {

/// Thesis 7.2.1: "the telegraph positions (dead slow, slow ahead, half ahead, harbour full)".
const char* kTelegraph[4][2] = {{"dead slow", "dead slow ahead"},
                                {"slow", "slow ahead"},
                                {"half", "half ahead"},
                                {"harbour full", "harbour full ahead"}};

/// Lower bound on the cost of every candidate beyond `b` in the direction from `a` to `b`,
/// if each distance is monotone in the rudder order (the dynamics, not proven: checked against
/// the exhaustive search in test_pmtc.cpp): a term that moved away from zero keeps growing,
/// one that moved towards zero may reach it.
double bound_beyond(const Prediction& a, const Prediction& b, const PmtcWeights& w) {
  auto term = [](double from, double to) { return to * (to - from) > 0 ? to * to : 0.0; };
  double lb = w.c_fore * term(a.eta_fore, b.eta_fore) + w.c_mid * term(a.eta_mid, b.eta_mid) +
              w.c_aft * term(a.eta_aft, b.eta_aft);
  if (w.speed_weight > 0) lb += w.speed_weight * term(a.u_end - w.u_ref, b.u_end - w.u_ref);
  return lb;
}

struct Eval {
  double cost = 0;
  long rank = 0;  // candidate order: ties go to the lower rank
  double delta = 0, rps = 0;
  int tele = -1;
};

}  // namespace

VolgBaanPilot::VolgBaanPilot(AutopilotConfig cfg, const PilotContext& ctx, Track track)
    : cfg_(std::move(cfg)),
      model_(ctx.model),
      track_(std::move(track)),
      los_(track_.points, LosSettings{ctx.model->particulars.lpp, cfg_.c_look_ahead,
                                      cfg_.waypoint_select, cfg_.vaarlengte.value_or(0.0)}) {
  check_against_ship(cfg_, *model_);
  if (model_->has_cpp())
    throw InputError(cfg_.type_where,
                     "VOLG_BAAN predicts and chooses propeller rates (thesis 7.2.1), but the "
                     "ship's main propellers are controllable-pitch at a constant shaft rate: "
                     "the prescience controller is not modelled for controllable pitch (use "
                     "TRACKCONTROL with the pitch as toeren telegraph positions)");
  const double lim = rudder_limit(*model_);
  const auto& p = cfg_.pmtc;
  // Rudder candidates: multiples of d_delta inside the limits, plus hard port / hard starboard.
  const int k = static_cast<int>(std::floor(lim / p.rudder_step + 1e-9));
  for (int i = -k; i <= k; ++i) rudders_.push_back(i * p.rudder_step);
  if (lim - k * p.rudder_step > 1e-9) {
    rudders_.insert(rudders_.begin(), -lim);
    rudders_.push_back(lim);
  }
  if (p.propeller_search) {
    if (!p.telegraph.empty()) {
      telegraph_ = p.telegraph;
      std::sort(telegraph_.begin(), telegraph_.end());
      for (std::size_t i = 0; i < telegraph_.size(); ++i) {
        telegraph_names_.push_back("telegraaf_toeren " + std::to_string(i + 1));
        telegraph_positions_.push_back(0);
      }
    } else {
      if (model_->telegraph.empty())
        throw InputError(cfg_.type_where,
                         "VOLG_BAAN chooses the propeller among the telegraph positions, but the "
                         "ship '" +
                             model_->particulars.name +
                             "' has no <engine> telegraph table: add one, give telegraaf_toeren, "
                             "or set PMTC_Propeller = 0");
      for (const auto& names : kTelegraph) {
        const TelegraphPosition* found = nullptr;
        for (const auto& tp : model_->telegraph)
          if (text::lower(tp.name) == names[0] || text::lower(tp.name) == names[1]) found = &tp;
        if (!found)
          throw InputError(cfg_.type_where, std::string("the ship's telegraph table has no '") +
                                                names[0] +
                                                "' position (thesis 7.2.1 uses dead "
                                                "slow, slow, half, harbour full)");
        telegraph_.push_back(found->rps);
        telegraph_names_.push_back(found->name);
        telegraph_positions_.push_back(found->position);
      }
    }
    for (double n : telegraph_)
      for (const auto& pr : model_->propellers)
        if (n > pr.max_rps)
          throw InputError(cfg_.type_where, "telegraph rate " + std::to_string(n) +
                                                " rps exceeds the propeller's max_rps");
  } else if (cfg_.speed.enabled) {
    double nmax = 0;
    for (const auto& pr : model_->propellers) nmax = std::max(nmax, pr.max_rps);
    speed_.emplace(cfg_.speed, nmax);
  }
  rps_.assign(model_->propellers.size(), ctx.approach_rps);
  for (const auto& t : cfg_.thrusters) rps_[static_cast<std::size_t>(t.nr - 1)] = t.rps;
  if (ctx.environment) {
    const int jobs = std::max(1, ctx.jobs);
    PredictorSettings ps{p.prediction_step, p.prediction_integrator, p.prediction_full_6dof};
    for (int j = 0; j < jobs; ++j)
      predictors_.push_back(
          std::make_unique<PmtcPredictor>(*model_, *ctx.environment, track_.points, ps));
  }
}

PmtcWeights VolgBaanPilot::weights() const {
  const auto& p = cfg_.pmtc;
  PmtcWeights w{p.c_fore, p.c_mid, p.c_aft, p.speed_weight, 0.0};
  if (p.speed_weight > 0) w.u_ref = table_speed(cfg_.speed.table, g_.along_track);
  return w;
}

double VolgBaanPilot::horizon(const Measurement& m) const {
  const auto& p = cfg_.pmtc;
  if (!(p.look_ahead > 0)) return p.horizon;  // Table 7.8: fixed dt = 90 s
  // dt = xi / u; u floored at Froude number 0.01 so a ship at rest gets a finite horizon.
  const double u =
      std::max(std::abs(m.nu_r[0]), 0.01 * std::sqrt(units::g * model_->particulars.lpp));
  return p.look_ahead / u;
}

PredictionStart VolgBaanPilot::start_from(const Measurement& m) const {
  PredictionStart s;
  s.t = s.order_time = m.t;
  s.x << m.eta, m.nu;
  s.rudder = m.act.rudder;
  s.rps = m.act.rps;
  s.status = status_;
  s.history = history_;
  s.initial_rudder = initial_rudder_;
  return s;
}

void VolgBaanPilot::start(const Measurement& m, Commands& cmd) {
  if (predictors_.empty())
    throw SimulationError("VOLG_BAAN needs the run's environment for its predictions");
  const std::size_t nr = model_->rudders.size();
  cmd.rudder.assign(nr, 0.0);
  cmd.rudder_status.assign(nr, 2);
  for (std::size_t i = 0; i < m.act.rudder.size() && i < nr; ++i) cmd.rudder[i] = m.act.rudder[i];
  for (const auto& r : cfg_.rudders) {
    cmd.rudder[static_cast<std::size_t>(r.nr - 1)] = r.delta;
    cmd.rudder_status[static_cast<std::size_t>(r.nr - 1)] = r.status;
  }
  status_ = cmd.rudder_status;
  order_ = cmd.rudder.empty() ? 0.0 : cmd.rudder[0];
  initial_rudder_ = m.act.rudder.empty() ? 0.0 : m.act.rudder[0];
  history_.clear();
  if (cfg_.thrusters.empty() && !m.act.rps.empty()) rps_ = m.act.rps;
  cmd.rps = rps_;
  if (speed_) speed_->start(rps_.empty() ? 0.0 : rps_[0]);
  next_rudder_t_ = next_prop_t_ = m.t;
  g_ = los_.update(m.eta[0], m.eta[1]);
}

Prediction VolgBaanPilot::predict(const Measurement& m, double delta, double rps) {
  ++predictions_;
  return predictors_.at(0)->predict(start_from(m), delta, rps, horizon(m), weights(),
                                    cfg_.pmtc.integrated_cost);
}

long VolgBaanPilot::evaluations() const {
  long n = 0;
  for (const auto& p : predictors_) n += p->evaluations();
  return n;
}

VolgBaanPilot::Choice VolgBaanPilot::search(const Measurement& m, bool rudder, bool propeller) {
  const PredictionStart s = start_from(m);
  const PmtcWeights w = weights();
  const double H = horizon(m);
  const auto& p = cfg_.pmtc;
  const std::vector<double> rc = rudder ? rudders_ : std::vector<double>{order_};
  std::size_t c = 0;  // the candidate nearest the current order: the search starts there
  for (std::size_t i = 1; i < rc.size(); ++i)
    if (std::abs(rc[i] - order_) < std::abs(rc[c] - order_)) c = i;
  // Propeller candidates, from the current position outwards.
  std::vector<int> pc;
  if (propeller && !telegraph_.empty()) {
    for (int i = 0; i < static_cast<int>(telegraph_.size()); ++i) pc.push_back(i);
    const double n0 = rps_.empty() ? 0.0 : rps_[0];
    auto dist = [&](int i) {
      return tele_ >= 0 ? std::abs(i - tele_) * 1.0 : std::abs(telegraph_[i] - n0);
    };
    std::stable_sort(pc.begin(), pc.end(), [&](int a, int b) { return dist(a) < dist(b); });
  } else {
    pc.push_back(-1);  // the current rate
  }
  struct Task {
    int prop_rank, dir;  // dir 0: the start candidate and upwards; 1: downwards
  };
  std::vector<Task> tasks;
  for (int r = 0; r < static_cast<int>(pc.size()); ++r) {
    tasks.push_back({r, 0});
    if (c > 0) tasks.push_back({r, 1});
  }
  std::vector<std::vector<Eval>> results(tasks.size());
  const bool prune = !p.exhaustive && !p.integrated_cost;
  auto run_task = [&](std::size_t ti, PmtcPredictor& pr) {
    const Task& t = tasks[ti];
    const int tele = pc[static_cast<std::size_t>(t.prop_rank)];
    const double n =
        tele >= 0 ? telegraph_[static_cast<std::size_t>(tele)] : (rps_.empty() ? 0.0 : rps_[0]);
    const PredictionStart sp = pr.advance_shared(s, n);  // dead time: shared by all rudders
    double best = std::numeric_limits<double>::infinity();
    Prediction prev;
    bool have_prev = false;
    for (std::size_t k = 0;; ++k) {
      long idx =
          t.dir == 0 ? static_cast<long>(c + k) : static_cast<long>(c) - 1 - static_cast<long>(k);
      if (idx < 0 || idx >= static_cast<long>(rc.size())) break;
      const double d = rc[static_cast<std::size_t>(idx)];
      const Prediction q = pr.predict(sp, d, n, H, w, p.integrated_cost, best);
      const long dist = t.dir == 0 ? static_cast<long>(k) : static_cast<long>(k) + 1;
      results[ti].push_back({q.cost, t.prop_rank * 100000L + 2 * dist + t.dir, d, n, tele});
      if (!q.aborted) best = std::min(best, q.cost);
      if (prune && have_prev && bound_beyond(prev, q, w) >= best) break;
      prev = q;
      have_prev = true;
    }
  };
  const int jobs =
      std::min<int>(static_cast<int>(predictors_.size()), static_cast<int>(tasks.size()));
  if (jobs <= 1) {
    for (std::size_t i = 0; i < tasks.size(); ++i) run_task(i, *predictors_[0]);
  } else {
    std::atomic<std::size_t> next{0};
    auto worker = [&](int wi) {
      for (std::size_t i = next++; i < tasks.size(); i = next++)
        run_task(i, *predictors_[static_cast<std::size_t>(wi)]);
    };
    std::vector<std::thread> th;
    for (int wi = 1; wi < jobs; ++wi) th.emplace_back(worker, wi);
    worker(0);
    for (auto& x : th) x.join();
  }
  Choice best;
  best.cost = std::numeric_limits<double>::infinity();
  long best_rank = 0;
  for (const auto& r : results)
    for (const auto& e : r) {
      ++best.evaluated;
      if (e.cost < best.cost || (e.cost == best.cost && e.rank < best_rank)) {
        best.cost = e.cost;
        best_rank = e.rank;
        best.delta = e.delta;
        best.rps = e.rps;
        best.telegraph = e.tele;
      }
    }
  predictions_ += best.evaluated;
  return best;
}

VolgBaanPilot::Choice VolgBaanPilot::search_decoupled(const Measurement& m) {
  Choice a = search(m, true, false);
  if (telegraph_.empty()) return a;
  Choice out = a;
  out.cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < telegraph_.size(); ++i) {
    const Prediction q = predict(m, a.delta, telegraph_[i]);
    ++out.evaluated;
    if (q.cost < out.cost) {
      out.cost = q.cost;
      out.rps = telegraph_[i];
      out.telegraph = static_cast<int>(i);
    }
  }
  return out;
}

void VolgBaanPilot::update(const Measurement& m, double dt, Commands& cmd) {
  g_ = los_.update(m.eta[0], m.eta[1]);
  last_error_ = units::wrap_pi(g_.psi_los - m.eta[5]);
  if (g_.switched)
    events_.push_back({m.t, "waypoint", "target waypoint " + std::to_string(g_.waypoint + 1),
                       m.eta[0], m.eta[1]});
  if (g_.finished) {
    finished_ = true;
    events_.push_back({m.t, "track_end", "end of track", m.eta[0], m.eta[1]});
    return;
  }
  desired_speed_ = table_speed(cfg_.speed.table, g_.along_track);
  const auto& p = cfg_.pmtc;
  constexpr double eps = 1e-9;
  const bool rudder_due = m.t >= next_rudder_t_ - eps;
  const bool prop_due = !telegraph_.empty() && m.t >= next_prop_t_ - eps;
  if (rudder_due || prop_due) {
    const Choice ch = search(m, rudder_due, prop_due);
    last_cost_ = ch.cost;
    last_evaluated_ = ch.evaluated;
    if (rudder_due) {
      while (next_rudder_t_ <= m.t + eps) next_rudder_t_ += p.rudder_period;
      if (ch.delta != order_) {
        order_ = ch.delta;
        history_.emplace_back(m.t, order_);
      }
    }
    if (prop_due) {
      while (next_prop_t_ <= m.t + eps) next_prop_t_ += p.propeller_period;
      tele_ = ch.telegraph;
      model_->set_main_rps(rps_, ch.rps);
    }
    // Keep the orders the gear may still execute (the longest dead time) and the one before.
    double d = 0;
    for (const auto& r : model_->rudders) d = std::max(d, r.delay);
    while (history_.size() > 1 && history_[1].first < m.t - d - eps) {
      initial_rudder_ = history_.front().second;
      history_.erase(history_.begin());
    }
  }
  if (telegraph_.empty() && speed_)
    std::fill(rps_.begin(), rps_.end(), speed_->update(m.nu_r[0], g_.along_track, dt));
  for (std::size_t i = 0; i < cmd.rudder.size(); ++i)
    if (cmd.rudder_status.size() <= i || cmd.rudder_status[i] != 0) cmd.rudder[i] = order_;
  cmd.rps = rps_;
}

std::vector<Column> VolgBaanPilot::columns() const {
  auto c = autopilot_columns();
  c.push_back({"pmtc_cost", "m2"});
  c.push_back({"pmtc_predictions", "-"});
  c.push_back({"telegraph", "-"});
  c.push_back({"rudder_order", "deg"});
  return c;
}

void VolgBaanPilot::values(std::vector<double>& row) const {
  row.insert(row.end(), {g_.track_distance, g_.cross_track, units::to_deg(last_error_),
                         g_.along_track, units::to_deg(units::wrap_2pi(g_.psi_los)),
                         static_cast<double>(g_.waypoint + 1), desired_speed_});
  row.push_back(last_cost_);
  row.push_back(last_evaluated_);
  row.push_back(tele_ >= 0 ? telegraph_positions_[static_cast<std::size_t>(tele_)] : 0.0);
  row.push_back(units::to_deg(order_));
}

std::vector<Event> VolgBaanPilot::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

const AutopilotConfig* config_of(const PilotSpec& spec) {
  if (const auto* c = dynamic_cast<const CourseControlSpec*>(&spec)) return &c->config;
  if (const auto* t = dynamic_cast<const TrackControlSpec*>(&spec)) return &t->config;
  if (const auto* v = dynamic_cast<const VolgBaanSpec*>(&spec)) return &v->config;
  return nullptr;
}

std::unique_ptr<Pilot> VolgBaanSpec::make(const PilotContext& ctx) const {
  return std::make_unique<VolgBaanPilot>(config, ctx, track);
}

namespace {
const PilotRegistrar kVolgBaan("VOLG_BAAN",
                               [](const io::XmlSection& f,
                                  const PilotContext& ctx) -> PilotSpecPtr {
                                 auto spec = std::make_shared<VolgBaanSpec>();
                                 spec->config = read_autopilot_config(f, ctx.base_dir);
                                 spec->track = load_config_track(spec->config);
                                 return spec;
                               });
}  // namespace

}  // namespace ftsim::autopilot
