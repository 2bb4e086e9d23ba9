#include "ftsim/fmu/variables.hpp"

namespace ftsim::fmu {

namespace {

/// "rudder" + "_rad" for one rudder, "rudder1_rad", "rudder2_rad", ... for several.
std::string indexed(const std::string& base, int i, int n, const std::string& suffix) {
  return (n > 1 ? base + std::to_string(i + 1) : base) + suffix;
}

std::string which(const char* what, int i, int n) {
  return n > 1 ? std::string(what) + " " + std::to_string(i + 1) : std::string(what);
}

class Table {
 public:
  std::vector<Variable> v;
  void add(std::string name, Type type, Causality c, Field f, int index, std::string unit,
           std::string description, double start = 0) {
    Variable x;
    x.name = std::move(name);
    x.value_reference = static_cast<unsigned>(v.size());
    x.type = type;
    x.causality = c;
    x.field = f;
    x.index = index;
    x.unit = std::move(unit);
    x.description = std::move(description);
    x.start = start;
    v.push_back(std::move(x));
  }
};

/// The ship's measured state: the ship's outputs, the controller's inputs.
void state(Table& t, Causality c, const Layout& l) {
  static const char* eta_names[6] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "heading_rad"};
  static const char* eta_units[6] = {"m", "m", "m", "rad", "rad", "rad"};
  static const char* eta_text[6] = {"position north in the scenario's earth frame",
                                    "position east in the scenario's earth frame",
                                    "heave (down)",
                                    "roll angle",
                                    "pitch angle",
                                    "heading, clockwise from north"};
  static const char* nu_names[6] = {"u_m_s", "v_m_s", "w_m_s", "p_rad_s", "q_rad_s", "r_rad_s"};
  static const char* nu_water[6] = {"u_water_m_s",   "v_water_m_s",   "w_water_m_s",
                                    "p_water_rad_s", "q_water_rad_s", "r_water_rad_s"};
  static const char* nu_units[6] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
  static const char* nu_text[6] = {"surge velocity", "sway velocity (to starboard)",
                                   "heave velocity", "roll rate",
                                   "pitch rate",     "yaw rate (to starboard)"};
  const bool in = c == Causality::input;
  for (int j = 0; j < 6; ++j)
    t.add(eta_names[j], Type::real, c, Field::eta, j, eta_units[j], eta_text[j], in ? l.eta[j] : 0);
  for (int j = 0; j < 6; ++j)
    t.add(nu_names[j], Type::real, c, Field::nu, j, nu_units[j],
          std::string(nu_text[j]) + " over ground, body frame", in ? l.nu[j] : 0);
  for (int j = 0; j < 6; ++j)
    t.add(nu_water[j], Type::real, c, Field::nu_r, j, nu_units[j],
          std::string(nu_text[j]) + " through the water, body frame" +
              (in ? " (never set: the same as over ground)" : ""),
          in ? l.nu[j] : 0);
  for (int i = 0; i < l.n_rudders; ++i)
    t.add(indexed("rudder", i, l.n_rudders, "_rad"), Type::real, c, Field::rudder, i, "rad",
          which("actual rudder angle", i, l.n_rudders) + ", positive = starboard helm",
          in ? l.rudder[i] : 0);
  for (int i = 0; i < l.n_rudders; ++i)
    t.add(indexed("rudder", i, l.n_rudders, "_limit"), Type::integer, c, Field::rudder_limit, i, "",
          which("steering gear", i, l.n_rudders) +
              " short of the order: +1 / -1 on that side (limit, rate, dead time), 0 follows");
  for (int i = 0; i < l.n_propellers; ++i)
    t.add(indexed("rps", i, l.n_propellers, "_1_s"), Type::real, c, Field::rps, i, "1/s",
          which("actual propeller rate", i, l.n_propellers), in ? l.rps[i] : 0);
  if (l.has_pitch)
    for (int i = 0; i < l.n_propellers; ++i)
      t.add(indexed("pitch", i, l.n_propellers, "_ratio"), Type::real, c, Field::pitch, i, "",
            which("actual pitch ratio P/D", i, l.n_propellers), in ? l.pitch[i] : 0);
  t.add("depth_m", Type::real, c, Field::depth, 0, "m",
        "water depth at midship (+inf = deep water)", in ? l.depth : 0);
  t.add("current_north_m_s", Type::real, c, Field::current_north, 0, "m/s",
        "current at the ship, towards north", in ? l.current_north : 0);
  t.add("current_east_m_s", Type::real, c, Field::current_east, 0, "m/s",
        "current at the ship, towards east", in ? l.current_east : 0);
  t.add("bank_distance_port_m", Type::real, c, Field::bank_port, 0, "m",
        "centreline to the keel-level bank line on port (+inf: no bank)", in ? l.bank_port : 0);
  t.add("bank_distance_starboard_m", Type::real, c, Field::bank_starboard, 0, "m",
        "centreline to the keel-level bank line on starboard (+inf: no bank)",
        in ? l.bank_starboard : 0);
}

/// The orders: the controller's outputs, the ship's inputs.
void orders(Table& t, Causality c, const Layout& l) {
  const bool in = c == Causality::input;
  for (int i = 0; i < l.n_rudders; ++i)
    t.add(indexed("rudder", i, l.n_rudders, "_order_rad"), Type::real, c, Field::order_rudder, i,
          "rad", which("rudder order", i, l.n_rudders) + ", positive = starboard helm",
          in ? l.rudder[i] : 0);
  for (int i = 0; i < l.n_propellers; ++i)
    t.add(indexed("rps", i, l.n_propellers, "_order_1_s"), Type::real, c, Field::order_rps, i,
          "1/s", which("propeller rate order", i, l.n_propellers), in ? l.rps[i] : 0);
  if (l.has_pitch)
    for (int i = 0; i < l.n_propellers; ++i)
      t.add(indexed("pitch", i, l.n_propellers, "_order_ratio"), Type::real, c, Field::order_pitch,
            i, "", which("pitch ratio order P/D", i, l.n_propellers), in ? l.pitch[i] : 0);
}

}  // namespace

void layout_from_state(const ftsim_measurement& m, Layout& l) {
  for (int j = 0; j < 6; ++j) {
    l.eta[j] = m.eta[j];
    l.nu[j] = m.nu[j];
  }
  for (int i = 0; i < FTSIM_MAX_RUDDERS && i < m.n_rudders; ++i) l.rudder[i] = m.rudder[i];
  for (int i = 0; i < FTSIM_MAX_PROPELLERS && i < m.n_propellers; ++i) {
    l.rps[i] = m.rps[i];
    l.pitch[i] = m.pitch[i];
  }
  l.depth = m.depth;
  l.current_north = m.current_north;
  l.current_east = m.current_east;
  l.bank_port = m.bank_distance_port;
  l.bank_starboard = m.bank_distance_starboard;
}

std::vector<Variable> variables(Kind kind, const Layout& l) {
  Table t;
  if (kind == Kind::ship) {
    orders(t, Causality::input, l);
    state(t, Causality::output, l);
    t.add("x0_m", Type::real, Causality::parameter, Field::initial_eta, 0, "m",
          "initial position north (default: the scenario's)", l.eta[0]);
    t.add("y0_m", Type::real, Causality::parameter, Field::initial_eta, 1, "m",
          "initial position east (default: the scenario's)", l.eta[1]);
    t.add("heading0_rad", Type::real, Causality::parameter, Field::initial_eta, 5, "rad",
          "initial heading (default: the scenario's)", l.eta[5]);
    t.add("u0_m_s", Type::real, Causality::parameter, Field::initial_nu, 0, "m/s",
          "initial surge velocity (default: the scenario's steady approach)", l.nu[0]);
    t.add("v0_m_s", Type::real, Causality::parameter, Field::initial_nu, 1, "m/s",
          "initial sway velocity", l.nu[1]);
    t.add("r0_rad_s", Type::real, Causality::parameter, Field::initial_nu, 5, "rad/s",
          "initial yaw rate", l.nu[5]);
  } else {
    state(t, Causality::input, l);
    orders(t, Causality::output, l);
    t.add("cross_track_error_m", Type::real, Causality::output, Field::cross_track_error, 0, "m",
          "cross-track error at the last control tick, + = the ship is to starboard of the track");
    t.add("heading_error_rad", Type::real, Causality::output, Field::heading_error, 0, "rad",
          "desired minus actual heading at the last control tick, in [-pi, pi)");
    t.add("desired_heading_rad", Type::real, Causality::output, Field::desired_heading, 0, "rad",
          "desired heading at the last control tick");
    t.add("along_track_m", Type::real, Causality::output, Field::along_track, 0, "m",
          "distance along the track at the last control tick");
    t.add("waypoint_index", Type::integer, Causality::output, Field::waypoint_index, 0, "",
          "1-based index of the waypoint being steered for (0 before the first step)");
    t.add("finished", Type::integer, Causality::output, Field::finished, 0, "",
          "1 once the autopilot has finished (end of track, vaarlengte): the orders are held");
    t.add("control_period_s", Type::real, Causality::parameter, Field::control_period, 0, "s",
          "the controller's decision period (0 = 1/RunFreq of the autopilot file)",
          l.control_period);
    t.add("origin_x_m", Type::real, Causality::parameter, Field::origin_x, 0, "m",
          "the master's frame origin in the track's frame, north");
    t.add("origin_y_m", Type::real, Causality::parameter, Field::origin_y, 0, "m",
          "the master's frame origin in the track's frame, east");
  }
  return t.v;
}

std::vector<UnitDef> unit_definitions() {
  return {{"m", 1, 0, 0},    {"s", 0, 1, 0},      {"rad", 0, 0, 1},
          {"m/s", 1, -1, 0}, {"rad/s", 0, -1, 1}, {"1/s", 0, -1, 0}};
}

}  // namespace ftsim::fmu
