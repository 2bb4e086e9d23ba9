#pragma once
// Key performance indicators of the standard manoeuvres, computed from sampled time series
// (pure functions: they know nothing of how the series were produced, so they are tested on
// synthetic signals with known answers). Angles in rad, SI units; nullopt = not defined by the
// data (e.g. the run ended before the third overshoot).
#include <optional>
#include <vector>

namespace ftsim::manoeuvres {

/// Unwrap an angle series (rad): removes jumps larger than pi between samples.
std::vector<double> unwrap_angle(const std::vector<double>& a);

/// Linear interpolation of y at time tq (t ascending); clamps at the ends.
double interpolate(const std::vector<double>& t, const std::vector<double>& y, double tq);

/// Length of the track (x, y) between times ta and tb (linear between samples).
double track_length(const std::vector<double>& t, const std::vector<double>& x,
                    const std::vector<double>& y, double ta, double tb);

/// First time after t_from (and sample index >= 0) at which y crosses `level` going in the
/// direction `dir` (+1 upward, -1 downward); linear interpolation between samples.
std::optional<double> first_crossing(const std::vector<double>& t, const std::vector<double>& y,
                                     double level, int dir, double t_from);

// ---------------------------------------------------------------- zigzag (ITTC / IMO)
struct ZigzagKpis {
  std::vector<double> executes;        // times of the rudder reversals (heading reaches +-b)
  std::vector<double> zero_crossings;  // zero crossings of the heading deviation after the 1st
                                       // execute
  std::optional<double> first_overshoot, second_overshoot, third_overshoot;  // rad, beyond b
  std::optional<double> period;                 // s, 2nd to 4th zero crossing (thesis 7.3)
  std::optional<double> time_to_first_execute;  // s, from the rudder order to the 1st reversal
};

/// dev: heading deviation from the initial heading (rad, + = starboard), b > 0 the heading
/// change that triggers a reversal, side = +1 if the first rudder order is to starboard.
/// Overshoot k = the peak of the deviation beyond b between the k-th and (k+1)-th reversal (a
/// peak at the last sample is not a peak: nullopt); peaks are refined by a parabola.
ZigzagKpis zigzag_kpis(const std::vector<double>& t, const std::vector<double>& dev, double b,
                       int side, double t_order);

// ---------------------------------------------------------------- turning circle (IMO)
struct TurningKpis {
  std::optional<double> advance;                    // m, along the initial heading at 90 deg change
  std::optional<double> transfer;                   // m, towards the turn at 90 deg change
  std::optional<double> tactical_diameter;          // m, transfer at 180 deg change
  std::optional<double> advance_180;                // m, advance at 180 deg change
  std::optional<double> time_to_90, time_to_180;    // s from the rudder order
  std::optional<double> max_advance, max_transfer;  // m
  // Steady turn, from the last full circle (360 deg of heading change ending at the last sample;
  // defined when the run turned at least 540 deg so the transient is out of the window).
  std::optional<double> steady_diameter;  // m, least-squares circle through the midship track
  std::optional<double> steady_speed;     // m/s, mean speed over the last circle
  std::optional<double> steady_yaw_rate;  // rad/s, 2 pi / duration of the last circle
  std::optional<double> steady_drift;     // rad, mean drift angle over the last circle
};

/// x, y: midship track (earth frame, north/east); psi: heading (rad, unwrapped or not); speed and
/// drift series for the steady values (may be empty). Measured from the rudder order at t_order.
TurningKpis turning_kpis(const std::vector<double>& t, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<double>& psi,
                         const std::vector<double>& speed, const std::vector<double>& drift,
                         int side, double t_order);

/// turning_kpis() on the fly, for runs too long to keep in memory: push the rows in time order,
/// result() at the end gives the same KPIs, bit for bit. It keeps the rows up to the rudder order,
/// the last two circles of heading change (the steady window of the last circle plus one circle
/// of margin) and a few scalars. If the heading change ever fell back by more than that margin
/// after the window moved on (not a turning circle), the steady values are left undefined rather
/// than taken from a wrong window.
class TurningKpiStream {
 public:
  TurningKpiStream(int side, double t_order, bool has_speed = true, bool has_drift = true);
  void push(double t, double x, double y, double psi, double speed, double drift);
  TurningKpis finish();  // once, after the last push

 private:
  struct Row {
    double t, x, y, psi, speed, drift;
    double change = 0, along = 0, across = 0, max_change = 0;
  };
  void set_reference(double psi0, double x0, double y0);
  void process(Row r);
  int side_;
  double t_order_;
  bool has_speed_, has_drift_;
  long n_ = 0;
  double raw_prev_ = 0, psi_prev_ = 0;  // unwrapping
  std::vector<Row> pending_;            // rows until the reference at t_order is known
  bool ref_ = false;
  double psi0_ = 0, x0_ = 0, y0_ = 0, ca_ = 1, sa_ = 0;
  bool have_prev_ = false;
  Row prev_{};
  std::optional<double> t90_, t180_;
  Row r90a_{}, r90b_{}, r180a_{}, r180b_{};  // the rows around each crossing
  double max_along_ = -1e300, max_across_ = -1e300, max_change_ = -1e300;
  std::vector<Row> window_;  // rows for the steady circle; [window_start_, end) are kept
  std::size_t window_start_ = 0;
  bool dropped_ = false;
};

/// Least-squares circle through points (Kasa fit): centre and radius; nullopt if degenerate.
struct Circle {
  double cx = 0, cy = 0, r = 0;
};
std::optional<Circle> fit_circle(const std::vector<double>& x, const std::vector<double>& y);

// ---------------------------------------------------------------- acceleration / stop
struct SpeedChangeKpis {
  std::optional<double> final_speed;        // m/s at the last sample (steady speed if steady)
  std::optional<double> time_to_95pct;      // s from the order to 95 % of the speed change
  std::optional<double> reach_95pct;        // m travelled (along the track) until then
  std::optional<double> stopping_time;      // s from the order until u <= end_speed
  std::optional<double> track_reach;        // m along the track from the order to the stop / end
  std::optional<double> head_reach;         // m along the initial heading
  std::optional<double> lateral_deviation;  // m perpendicular to it (+ = starboard)
};

/// u: surge speed through the water (m/s). end_speed > 0 enables the stop KPIs.
SpeedChangeKpis speed_change_kpis(const std::vector<double>& t, const std::vector<double>& x,
                                  const std::vector<double>& y, const std::vector<double>& psi,
                                  const std::vector<double>& u, double t_order,
                                  std::optional<double> end_speed);

// ---------------------------------------------------------------- rudder step (thesis 5.2.2.1)
struct StepKpis {
  std::optional<double> steady_yaw_rate;  // rad/s at the end of the run
  std::optional<double> nomoto_k;         // 1/s, r_ss / delta  (thesis 5.4)
  std::optional<double> nomoto_t;         // s, time from the order to 63 % of r_ss (thesis 5.5)
};
StepKpis step_kpis(const std::vector<double>& t, const std::vector<double>& r, double delta,
                   double t_order);

}  // namespace ftsim::manoeuvres
