/* ftsim's C interface: its track controllers (the autopilots of thesis-style XML autopilot
 * files: COURSECONTROL / TRACKCONTROL with controller codes 0/10/20/30/40, VOLG_BAAN = the PMTC)
 * and its ship model, for a host program that is not ftsim (a bridge or research simulator, a
 * co-simulation master). C99; the library is libftsim.so.0 (docs/embedding.md).
 *
 * Units and frames (docs/conventions.md): SI throughout (m, s, m/s, rad, rad/s, 1/s for
 * propeller rates); angles in radians; the earth frame is x north, y east, z down (the
 * scenario's local frame; the controller's frame can be shifted by an origin, see
 * ftsim_controller_options); heading psi clockwise from north; the body frame is x forward,
 * y starboard, z down. Rudder angles and orders: POSITIVE = STARBOARD helm (the order that
 * turns the ship to starboard); the thesis's roerstand, positive to port, is its negative.
 *
 * Every function returns an ftsim_status; on an error the handle keeps a message
 * (ftsim_controller_message, ftsim_ship_message), and functions that have no handle yet (open)
 * write it to the caller's buffer. No C++ exception, abort or exit crosses this interface. There
 * is no global mutable state: handles are independent, each may be used from its own thread (one
 * thread at a time per handle). */
#ifndef FTSIM_C_FTSIM_H
#define FTSIM_C_FTSIM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The interface's version: a change that breaks the ABI raises the major (and the SONAME). */
#define FTSIM_ABI_VERSION_MAJOR 0
#define FTSIM_ABI_VERSION_MINOR 1

/* Fixed capacities of the plain structs below. */
#define FTSIM_MAX_RUDDERS 8
#define FTSIM_MAX_PROPELLERS 8

typedef enum ftsim_status {
  FTSIM_OK = 0,
  FTSIM_ERR_NULL = 1,          /* a required pointer (handle, struct, path) is NULL */
  FTSIM_ERR_INPUT = 2,         /* a file or an option is wrong (the message names it) */
  FTSIM_ERR_STATE = 3,         /* a value is out of range or not finite (NaN state, ...) */
  FTSIM_ERR_TIME = 4,          /* time went backwards, or a step is not a whole number of ticks */
  FTSIM_ERR_STOPPED = 5,       /* the run has ended (grounding, ...): set a state to go on */
  FTSIM_ERR_UNSUPPORTED = 6,   /* not possible with this autopilot or ship */
  FTSIM_ERR_INTERNAL = 7,      /* a bug: please report the message */
  FTSIM_ERR_BUFFER = 8         /* a caller's buffer is too small (the needed size is given) */
} ftsim_status;

/* The ABI version of the loaded library (compare with FTSIM_ABI_VERSION_*); either may be NULL. */
void ftsim_abi_version(int* major, int* minor);
/* The library's version string, e.g. "0.1.0" (static storage). */
const char* ftsim_version(void);
/* A short English name of a status code (static storage). */
const char* ftsim_status_name(ftsim_status s);

/* What the controller measures of the ship, and what the ship model gives after a step. */
typedef struct ftsim_measurement {
  double t;      /* s, simulation time of the sample */
  double eta[6]; /* x north (m), y east (m), z down (m), roll, pitch, heading (rad) */
  double nu[6];  /* over ground, body frame: u, v, w (m/s), p, q, r (rad/s) */
  /* Through the water, body frame (u, v, w, p, q, r). A host without a current model may give
   * nu here; NaN in nu_r[0] means "the same as nu". */
  double nu_r[6];
  int n_rudders;                         /* must match the ship */
  int n_propellers;                      /* must match the ship */
  double rudder[FTSIM_MAX_RUDDERS];      /* actual rudder angles (rad, + starboard helm) */
  /* Per rudder: +1 / -1 when the steering gear falls short of the order on that side (limit,
   * rate, dead time), 0 when it follows; the controllers stop integrating that way. */
  int rudder_limit[FTSIM_MAX_RUDDERS];
  double rps[FTSIM_MAX_PROPELLERS];      /* actual propeller rates (1/s) */
  int has_pitch;                         /* 1: pitch[] is given (controllable-pitch ships) */
  double pitch[FTSIM_MAX_PROPELLERS];    /* pitch ratio P/D */
  /* The environment at the ship (ftsim_ship_step fills it; a host may leave it at the values of
   * ftsim_measurement_init: no controller reads it today). */
  double depth;                 /* m, water depth at midship (INFINITY = deep) */
  double current_north;         /* m/s, the current flows towards north */
  double current_east;          /* m/s */
  double bank_distance_port;    /* m, centreline to the keel-level bank line (INFINITY: none) */
  double bank_distance_starboard;
} ftsim_measurement;

/* Orders to the ship's actuators (held by the ship until the next orders). */
typedef struct ftsim_orders {
  int n_rudders;
  int n_propellers;
  double rudder[FTSIM_MAX_RUDDERS];     /* rad, + starboard helm */
  int rudder_status[FTSIM_MAX_RUDDERS]; /* steering gear: 0 defect, 1 half rate, 2 normal */
  double rps[FTSIM_MAX_PROPELLERS];     /* 1/s */
  int has_pitch;                        /* 1: pitch[] is an order (controllable pitch) */
  double pitch[FTSIM_MAX_PROPELLERS];   /* P/D */
} ftsim_orders;

/* The sample of the environment at the ship's position. */
typedef struct ftsim_environment {
  double depth, depth_bow, depth_stern; /* m (INFINITY = deep) */
  double water_level;                   /* m above the depth datum (included in depth) */
  double current_north, current_east;   /* m/s, towards */
  double wind_speed;                    /* m/s at 10 m */
  double wind_from;                     /* rad, coming from, clockwise from north */
  int bank_present;                     /* 1: the distances below are known */
  double bank_distance_port, bank_distance_starboard; /* m, keel-level bank line */
  double bank_toe_port, bank_toe_starboard;           /* m, bank toe */
  int outside_domain;                   /* 1: outside the waterway / depth grid */
} ftsim_environment;

/* Fill a measurement with zeros and the "unknown" values (nu_r NaN, depth and bank INFINITY). */
void ftsim_measurement_init(ftsim_measurement* m);

/* ------------------------------------------------------------------------------------------ */
/* Controller */

typedef struct ftsim_controller ftsim_controller;

typedef struct ftsim_controller_options {
  /* The host frame's origin in the controller's (the track's) frame: the controller works with
   * x = x_host + origin_x, y = y_host + origin_y (m). */
  double origin_x, origin_y;
  /* A track file (ftsim track XML or the thesis's alg format) instead of the autopilot's own
   * `track`; NULL = the autopilot's. */
  const char* track_file;
  /* A scenario file whose <environment> the controller's internal model uses (VOLG_BAAN's
   * predictions); NULL = deep still water. */
  const char* environment_scenario;
  /* The control period (s): 0 = the one `ftsim run` gives this autopilot on this ship when the
   * scenario sets no dt: 1 / RunFreq as a whole number of the ship's default ticks, or the
   * default tick without RunFreq. A host that integrates at another tick gives it here. */
  double control_period;
  /* The approach propeller rate (1/s) the autopilot holds when it does not order one;
   * NaN = the first measurement's first propeller rate. */
  double approach_rps;
  int jobs; /* threads VOLG_BAAN may use for its candidates (>= 1) */
} ftsim_controller_options;

/* The defaults: origin 0, no track file, deep water, RunFreq, approach rate from the first
 * measurement, 1 job. */
void ftsim_controller_options_init(ftsim_controller_options* o);

/* Open a controller from an autopilot file (thesis appendix 10.2 / docs/autopilot.md) and a
 * ship folder (the controller's own ship: its particulars and steering gear, and for VOLG_BAAN
 * its internal model). options may be NULL (the defaults). On an error *out is NULL and the
 * message is written to message (size message_size, may be NULL / 0). */
ftsim_status ftsim_controller_open(const char* autopilot_file, const char* ship_folder,
                                   const ftsim_controller_options* options,
                                   ftsim_controller** out, char* message, size_t message_size);

/* One call of the host's loop at time t (s) with the ship's measurement. The host may call at
 * any rate: the controller decides at its own control ticks t_0 + k * period (t_0 = the first
 * call's t; a call within 1e-9 period of a tick counts as that tick) and holds its orders in
 * between, exactly as ftsim's own loop does. t must not go backwards. The orders are always
 * filled (the held ones between ticks). FTSIM_ERR_STOPPED once the autopilot has finished (end of
 * the track, vaarlengte): orders are then the last ones. */
ftsim_status ftsim_controller_step(ftsim_controller* h, double t, const ftsim_measurement* m,
                                   ftsim_orders* orders);

/* A new track (file) or desired speed (m/s through the water, a constant speed table; needs
 * SpeedControl 1, or VOLG_BAAN's speed weight). The controller restarts from its first
 * control tick at the next step: its integrators and filters are reset. */
ftsim_status ftsim_controller_set_track(ftsim_controller* h, const char* track_file);
ftsim_status ftsim_controller_set_desired_speed(ftsim_controller* h, double speed);
/* Back to the state after open (the next step is a first step again). */
ftsim_status ftsim_controller_reset(ftsim_controller* h);

typedef struct ftsim_controller_status {
  double cross_track_error;  /* m, + = the ship is to starboard of the track */
  double heading_error;      /* rad, desired minus actual heading (wrapped to [-pi, pi)) */
  double desired_heading;    /* rad */
  double along_track;        /* m along the track */
  int waypoint_index;        /* 1-based index of the waypoint being steered for */
  int finished;              /* 1: the autopilot has finished (end of track, vaarlengte) */
  int events;                /* events raised since the last status call (waypoint reached, ...) */
  int warnings;              /* warnings of the autopilot file (fields read but not modelled) */
  double last_control_time;  /* s, the last control tick (NaN before the first) */
  double control_period;     /* s */
  int n_rudders, n_propellers; /* of the controller's ship: a measurement must have these */
  int has_pitch;               /* 1: the ship has controllable-pitch propellers */
} ftsim_controller_status;

/* Status at the last control tick (before the first step: NaN distances, waypoint 0). The event and warning texts: ftsim_controller_event_text /
 * ftsim_controller_warning_text (index 0.. count-1 of the last status call). */
ftsim_status ftsim_controller_status_get(ftsim_controller* h, ftsim_controller_status* s);
ftsim_status ftsim_controller_event_text(const ftsim_controller* h, int index, char* buffer,
                                         size_t size);
ftsim_status ftsim_controller_warning_text(const ftsim_controller* h, int index, char* buffer,
                                           size_t size);
/* The last error message of this handle ("" after success; valid until the next call on it). */
const char* ftsim_controller_message(const ftsim_controller* h);
/* Close *h and set *h to NULL, so that a later call with the same variable gets FTSIM_ERR_NULL
 * instead of touching freed memory (h == NULL or *h == NULL: nothing happens). */
void ftsim_controller_close(ftsim_controller** h);

/* ------------------------------------------------------------------------------------------ */
/* Ship model */

typedef struct ftsim_ship ftsim_ship;

/* Open the ship model of a scenario file (docs/scenario.md): its ship, environment, integration
 * step and steady approach (the initial state). */
ftsim_status ftsim_ship_open_scenario(const char* scenario_file, ftsim_ship** out, char* message,
                                      size_t message_size);

typedef struct ftsim_ship_info {
  double tick;             /* s, the integration step (ftsim_ship_step's dt is a multiple) */
  double control_period;   /* s, the scenario's control period (a multiple of tick) */
  double duration;         /* s, the scenario's duration */
  double lpp, beam, draft; /* m */
  int n_rudders, n_propellers;
  int has_pitch;
} ftsim_ship_info;
ftsim_status ftsim_ship_get_info(const ftsim_ship* h, ftsim_ship_info* info);

/* Advance dt seconds (a whole number of ticks, >= 1) under orders held for that time: the
 * steering gear and the engines follow the orders with their rates, dead time and limits. state
 * (may be NULL) is filled at the end. FTSIM_ERR_STOPPED when an event ended the run on the way
 * (grounding, bank contact when the scenario stops on it, leaving the domain, a non-finite
 * state): the state is the last one; ftsim_ship_set_state starts again. */
ftsim_status ftsim_ship_step(ftsim_ship* h, const ftsim_orders* orders, double dt,
                             ftsim_measurement* state);
/* The current state (t, eta, nu, nu_r, actuators, limits, environment). */
ftsim_status ftsim_ship_get_state(ftsim_ship* h, ftsim_measurement* state);
/* Set the full state: t, eta, nu, rudder, rps (and pitch for controllable pitch); nu_r, the
 * limits and the environment are ignored (computed). Finite values only. */
ftsim_status ftsim_ship_set_state(ftsim_ship* h, const ftsim_measurement* state);
/* The environment at the ship's current position and time. */
ftsim_status ftsim_ship_environment(ftsim_ship* h, ftsim_environment* env);
/* Events since the last call (grounding, bank_contact, outside_domain, non_finite_state). */
ftsim_status ftsim_ship_events(ftsim_ship* h, int* count);
ftsim_status ftsim_ship_event_text(const ftsim_ship* h, int index, char* buffer, size_t size);
const char* ftsim_ship_message(const ftsim_ship* h);
/* Close *h and set *h to NULL (as ftsim_controller_close). */
void ftsim_ship_close(ftsim_ship** h);

#ifdef __cplusplus
}
#endif

#endif /* FTSIM_C_FTSIM_H */
