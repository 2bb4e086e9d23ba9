// The C interface (include/ftsim/c/ftsim.h) on a sequence of calls decoded from the input: steps
// of a controller and of a ship model with measurements, orders, times and steps made of the
// input's raw bytes (any double: NaN, infinities, denormals, huge values), set_state, reset and
// the speed and status calls. Every call must return a status (no exception, crash or sanitizer
// report); a call that returned FTSIM_OK must leave a finite state.
#include <cmath>
#include <cstring>
#include <string>

#include "ftsim/c/ftsim.h"
#include "fuzz_support.hpp"

namespace {

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t byte() {
    if (!n) return 0;
    --n;
    return *p++;
  }
  double real() {  // raw bits half of the time, a small "sensible" value otherwise
    const std::uint8_t mode = byte();
    if (mode & 1) {
      std::uint64_t bits = 0;
      for (int k = 0; k < 8; ++k) bits = (bits << 8) | byte();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    return (static_cast<int>(byte()) - 128) / 16.0;
  }
};

struct Handles {
  ftsim_controller* c = nullptr;
  ftsim_ship* s = nullptr;
  ftsim_ship_info info{};
  ftsim_measurement start{};
  Handles() {
    const std::string root = FTSIM_SOURCE_DIR;
    char msg[256];
    ftsim_controller_open((root + "/config/autopilots/l7_track_folding_adaptive_pid.xml").c_str(),
                          (root + "/config/ships/kvlcc2_mmg_l7").c_str(), nullptr, &c, msg,
                          sizeof msg);
    ftsim_ship_open_scenario((root + "/config/scenarios/l7_track_folding_adaptive_pid.xml").c_str(),
                             &s, msg, sizeof msg);
    if (!c || !s) __builtin_trap();
    ftsim_ship_get_info(s, &info);
    ftsim_ship_get_state(s, &start);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Handles h;  // opened once: loading the ship is the slow part
  ftsim_controller_reset(h.c);
  ftsim_ship_set_state(h.s, &h.start);
  Reader in{data, size};
  ftsim_measurement m = h.start;
  ftsim_orders o;
  std::memset(&o, 0, sizeof o);
  double t = 0;
  for (int op = 0; op < 64 && !in.empty(); ++op) {
    switch (in.byte() % 8) {
      case 0: {  // controller step with the ship's state, at a time from the input
        t = in.byte() & 1 ? in.real() : t + h.info.tick * (in.byte() % 8);
        ftsim_controller_step(h.c, t, &m, &o);
        break;
      }
      case 1: {  // a measurement field from the input
        double* fields[] = {&m.t,         &m.eta[0], &m.eta[1], &m.eta[5],
                            &m.nu[0],     &m.nu[1],  &m.nu[5],  &m.nu_r[0],
                            &m.rudder[0], &m.rps[0], &m.depth,  &m.bank_distance_port};
        *fields[in.byte() % 12] = in.real();
        if (in.byte() % 4 == 0) m.n_rudders = static_cast<int>(in.byte()) - 4;
        if (in.byte() % 4 == 0) m.rudder_limit[0] = static_cast<int>(in.byte() % 5) - 2;
        break;
      }
      case 2: {  // ship step with the orders (a whole number of ticks, or any dt)
        if (in.byte() % 4 == 0) o.rudder[0] = in.real();
        if (in.byte() % 8 == 0) o.rudder_status[0] = static_cast<int>(in.byte() % 5) - 1;
        double dt = h.info.tick * (1 + in.byte() % 16);
        if (in.byte() % 8 == 0) {
          dt = in.real();
          // Up to 1e7 ticks is a legal (slow) step: keep the fuzzer's executions short.
          if (std::isfinite(dt) && std::abs(dt) > 64 * h.info.tick) dt = h.info.tick * 1.5;
        }
        if (ftsim_ship_step(h.s, &o, dt, &m) == FTSIM_OK)
          for (double v : m.eta)
            if (!std::isfinite(v)) __builtin_trap();  // OK with a non-finite state
        break;
      }
      case 3:
        ftsim_ship_set_state(h.s, &m);
        break;
      case 4:
        ftsim_ship_get_state(h.s, &m);
        break;
      case 5:
        ftsim_controller_set_desired_speed(h.c, in.real());
        break;
      case 6: {
        ftsim_controller_status st;
        ftsim_controller_status_get(h.c, &st);
        char buf[64];
        for (int k = 0; k < st.events; ++k) ftsim_controller_event_text(h.c, k, buf, sizeof buf);
        ftsim_environment env;
        ftsim_ship_environment(h.s, &env);
        int n = 0;
        ftsim_ship_events(h.s, &n);
        break;
      }
      case 7:
        ftsim_controller_reset(h.c);
        break;
    }
  }
  return 0;
}
