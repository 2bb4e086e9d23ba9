/* A host that is not ftsim: its own ship model (a first-order Nomoto yaw model at constant speed
 * with a rate-limited steering gear, written here; its rudders move together), steered along a folding line by ftsim's
 * track controller through the C interface alone (ftsim/c/ftsim.h, libftsim.so.0).
 *
 *   embed AUTOPILOT.xml SHIP_FOLDER K T U RPS BEAM HOST_DT MAX_XTE
 *
 * K (1/s) and T (s): the Nomoto gain and time constant of the host's ship at speed U (m/s);
 * RPS: its propeller rate (1/s, held: no engine model); BEAM (m); HOST_DT: the host's own step
 * (s; the controller decides at its RunFreq and holds its orders in between); MAX_XTE: the bound
 * (m) the largest cross-track error must stay below. Exit 0 when the autopilot reached the end of
 * its track with |cross-track error| < MAX_XTE all the way, 1 otherwise, 2 on an interface error. */
#include <ftsim/c/ftsim.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const double kPi = 3.14159265358979323846;

typedef struct host_ship {
  double K, T, u;                 /* Nomoto yaw model at constant speed */
  double max_rudder, rudder_rate; /* rad, rad/s */
  double x, y, psi, r, rudder, rps;
} host_ship;

static void ship_step(host_ship* s, double order, double h) {
  /* steering gear: clamp, then rate limit */
  if (order > s->max_rudder) order = s->max_rudder;
  if (order < -s->max_rudder) order = -s->max_rudder;
  double d = order - s->rudder;
  const double dmax = s->rudder_rate * h;
  if (d > dmax) d = dmax;
  if (d < -dmax) d = -dmax;
  s->rudder += d;
  /* T r' + r = K delta (positive rudder = starboard helm = turning to starboard, r > 0) */
  s->r += h * (s->K * s->rudder - s->r) / s->T;
  s->psi += h * s->r;
  s->x += h * s->u * cos(s->psi); /* x north */
  s->y += h * s->u * sin(s->psi); /* y east */
}

int main(int argc, char** argv) {
  if (argc != 10) {
    fprintf(stderr, "usage: %s AUTOPILOT SHIP K T U RPS BEAM HOST_DT MAX_XTE\n", argv[0]);
    return 2;
  }
  int major = -1, minor = -1;
  ftsim_abi_version(&major, &minor);
  if (major != FTSIM_ABI_VERSION_MAJOR) {
    fprintf(stderr, "libftsim ABI %d.%d, header %d.%d\n", major, minor, FTSIM_ABI_VERSION_MAJOR,
            FTSIM_ABI_VERSION_MINOR);
    return 2;
  }
  host_ship s = {0};
  s.K = atof(argv[3]);
  s.T = atof(argv[4]);
  s.u = atof(argv[5]);
  s.rps = atof(argv[6]);
  const double beam = atof(argv[7]);
  const double h = atof(argv[8]);
  const double max_xte = atof(argv[9]);
  s.max_rudder = 35.0 * kPi / 180.0;
  s.rudder_rate = 2.32 * kPi / 180.0 * sqrt(beam > 10.0 ? 1.0 : 45.714); /* Froude-scaled */

  char msg[512];
  ftsim_controller* c = NULL;
  ftsim_controller_options o;
  ftsim_controller_options_init(&o);
  ftsim_status st = ftsim_controller_open(argv[1], argv[2], &o, &c, msg, sizeof msg);
  if (st != FTSIM_OK) {
    fprintf(stderr, "open: %s: %s\n", ftsim_status_name(st), msg);
    return 2;
  }
  ftsim_controller_status cs;
  ftsim_controller_status_get(c, &cs);
  if (cs.n_rudders < 1 || cs.n_rudders > FTSIM_MAX_RUDDERS || cs.has_pitch) {
    fprintf(stderr, "this host ship needs rudders and fixed-pitch propellers\n");
    ftsim_controller_close(&c);
    return 2;
  }
  ftsim_measurement m;
  ftsim_orders orders;
  double worst = 0.0, t = 0.0;
  int finished = 0, waypoints = 0;
  const double t_end = 20.0 * 3600.0;
  for (long k = 0; t < t_end; ++k) {
    t = (double)k * h;
    ftsim_measurement_init(&m);
    m.t = t;
    m.eta[0] = s.x;
    m.eta[1] = s.y;
    m.eta[5] = s.psi;
    m.nu[0] = s.u;
    m.nu[5] = s.r;
    m.n_rudders = cs.n_rudders; /* the host's rudders move together */
    m.n_propellers = cs.n_propellers;
    for (int i = 0; i < cs.n_rudders; ++i) m.rudder[i] = s.rudder;
    for (int i = 0; i < cs.n_propellers; ++i) m.rps[i] = s.rps;
    st = ftsim_controller_step(c, t, &m, &orders);
    if (st == FTSIM_ERR_STOPPED) {
      finished = 1;
      break;
    }
    if (st != FTSIM_OK) {
      fprintf(stderr, "step at %g s: %s: %s\n", t, ftsim_status_name(st),
              ftsim_controller_message(c));
      ftsim_controller_close(&c);
      return 2;
    }
    ftsim_controller_status_get(c, &cs);
    if (fabs(cs.cross_track_error) > worst) worst = fabs(cs.cross_track_error);
    waypoints = cs.waypoint_index;
    double order = 0.0;
    for (int i = 0; i < orders.n_rudders; ++i) order += orders.rudder[i] / orders.n_rudders;
    ship_step(&s, order, h);
  }
  printf("%s: %s after %.1f s at waypoint %d, max |cross-track error| %.3f m (bound %.3f m), "
         "control period %.4g s, host step %.4g s\n",
         argv[1], finished ? "end of track" : "NOT finished", t, waypoints, worst, max_xte,
         cs.control_period, h);
  ftsim_controller_close(&c);
  return finished && worst < max_xte ? 0 : 1;
}
