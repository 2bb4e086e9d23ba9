// The KPI extractors of the standard manoeuvres: read the series they need from the trajectory
// (heading in deg wrapped to [0, 360) is unwrapped; speeds through the water), call the pure KPI
// functions of kpi.hpp, and name the results with their units.
#include "ftsim/manoeuvres/kpi_registry.hpp"

#include <array>
#include <cmath>
#include <map>

#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/kpi.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"

namespace ftsim::manoeuvres {

namespace {
using nlohmann::json;

json opt(const std::optional<double>& v, double scale = 1.0) {
  return v ? json(*v * scale) : json(nullptr);
}
constexpr double kDeg = 180.0 / units::pi;

std::vector<double> deg_to_rad(std::vector<double> v) {
  for (double& a : v) a = units::deg(a);
  return v;
}

std::vector<double> heading_rad(const Trajectory& tr) {
  return unwrap_angle(deg_to_rad(tr.series("heading")));
}

std::vector<double> water_speed(const Trajectory& tr) {
  const auto u = tr.series("u_water"), v = tr.series("v_water");
  std::vector<double> s(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) s[i] = std::hypot(u[i], v[i]);
  return s;
}

json zigzag(const Trajectory& tr, const PilotSpec& spec) {
  const ZigzagSpec& s = *as<ZigzagSpec>(spec);
  const auto t = tr.series("time");
  auto psi = heading_rad(tr);
  const double psi0 = interpolate(t, psi, s.common.start_time);
  for (double& p : psi) p -= psi0;
  const ZigzagKpis k = zigzag_kpis(t, psi, s.heading_change, s.side, s.common.start_time);
  return {{"rudder_angle_deg", s.rudder * kDeg},
          {"heading_change_deg", s.heading_change * kDeg},
          {"first_side", s.side > 0 ? "starboard" : "port"},
          {"first_overshoot_deg", opt(k.first_overshoot, kDeg)},
          {"second_overshoot_deg", opt(k.second_overshoot, kDeg)},
          {"third_overshoot_deg", opt(k.third_overshoot, kDeg)},
          {"period_s", opt(k.period)},
          {"time_to_first_execute_s", opt(k.time_to_first_execute)},
          {"track_to_first_execute_m",
           k.executes.empty() ? json(nullptr)
                              : json(track_length(t, tr.series("x"), tr.series("y"),
                                                  s.common.start_time, k.executes.front()))},
          {"execute_times_s", k.executes},
          {"zero_crossing_times_s", k.zero_crossings}};
}

json turning_json(const TurningCircleSpec& s, const TurningKpis& k) {
  return {{"rudder_angle_deg", s.rudder * kDeg},
          {"side", s.side > 0 ? "starboard" : "port"},
          {"advance_m", opt(k.advance)},
          {"transfer_m", opt(k.transfer)},
          {"tactical_diameter_m", opt(k.tactical_diameter)},
          {"advance_180_m", opt(k.advance_180)},
          {"time_to_90_s", opt(k.time_to_90)},
          {"time_to_180_s", opt(k.time_to_180)},
          {"max_advance_m", opt(k.max_advance)},
          {"max_transfer_m", opt(k.max_transfer)},
          {"steady_turning_diameter_m", opt(k.steady_diameter)},
          {"steady_speed_ms", opt(k.steady_speed)},
          {"steady_speed_kn", opt(k.steady_speed, 1.0 / units::knot)},
          {"steady_yaw_rate_degs", opt(k.steady_yaw_rate, kDeg)},
          {"steady_drift_deg", opt(k.steady_drift, kDeg)}};
}

json turning(const Trajectory& tr, const PilotSpec& spec) {
  const TurningCircleSpec& s = *as<TurningCircleSpec>(spec);
  auto drift = deg_to_rad(tr.series("drift"));
  const TurningKpis k =
      turning_kpis(tr.series("time"), tr.series("x"), tr.series("y"), heading_rad(tr),
                   water_speed(tr), drift, s.side, s.common.start_time);
  return turning_json(s, k);
}

json step(const Trajectory& tr, const PilotSpec& spec) {
  const RudderStepSpec& s = *as<RudderStepSpec>(spec);
  const StepKpis k = step_kpis(tr.series("time"), deg_to_rad(tr.series("r")), s.side * s.rudder,
                               s.common.start_time);
  return {{"rudder_angle_deg", s.rudder * kDeg},
          {"side", s.side > 0 ? "starboard" : "port"},
          {"steady_yaw_rate_degs", opt(k.steady_yaw_rate, kDeg)},
          {"nomoto_k_1s", opt(k.nomoto_k)},
          {"nomoto_t_s", opt(k.nomoto_t)}};
}

json speed_change(const Trajectory& tr, const PilotSpec& spec) {
  const SpeedChangeSpec& s = *as<SpeedChangeSpec>(spec);
  const bool stop = s.stop;
  const SpeedChangeKpis k = speed_change_kpis(
      tr.series("time"), tr.series("x"), tr.series("y"), heading_rad(tr), tr.series("u_water"),
      s.common.start_time, stop ? std::optional<double>(s.end_speed) : std::nullopt);
  json j = {{"target_rps", s.target_rps}, {"target_rpm", units::to_rpm(s.target_rps)}};
  if (stop) {
    j["final_speed_ms"] = opt(k.final_speed);
    j["stopping_time_s"] = opt(k.stopping_time);
    j["track_reach_m"] = opt(k.track_reach);
    j["head_reach_m"] = opt(k.head_reach);
    j["lateral_deviation_m"] = opt(k.lateral_deviation);
    j["end_speed_ms"] = s.end_speed;
  } else {
    j["steady_speed_ms"] = opt(k.final_speed);
    j["steady_speed_kn"] = opt(k.final_speed, 1.0 / units::knot);
    j["time_to_95pct_s"] = opt(k.time_to_95pct);
    j["reach_95pct_m"] = opt(k.reach_95pct);
  }
  return j;
}

const KpiRegistrar kZigzag("ZIGZAG", zigzag);
const KpiRegistrar kTurn("TURNINGCIRCLE", turning);
const KpiRegistrar kStep("RUDDERSTEP", step);
const KpiRegistrar kAccel("ACCELERATION", speed_change);
const KpiRegistrar kStop("STOP", speed_change);
}  // namespace

json extract_kpis(const Trajectory& traj, const PilotSpec& spec) {
  const std::string type = spec.type();
  if (!KpiRegistry::instance().has(type) || traj.rows.empty()) return json::object();
  return KpiRegistry::instance().get(type, "KPI extractor")(traj, spec);
}

}  // namespace ftsim::manoeuvres

namespace ftsim::manoeuvres {

std::vector<std::string> kpi_channels(const PilotSpec& spec) {
  static const std::map<std::string, std::vector<std::string>> channels = {
      {"ZIGZAG", {"time", "heading", "x", "y"}},
      {"TURNINGCIRCLE", {"time", "x", "y", "heading", "u_water", "v_water", "drift"}},
      {"RUDDERSTEP", {"time", "r"}},
      {"ACCELERATION", {"time", "x", "y", "heading", "u_water"}},
      {"STOP", {"time", "x", "y", "heading", "u_water"}},
      // the controller metrics of thesis 5.10.2 (autopilot/kpi_extractors.cpp)
      {"COURSECONTROL", {"time", "cross_track", "heading_error", "rudder1"}},
      {"TRACKCONTROL", {"time", "cross_track", "heading_error", "rudder1"}},
      {"VOLG_BAAN", {"time", "cross_track", "heading_error", "rudder1"}},
  };
  const auto it = channels.find(spec.type());
  return it == channels.end() ? std::vector<std::string>{} : it->second;
}

namespace {
/// Keeps the extractor's channels, extracts at the end.
class ChannelKpiSink : public KpiSink {
 public:
  explicit ChannelKpiSink(PilotSpecPtr spec) : spec_(std::move(spec)), keep_(make_keep(*spec_)) {}
  void begin(const std::vector<Column>& columns) override { keep_.begin(columns); }
  void row(std::span<const double> values) override { keep_.row(values); }
  nlohmann::json kpis() override { return extract_kpis(keep_.trajectory(), *spec_); }

 private:
  static TrajectorySink make_keep(const PilotSpec& spec) {
    auto ch = kpi_channels(spec);
    return ch.empty() ? TrajectorySink() : TrajectorySink(std::move(ch));
  }
  PilotSpecPtr spec_;
  TrajectorySink keep_;
};

/// Turning circle on the fly (TurningKpiStream): memory independent of the run's length. The
/// same series as turning(): heading in rad unwrapped, speed through the water, drift in rad.
class TurningKpiSink : public KpiSink {
 public:
  explicit TurningKpiSink(const TurningCircleSpec& spec)
      : spec_(spec), stream_(spec_.side, spec_.common.start_time) {}
  void begin(const std::vector<Column>& columns) override {
    Trajectory header;
    header.columns = columns;
    for (std::size_t k = 0; k < kNames.size(); ++k) col_[k] = header.col(kNames[k]);
  }
  void row(std::span<const double> v) override {
    const double a = units::deg(v[col_[3]]);
    psi_ = rows_ == 0 ? a : psi_ + units::wrap_pi(a - a_prev_);  // heading_rad(): unwrap_angle
    a_prev_ = a;
    ++rows_;
    stream_.push(v[col_[0]], v[col_[1]], v[col_[2]], psi_, std::hypot(v[col_[4]], v[col_[5]]),
                 units::deg(v[col_[6]]));
  }
  json kpis() override {
    return rows_ == 0 ? json::object() : turning_json(spec_, stream_.finish());
  }

 private:
  static constexpr std::array<const char*, 7> kNames = {"time",    "x",       "y",    "heading",
                                                        "u_water", "v_water", "drift"};
  TurningCircleSpec spec_;
  TurningKpiStream stream_;
  std::array<std::size_t, 7> col_{};
  long rows_ = 0;
  double psi_ = 0, a_prev_ = 0;
};
}  // namespace

std::unique_ptr<KpiSink> make_kpi_sink(PilotSpecPtr spec) {
  if (const auto* turn = as<TurningCircleSpec>(*spec))
    return std::make_unique<TurningKpiSink>(*turn);
  return std::make_unique<ChannelKpiSink>(std::move(spec));
}

}  // namespace ftsim::manoeuvres
